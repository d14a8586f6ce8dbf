// SPDX-License-Identifier: MIT
#pragma once
// Test helpers: special files planted where an output goes, and programs run in the background.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace programs_test {

// A character device node like /dev/null (1, 3) at `path`, where the process may make one
// (root); false otherwise.
inline bool make_null_device(const std::string& path) { return ::mknod(path.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0; }

inline bool is_kind(const std::string& path, mode_t kind) {
    struct stat st {};
    return ::lstat(path.c_str(), &st) == 0 && (st.st_mode & S_IFMT) == kind;
}

inline std::string link_target(const std::string& path) {
    char buf[4096];
    const ssize_t n = ::readlink(path.c_str(), buf, sizeof buf);
    return n < 0 ? std::string() : std::string(buf, static_cast<std::size_t>(n));
}

inline void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
}

}  // namespace programs_test

namespace programs_test {

// A program started in the background (stdout, stderr to files; stdin from `in`, /dev/null
// when -1), to be waited for with finish().
struct Child {
    pid_t pid = -1;
    std::string out_file, err_file;
};

inline Child start(const std::string& exe, const std::vector<std::string>& args, const hc_test::ScratchDir& io,
                   const std::string& tag, int in = -1) {
    Child c{-1, io.file(tag + ".out"), io.file(tag + ".err")};
    c.pid = ::fork();
    if (c.pid == 0) {
        if (in >= 0) ::setsid();  // a terminal on stdin becomes the controlling one
        const int o = ::open(c.out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int e = ::open(c.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int n = in >= 0 ? in : ::open("/dev/null", O_RDONLY);
        if (o < 0 || e < 0 || n < 0) ::_exit(127);
        ::dup2(n, 0);
        ::dup2(o, 1);
        ::dup2(e, 2);
        std::vector<std::string> storage{exe};
        storage.insert(storage.end(), args.begin(), args.end());
        std::vector<char*> argv;
        for (std::string& s : storage) argv.push_back(s.data());
        argv.push_back(nullptr);
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    return c;
}

// Waits for the child. status: exit status, or -1 if it ended by a signal (signal: which).
struct Ended {
    int status = -1, signal = 0;
    std::string out, err;
};
inline Ended finish(const Child& c) {
    Ended e;
    int ws = 0;
    if (c.pid > 0 && ::waitpid(c.pid, &ws, 0) == c.pid) {
        if (WIFEXITED(ws)) e.status = WEXITSTATUS(ws);
        if (WIFSIGNALED(ws)) e.signal = WTERMSIG(ws);
    }
    e.out = hc_test::read_text(c.out_file);
    e.err = hc_test::read_text(c.err_file);
    return e;
}

// True while the child has not ended (polled for up to `ms`).
inline bool still_running_after(const Child& c, int ms) {
    for (int waited = 0; waited < ms; waited += 10) {
        if (::waitpid(c.pid, nullptr, WNOHANG) != 0) return false;
        ::usleep(10000);
    }
    return ::kill(c.pid, 0) == 0;
}

}  // namespace programs_test
