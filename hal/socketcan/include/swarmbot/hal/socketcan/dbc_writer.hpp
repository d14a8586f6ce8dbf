// SPDX-License-Identifier: MIT
#pragma once
// Writes the message table as a Vector DBC file. hal/socketcan/sbot.dbc is this output,
// committed; a test regenerates it and compares, and canmatrix reads it independently.
// (Not for the control loop: it builds a std::string.)

#include <cstdio>
#include <span>
#include <string>

#include "swarmbot/hal/socketcan/protocol.hpp"

namespace swarmbot::socketcan {

namespace detail {
inline std::string dbc_number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}
inline std::string dbc_quoted(std::string_view s) {
    std::string out = "\"";
    for (char c : s) out += (c == '"') ? '\'' : c;
    out += '"';
    return out;
}
inline std::string dbc_receivers(std::uint8_t mask) {
    std::string out;
    for (std::size_t n = 0; n < node_count; ++n)
        if (mask & (1u << n)) {
            if (!out.empty()) out += ',';
            out += node_names[n];
        }
    return out.empty() ? "Vector__XXX" : out;
}
}  // namespace detail

// Appends pieces to a string (one append per piece: also keeps GCC 12's -Wrestrict quiet,
// which misfires on chains of std::string operator+).
template <class... Parts>
void cat(std::string& d, const Parts&... parts) {
    (d.append(std::string_view(parts)), ...);
}

// The DBC of a message table: the s-bot's own (sbot.dbc) by default, or a user's table that
// extends it (docs/extending.md).
inline std::string write_dbc(std::span<const MessageSpec> table = messages) {
    using detail::dbc_number;
    using detail::dbc_quoted;
    using std::to_string;
    std::string d;
    cat(d, "VERSION \"swarmbot s-bot CAN protocol 1.0\"\n\n");
    cat(d, "NS_ :\n\tNS_DESC_\n\tCM_\n\tBA_DEF_\n\tBA_\n\tVAL_\n\tBA_DEF_DEF_\n\n");
    cat(d, "BS_:\n\n", "BU_:");
    for (auto n : node_names) cat(d, " ", n);
    cat(d, "\n\n");
    for (const auto& m : table) {
        cat(d, "BO_ ", to_string(m.id), " ", m.name, ": ", to_string(m.dlc), " ", node_names[static_cast<std::size_t>(m.sender)], "\n");
        for (const auto& s : m.signals) {
            cat(d, " SG_ ", s.name, " : ", to_string(s.start), "|", to_string(s.length), "@1", s.is_signed ? "-" : "+", " (",
                dbc_number(s.factor), ",", dbc_number(s.offset), ") [", dbc_number(s.min), "|", dbc_number(s.max), "] ",
                dbc_quoted(s.unit), " ", detail::dbc_receivers(m.receivers), "\n");
        }
        cat(d, "\n");
    }
    cat(d, "CM_ \"The s-bot's internal CAN bus: classic CAN 2.0A, 1 Mbit/s, one bus per robot. Generated from "
           "hal/socketcan/include/swarmbot/hal/socketcan/protocol.hpp; do not edit by hand.\";\n");
    for (std::size_t n = 0; n < node_count; ++n) cat(d, "CM_ BU_ ", node_names[n], " ", dbc_quoted(node_comments[n]), ";\n");
    for (const auto& m : table) {
        cat(d, "CM_ BO_ ", to_string(m.id), " ", dbc_quoted(m.comment), ";\n");
        for (const auto& s : m.signals) cat(d, "CM_ SG_ ", to_string(m.id), " ", s.name, " ", dbc_quoted(s.comment), ";\n");
    }
    cat(d, "BA_DEF_  \"BusType\" STRING ;\n");
    cat(d, "BA_DEF_  \"Baudrate\" INT 0 1000000;\n");
    cat(d, "BA_DEF_ BO_  \"GenMsgCycleTime\" INT 0 65535;\n");
    cat(d, "BA_DEF_DEF_  \"BusType\" \"CAN\";\n");
    cat(d, "BA_DEF_DEF_  \"Baudrate\" 1000000;\n");
    cat(d, "BA_DEF_DEF_  \"GenMsgCycleTime\" 0;\n");
    cat(d, "BA_ \"BusType\" \"CAN\";\n");
    cat(d, "BA_ \"Baudrate\" 1000000;\n");
    for (const auto& m : table) cat(d, "BA_ \"GenMsgCycleTime\" BO_ ", to_string(m.id), " ", to_string(m.cycle_ms), ";\n");
    for (const auto& m : table) {
        for (const auto& s : m.signals) {
            if (s.values.empty()) continue;
            cat(d, "VAL_ ", to_string(m.id), " ", s.name);
            for (auto it = s.values.rbegin(); it != s.values.rend(); ++it) cat(d, " ", to_string(it->value), " ", dbc_quoted(it->name));
            cat(d, " ;\n");
        }
    }
    return d;
}

}  // namespace swarmbot::socketcan
