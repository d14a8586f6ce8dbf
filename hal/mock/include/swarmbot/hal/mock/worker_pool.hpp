// SPDX-License-Identifier: MIT
#pragma once
// A small fixed pool of threads owned by a World (host-only: the mock is not firmware).
//
// for_ranges(n, f) splits [0, n) into threads() contiguous ranges, part p being
// [n p / T, n (p + 1) / T), runs f(begin, end) for part 0 on the calling thread and for every
// other part on its own worker, and returns once all are done. The split depends on n and T only,
// and a caller that needs results independent of T writes only what belongs to each index and
// combines per-index results in index order afterwards (World does). With one thread nothing is
// started and f(0, n) runs inline. Threads are started by the constructor and joined by the
// destructor; for_ranges() neither allocates nor starts threads. Waiting spins briefly, then
// sleeps on a condition variable. Atomics only synchronise: no result depends on their order.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace swarmbot::mock {

class WorkerPool {
public:
    static constexpr std::size_t max_threads = 64;

    // threads in [1, max_threads] (callers validate; out-of-range values are clamped).
    explicit WorkerPool(std::size_t threads) : threads_(threads < 1 ? 1 : (threads > max_threads ? max_threads : threads)) {
        workers_.reserve(threads_ - 1);
        for (std::size_t p = 1; p < threads_; ++p) workers_.emplace_back([this, p] { work(p); });
    }
    ~WorkerPool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : workers_) t.join();
    }
    WorkerPool(const WorkerPool&) = delete;
    WorkerPool& operator=(const WorkerPool&) = delete;

    std::size_t threads() const { return threads_; }

    // The first index of part p of [0, n).
    std::size_t part_begin(std::size_t n, std::size_t p) const { return n * p / threads_; }

    // Calls f(begin, end) for every part of [0, n) (see the file comment); inline, as f(0, n),
    // when n < threads() * min_per_thread (too little work to be worth waking the workers).
    // f must not throw.
    template <class F>
    void for_ranges(std::size_t n, F& f, std::size_t min_per_thread = 1) {
        if (threads_ == 1 || n < threads_ * (min_per_thread < 1 ? 1 : min_per_thread)) {
            f(std::size_t{0}, n);
            return;
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            job_ = &f;
            call_ = [](void* job, std::size_t b, std::size_t e) { (*static_cast<F*>(job))(b, e); };
            n_ = n;
            pending_.store(threads_ - 1, std::memory_order_relaxed);
            generation_.store(generation_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
        }
        wake_.notify_all();
        f(std::size_t{0}, part_begin(n, 1));
        // Spin a little first: a phase's parts usually end within microseconds of each other.
        for (int k = 0; k < spins && pending_.load(std::memory_order_acquire) != 0; ++k) pause();
        if (pending_.load(std::memory_order_acquire) == 0) return;
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
    }

private:
    static constexpr int spins = 256;  // a few microseconds: a phase's parts usually end within them

    static void pause() {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
    }

    void work(std::size_t p) {
        std::uint64_t seen = 0;
        for (;;) {
            for (int k = 0; k < spins && generation_.load(std::memory_order_acquire) == seen; ++k) pause();
            void* job = nullptr;
            void (*call)(void*, std::size_t, std::size_t) = nullptr;
            std::size_t n = 0;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [this, seen] { return stop_ || generation_.load(std::memory_order_acquire) != seen; });
                if (stop_) return;
                seen = generation_.load(std::memory_order_acquire);
                job = job_;
                call = call_;
                n = n_;
            }
            call(job, part_begin(n, p), part_begin(n, p + 1));
            if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
                std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to wait
                done_.notify_one();
            }
        }
    }

    std::size_t threads_ = 1;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    void* job_ = nullptr;  // the job's fields: written under mutex_ before generation_ moves on
    void (*call_)(void*, std::size_t, std::size_t) = nullptr;
    std::size_t n_ = 0;
    std::atomic<std::size_t> pending_{0};       // parts of the current job not yet done by workers
    std::atomic<std::uint64_t> generation_{0};  // jobs started
    bool stop_ = false;
};

}  // namespace swarmbot::mock
