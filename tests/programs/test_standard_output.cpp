// SPDX-License-Identifier: MIT
// checked_stdout_status: a failed write to standard output turns the exit status into a failure.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "process.hpp"
#include "standard_output.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_standard_output {

namespace {

// Status of a child that prints `bytes` to stdout (redirected to `target`) and returns
// checked_stdout_status("t", 0, 1); its stderr goes to `err`.
int child_status(const char* target, std::size_t bytes, const std::string& err) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int o = ::open(target, O_WRONLY);
        const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (o < 0 || e < 0) ::_exit(127);
        ::dup2(o, 1);
        ::dup2(e, 2);
        for (std::size_t i = 0; i < bytes; ++i) std::fputc('x', stdout);
        ::_exit(swarmbot::programs::checked_stdout_status("t", 0, 1));
    }
    int ws = 0;
    if (::waitpid(pid, &ws, 0) != pid || !WIFEXITED(ws)) return -1;
    return WEXITSTATUS(ws);
}

}  // namespace

TEST_CASE("standard output: /dev/full makes the status a failure with one line naming standard output") {
    hc_test::ScratchDir d;
    for (std::size_t bytes : {10u, 100000u}) {  // still buffered at exit, or failed on the way
        INFO(bytes);
        CHECK(child_status("/dev/full", bytes, d.file("err")) == 1);
        const std::string err = hc_test::read_text(d.file("err"));
        CHECK(err.rfind("t: cannot write standard output: ", 0) == 0);
        CHECK(hc_test::count_lines(err) == 1);
    }
    CHECK(child_status("/dev/null", 100000, d.file("err")) == 0);
    CHECK(hc_test::read_text(d.file("err")).empty());
}

}  // namespace programs_test_standard_output
