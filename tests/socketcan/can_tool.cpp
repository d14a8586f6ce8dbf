// SPDX-License-Identifier: MIT
// Test helper: prints the protocol from the codec's own table, for the checks that compare it
// with hal/socketcan/sbot.dbc through canmatrix.
//   can_tool dbc            the DBC generated from the table
//   can_tool table          the table as JSON (messages, signals, scalings, value tables)
//   can_tool frames SEED N  N ticks of random commands and sensor data encoded by the codec,
//                           as JSON: every frame (id, hex data) with the physical values the
//                           codec decodes from it
#include <cstdio>
#include <cstdlib>
#include <string>

#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/dbc_writer.hpp"
#include "swarmbot/random.hpp"
#include "test_data.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

std::string json_str(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    out += '"';
    return out;
}
std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

void print_table() {
    std::string o = "{\"messages\": [";
    bool first_m = true;
    for (const auto& m : messages) {
        o += first_m ? "\n" : ",\n";
        first_m = false;
        o += " {\"id\": " + std::to_string(m.id) + ", \"name\": " + json_str(m.name) + ", \"dlc\": " + std::to_string(m.dlc) +
             ", \"sender\": " + json_str(node_names[static_cast<std::size_t>(m.sender)]) + ", \"cycle_ms\": " + std::to_string(m.cycle_ms) +
             ", \"comment\": " + json_str(m.comment) + ", \"receivers\": [";
        bool fr = true;
        for (std::size_t n = 0; n < node_count; ++n)
            if (m.receivers & (1u << n)) {
                o += fr ? "" : ", ";
                o += json_str(node_names[n]);
                fr = false;
            }
        o += "], \"signals\": [";
        bool first_s = true;
        for (const auto& s : m.signals) {
            o += first_s ? "\n" : ",\n";
            first_s = false;
            o += "  {\"name\": " + json_str(s.name) + ", \"start\": " + std::to_string(s.start) + ", \"length\": " + std::to_string(s.length) +
                 ", \"signed\": " + (s.is_signed ? "true" : "false") + ", \"factor\": " + num(s.factor) + ", \"offset\": " + num(s.offset) +
                 ", \"min\": " + num(s.min) + ", \"max\": " + num(s.max) + ", \"unit\": " + json_str(s.unit) + ", \"comment\": " + json_str(s.comment) +
                 ", \"values\": {";
            bool fv = true;
            for (const auto& v : s.values) {
                o += fv ? "" : ", ";
                o += json_str(std::to_string(v.value)) + ": " + json_str(v.name);
                fv = false;
            }
            o += "}}";
        }
        o += "]}";
    }
    o += "\n], \"nodes\": [";
    for (std::size_t n = 0; n < node_count; ++n) {
        o += n ? ", " : "";
        o += json_str(node_names[n]);
    }
    o += "]}\n";
    std::fputs(o.c_str(), stdout);
}

void print_frame(std::string& o, const Frame& f, bool& first) {
    o += first ? "\n" : ",\n";
    first = false;
    char hex[17] = {};
    for (std::size_t i = 0; i < f.len; ++i) std::snprintf(hex + 2 * i, 3, "%02X", f.data[i]);
    const std::size_t idx = message_index(f.id);
    o += " {\"id\": " + std::to_string(f.id) + ", \"data\": \"" + hex + "\", \"valid\": " + (classify(f).valid ? "true" : "false") + ", \"signals\": {";
    bool fs = true;
    for (const auto& s : messages[idx].signals) {
        o += fs ? "" : ", ";
        o += json_str(s.name) + ": " + num(get_physical(f, s));
        fs = false;
    }
    o += "}}";
}

int print_frames(std::uint64_t seed, int ticks) {
    Random rng(seed);
    std::string o = "{\"frames\": [";
    bool first = true;
    for (int t = 0; t < ticks; ++t) {
        const ActuatorCommands c = test_data::random_commands(rng);
        const HostReport report{static_cast<std::uint8_t>(rng.below(32)), static_cast<std::uint8_t>(rng.below(4))};
        for (const Frame& f : encode_commands(c, static_cast<std::uint16_t>(t), HostState::active, 0, nullptr, report)) print_frame(o, f, first);
        const SensorSnapshot s = test_data::random_snapshot(rng);
        BoardStatuses st{};
        for (auto& b : st) b = BoardStatus{static_cast<std::uint8_t>(rng.below(64)), static_cast<BoardState>(rng.below(4))};
        SensorFrames frames{};
        const std::size_t n = encode_sensor_frames(s, static_cast<std::uint16_t>(t), st, frames);
        for (std::size_t i = 0; i < n; ++i) print_frame(o, frames[i], first);
    }
    o += "\n]}\n";
    std::fputs(o.c_str(), stdout);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "dbc") {
        std::fputs(write_dbc().c_str(), stdout);
        return 0;
    }
    if (mode == "table") {
        print_table();
        return 0;
    }
    if (mode == "frames" && argc == 4) return print_frames(std::strtoull(argv[2], nullptr, 10), std::atoi(argv[3]));
    std::fprintf(stderr, "usage: can_tool dbc | table | frames SEED TICKS\n");
    return 2;
}
