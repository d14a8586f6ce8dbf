// SPDX-License-Identifier: MIT
#pragma once
// Text from the command line or a file, as a one-line error message shows it; and lines of
// tables and messages formatted printf-style.

#include <cstdio>
#include <string>
#include <string_view>

namespace swarmbot::programs {

// `text` with control bytes (newline, carriage return, escape, ...) as \xNN, so that an error
// naming it stays one line and cannot move a terminal's cursor.
std::string printable(std::string_view text);

// printable(text) in single quotes, as errors name files and values.
std::string quoted(std::string_view text);

// printf-style formatting of one line of a table or message (up to 255 characters).
std::string formatted(const char* format, auto... args) {
    char buf[256];
    std::snprintf(buf, sizeof buf, format, args...);
    return buf;
}

}  // namespace swarmbot::programs
