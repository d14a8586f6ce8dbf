// SPDX-License-Identifier: MIT
#pragma once
// What the HIL tests that run programs share: the environment's paths, temporary files, starting
// a program with its output to a log, waiting for it (bounded), reading files back.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace hil {

inline long now_ms() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

inline std::string env(const char* name) {
    const char* v = std::getenv(name);
    INFO(name);
    REQUIRE(v != nullptr);
    return v;
}

inline std::string temp_path(const char* stem) {
    std::string p = std::string("/tmp/swarmbot-hil-") + stem + "-XXXXXX";
    const int fd = mkstemp(p.data());
    REQUIRE(fd >= 0);
    close(fd);
    return p;
}

// Starts argv[0] with stdout and stderr to `log` (when given; appended).
inline pid_t spawn(const std::vector<std::string>& args, const std::string& log = "") {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    if (!log.empty()) {
        posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
    }
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    INFO(args[0]);
    REQUIRE(rc == 0);
    return pid;
}

// Waits at most timeout_ms for `pid`; returns its exit status, or -1 after killing it.
inline int wait_exit(pid_t pid, long timeout_ms) {
    const long deadline = now_ms() + timeout_ms;
    int status = 0;
    while (now_ms() < deadline) {
        const pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        usleep(10000);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
}

inline std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The one trial record of a --json file.
inline nlohmann::json first_trial(const std::string& path) {
    const nlohmann::json doc = nlohmann::json::parse(slurp(path), nullptr, false);
    INFO(path << ": " << slurp(path));
    REQUIRE(doc.is_object());
    REQUIRE(doc.contains("trials"));
    REQUIRE(doc["trials"].size() == 1);
    return doc["trials"][0];
}

// One key file per robot (authentication: 32 hexadecimal digits, a different key each), for the
// caller to remove.
inline std::vector<std::string> key_files(std::size_t robots) {
    std::vector<std::string> keys;
    for (std::size_t k = 0; k < robots; ++k) {
        keys.push_back(temp_path("key"));
        char hex[40];
        for (std::size_t i = 0; i < 16; ++i) std::snprintf(hex + 2 * i, 3, "%02x", static_cast<unsigned>((k * 16 + i) * 37 % 256));
        std::ofstream(keys.back()) << hex << '\n';
    }
    return keys;
}

}  // namespace hil
