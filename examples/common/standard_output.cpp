// SPDX-License-Identifier: MIT
#include "standard_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace swarmbot::programs {

int checked_stdout_status(const char* program, int status, int failure_status) {
    errno = 0;
    const bool flushed = std::fflush(stdout) == 0;
    const int err = errno;
    if (flushed && std::ferror(stdout) == 0) return status;
    // An earlier write may have failed (ferror) with errno long overwritten since.
    std::fprintf(stderr, "%s: cannot write standard output: %s\n", program,
                 !flushed && err != 0 ? std::strerror(err) : "a write failed");
    return status != 0 ? status : failure_status;
}

}  // namespace swarmbot::programs
