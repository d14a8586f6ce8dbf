// SPDX-License-Identifier: MIT
#pragma once
// Text from a command line or a file as a one-line error shows it: control bytes (newline,
// carriage return, escape, ...) as \xNN, so that the error stays one line and cannot move a
// terminal's cursor. The programs' printable() and quoted() (examples/common) are these.

#include <string>
#include <string_view>

namespace swarmbot::experiment {

inline std::string printable_text(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f) {
            static constexpr char hex[] = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += ch;
        }
    }
    return out;
}

// printable_text(text) in single quotes, as errors name files and values.
inline std::string quoted_text(std::string_view text) {
    std::string out(1, '\'');
    out += printable_text(text);
    out += '\'';
    return out;
}

}  // namespace swarmbot::experiment
