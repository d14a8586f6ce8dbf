// SPDX-License-Identifier: MIT
#pragma once
// Tasks run in parallel, results consumed in order: what lets a program stream a long run's
// records to a file as they come, instead of holding them all until the end.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace swarmbot::programs {

// The number of cores, at least 1: the programs' default --jobs.
inline std::size_t default_jobs() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n;
}

// Runs task(i) for every i in [0, count) on `jobs` threads and hands each result to
// sink(i, result) on the calling thread, in index order, as soon as it and all before it are
// done. At most `window` results (default 8 per job, at least 16) are held waiting for their
// turn: a task more than `window` ahead of the next result to hand over waits to start, so
// memory does not grow with `count`. If sink returns false no further task starts, those
// running finish and their results are dropped. An exception from a task stops the run the
// same way and is rethrown here. Returns how many results sink received.
template <class Result>
std::size_t run_in_order(std::size_t count, std::size_t jobs, const std::function<Result(std::size_t)>& task,
                         const std::function<bool(std::size_t, Result&&)>& sink, std::size_t window = 0) {
    if (jobs < 1) jobs = 1;
    if (window == 0) window = jobs * 8 < 16 ? 16 : jobs * 8;
    std::mutex m;
    std::condition_variable room, ready;  // room: a task may start; ready: a result arrived
    std::vector<std::optional<Result>> slots(window);
    std::size_t next_task = 0, next_out = 0;
    bool stop = false;
    std::exception_ptr failure;

    auto worker = [&] {
        std::unique_lock<std::mutex> lock(m);
        for (;;) {
            room.wait(lock, [&] { return stop || next_task >= count || next_task < next_out + window; });
            if (stop || next_task >= count) return;
            const std::size_t i = next_task++;
            lock.unlock();
            std::optional<Result> r;
            try {
                r.emplace(task(i));
            } catch (...) {
                lock.lock();
                if (!failure) failure = std::current_exception();
                stop = true;
                ready.notify_all();
                room.notify_all();
                return;
            }
            lock.lock();
            slots[i % window] = std::move(r);
            if (i == next_out) ready.notify_all();
        }
    };
    std::vector<std::thread> threads;
    const std::size_t n_threads = jobs < count ? jobs : count;
    for (std::size_t j = 0; j < n_threads; ++j) threads.emplace_back(worker);

    std::size_t handed = 0;
    while (handed < count) {
        std::optional<Result> r;
        {
            std::unique_lock<std::mutex> lock(m);
            ready.wait(lock, [&] { return stop || slots[next_out % window].has_value(); });
            if (stop) break;
            r = std::move(slots[next_out % window]);
            slots[next_out % window].reset();
            ++next_out;
            room.notify_all();
        }
        const bool more = sink(handed, std::move(*r));
        ++handed;
        if (!more) {
            const std::lock_guard<std::mutex> lock(m);
            stop = true;
            room.notify_all();
            break;
        }
    }
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
    return handed;
}

}  // namespace swarmbot::programs
