// SPDX-License-Identifier: MIT
#include "temporary_file.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace swarmbot::programs {

namespace {

// Temporaries to remove on a signal. A slot is claimed under the mutex; the handler only reads
// `dirfd` (lock-free) and then the name, which is complete before dirfd is published.
struct Slot {
    std::atomic<int> dirfd{-1};
    char name[256] = {};
};
constexpr std::size_t slot_count = 32;
std::array<Slot, slot_count> slots;
std::mutex slots_mutex;
static_assert(std::atomic<int>::is_always_lock_free);

void remember(int dirfd, const std::string& name) {
    if (name.size() >= sizeof(Slot::name)) return;
    const std::lock_guard<std::mutex> lock(slots_mutex);
    for (Slot& s : slots) {
        if (s.dirfd.load() >= 0) continue;
        std::memcpy(s.name, name.c_str(), name.size() + 1);
        s.dirfd.store(dirfd);
        return;
    }
    // More temporaries at once than slots: this one is not removed on a signal.
}

extern "C" void remove_and_reraise(int sig) {
    for (Slot& s : slots) {
        const int fd = s.dirfd.load();
        if (fd >= 0) ::unlinkat(fd, s.name, 0);
    }
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

constexpr char hex_digits[] = "0123456789abcdef";

}  // namespace

std::uint64_t random_nonce() {
    std::uint64_t v = 0;
    if (::getrandom(&v, sizeof v, GRND_NONBLOCK) == static_cast<ssize_t>(sizeof v)) return v;
    static std::atomic<std::uint64_t> counter{0};
    const auto t = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    return t ^ (static_cast<std::uint64_t>(::getpid()) << 32) ^ (++counter * 0x9E3779B97F4A7C15ull);
}

std::string temporary_name(std::string_view target_name, std::uint64_t nonce, std::size_t max_bytes) {
    constexpr std::size_t overhead = 1 + 1 + 16 + 4;  // "." name "." hex ".tmp"
    std::size_t keep = target_name.size();
    if (max_bytes < overhead + keep) keep = max_bytes > overhead ? max_bytes - overhead : 0;
    // Do not cut a UTF-8 sequence: back up over continuation bytes (10xxxxxx).
    if (keep < target_name.size())
        while (keep > 0 && (static_cast<unsigned char>(target_name[keep]) & 0xC0) == 0x80) --keep;
    std::string out(1, '.');
    out.append(target_name.substr(0, keep));
    out += '.';
    for (int shift = 60; shift >= 0; shift -= 4) out += hex_digits[(nonce >> shift) & 15];
    out += ".tmp";
    return out;
}

int create_temporary(int dirfd, std::string_view target_name, std::size_t max_name_bytes, const NonceSource& nonce,
                     std::string& created) {
    constexpr int attempts = 16;
    for (int i = 0; i < attempts; ++i) {
        std::string name = temporary_name(target_name, nonce ? nonce() : random_nonce(), max_name_bytes);
        const int fd = ::openat(dirfd, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            remember(dirfd, name);
            created = std::move(name);
            return fd;
        }
        if (errno != EEXIST) return -1;
    }
    errno = EEXIST;
    return -1;
}

void forget_temporary(int dirfd, const std::string& name) {
    const std::lock_guard<std::mutex> lock(slots_mutex);
    for (Slot& s : slots)
        if (s.dirfd.load() == dirfd && name == s.name) s.dirfd.store(-1);
}

void remove_temporaries_on_signals() {
    struct sigaction sa {};
    sa.sa_handler = remove_and_reraise;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

}  // namespace swarmbot::programs
