// SPDX-License-Identifier: MIT
// sbot_monitor's table from the codec's own frames (no CAN needed): the controller's state and
// strategy from HOST_STATUS, the LEDs it commands, the boards' health, stale devices after the
// stale limit, malformed frames by kind, and the bus load of a window.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "bus_watch.hpp"
#include "swarmbot/hal/socketcan/state_report.hpp"
#include "table.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

// The cells of robot k's row.
std::vector<std::string> row(const std::string& table, std::size_t k) {
    std::size_t at = 0;
    for (std::size_t line = 0; line < k + 2; ++line) at = table.find('\n', at) + 1;
    const std::string text = table.substr(at, table.find('\n', at) - at);
    std::vector<std::string> cells;
    for (std::size_t start = 0;;) {
        const std::size_t bar = text.find(" | ", start);
        std::string cell = text.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
        cell.erase(cell.find_last_not_of(' ') + 1);
        cells.push_back(cell);
        if (bar == std::string::npos) return cells;
        start = bar + 3;
    }
}

void feed_boards(sbot_monitor::BusWatch& w, std::uint16_t tick, const BoardStatuses& status = {}) {
    SensorFrames frames{};
    const std::size_t n = encode_sensor_frames(SensorSnapshot{}, tick, status, frames);
    for (std::size_t i = 0; i < n; ++i) w.take(frames[i]);
}

}  // namespace

TEST_CASE("sbot_monitor's table: state, strategy, LEDs, health, stale devices, malformed frames and load", "[monitor]") {
    std::vector<sbot_monitor::BusWatch> robots(2);
    robots[0].interface = "vcan0";
    robots[1].interface = "vcan1";
    ActuatorCommands c;
    c.leds = {Colour::red, Colour::red, Colour::off, Colour::green, Colour::blue, Colour::off, Colour::off, Colour::red};
    const HostReport lead{active_state_value("Lead s-bot / Rotate"), static_cast<std::uint8_t>(value_of(strategy_values, "coordination"))};
    for (const Frame& f : encode_commands(c, 41, HostState::active, host_flag_invalid_frames, nullptr, lead)) robots[0].take(f);
    BoardStatuses status{};
    for (auto& s : status) s.state = BoardState::operational;
    feed_boards(robots[0], 41, status);
    Frame bad = encode_commands(c, 42, HostState::active)[0];
    bad.data[0] ^= 1;  // its CRC no longer matches
    robots[0].take(bad);
    robots[0].end_window(0.5);

    const std::string t = sbot_monitor::table(robots);
    INFO(t);
    const auto r0 = row(t, 0);
    REQUIRE(r0.size() == 11);
    using Cells = std::vector<std::string>;
    CHECK(Cells(r0.begin(), r0.end() - 1) == Cells{"0", "vcan0", "active", "41", "Lead s-bot / Rotate", "coordination", "rr-gb--r",
                                                   "ok; host saw InvalidFrames", "-", "1 (bad_crc 1)"});
    // 5 host frames and 21 board frames (no blobs) in half a second at 1 Mbit/s.
    std::uint64_t nominal = 0;
    for (const auto& m : messages)
        if (m.name != "CAMERA_BLOB") nominal += frame_bits_nominal(m.dlc);
    nominal += frame_bits_nominal(spec(Msg::traction_cmd).dlc);  // the corrupted one
    char load[32];
    std::snprintf(load, sizeof load, "%.2f-", 100.0 * static_cast<double>(nominal) / 0.5e6);
    CHECK(r0[10].rfind(load, 0) == 0);
    // Nothing heard on the second bus.
    CHECK(row(t, 1) == Cells{"1", "vcan1", "unseen", "-", "-", "-", "-", "no boards", "all", "0", "0.00-0.00%"});

    // The boards fall silent: stale after the limit (3 cycles), a board in error is named.
    for (int i = 0; i < 3; ++i) robots[0].boards.advance();
    CHECK(row(sbot_monitor::table(robots), 0)[8] == "all");
    status[2].error_flags = board_error_over_current;
    feed_boards(robots[0], 42, status);
    const auto again = row(sbot_monitor::table(robots), 0);
    CHECK(again[7] == "device_error gripper; host saw InvalidFrames");
    CHECK(again[8] == "-");

    // Before the controller starts: no state, no strategy.
    for (const Frame& f : encode_commands(c, 43, HostState::inactive)) robots[1].take(f);
    const auto r1 = row(sbot_monitor::table(robots), 1);
    CHECK(Cells(r1.begin() + 2, r1.begin() + 7) == Cells{"inactive", "43", "none", "-", "rr-gb--r"});
}
