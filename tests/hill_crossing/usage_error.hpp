// SPDX-License-Identifier: MIT
#pragma once
// Test helper: a program's rejection of a bad command line, as every user-facing program here
// does it: exit status 2, one line on stderr that starts with the program's name and names the
// bad argument, nothing on stdout.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "process.hpp"

namespace hc_test {

inline void check_usage_error(const std::string& exe, const std::string& program, const std::vector<std::string>& args,
                              const std::string& named) {
    std::string shown;
    for (const std::string& a : args) shown += "[" + a + "] ";
    INFO(program << " " << shown);
    const Run r = run(exe, args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(count_lines(r.err) == 1);
    CHECK(r.err.rfind(program + ": ", 0) == 0);
    CHECK(r.err.find(named) != std::string::npos);
    CHECK(r.out.empty());
}

}  // namespace hc_test
