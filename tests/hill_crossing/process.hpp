// SPDX-License-Identifier: MIT
#pragma once
// Test helpers: run hill_crossing as a child process (capturing status, stdout, stderr) and
// a scratch directory that is removed afterwards.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hc_test {

namespace fs = std::filesystem;

struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::string t = (fs::temp_directory_path() / "hc-test-XXXXXX").string();
        if (::mkdtemp(t.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path = t;
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    std::string file(const std::string& name) const { return (path / name).string(); }
    // Names of the entries in the directory (to check that nothing was left behind).
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
        return out;
    }
};

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Run {
    int status = -1;  // exit status, or -1 if killed by a signal
    std::string out, err;
    long max_rss_kb = 0;  // the child's peak resident memory (getrusage's ru_maxrss)
};

// Run `exe args...` with stdout and stderr captured through files (neither is a terminal).
inline Run run(const std::string& exe, const std::vector<std::string>& args) {
    ScratchDir io;
    const std::string out_file = io.file("stdout"), err_file = io.file("stderr");
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        const int n = ::open("/dev/null", O_RDONLY);
        if (o < 0 || e < 0 || n < 0) ::_exit(127);
        ::dup2(n, 0);
        ::dup2(o, 1);
        ::dup2(e, 2);
        std::vector<char*> argv;
        std::vector<std::string> storage{exe};
        storage.insert(storage.end(), args.begin(), args.end());
        for (std::string& s : storage) argv.push_back(s.data());
        argv.push_back(nullptr);
        ::execv(exe.c_str(), argv.data());
        ::_exit(127);
    }
    Run r;
    int ws = 0;
    struct rusage usage {};
    if (pid > 0 && ::wait4(pid, &ws, 0, &usage) == pid) {
        r.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
        r.max_rss_kb = usage.ru_maxrss;
    }
    r.out = read_text(out_file);
    r.err = read_text(err_file);
    return r;
}

inline std::size_t count_lines(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

}  // namespace hc_test
