// SPDX-License-Identifier: MIT
// HOST_STATUS's ActiveState and Strategy: every leaf state of every strategy's machine (both
// families) has its own value, named by its full path; the report of a Controller follows its
// machine; the board side decodes what the host encoded, at the signals' bit positions.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "swarmbot/controller.hpp"
#include "swarmbot/hal/socketcan/state_report.hpp"
#include "swarmbot/strategies.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace socketcan_test_state_report {

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

// Checks machine M's leaves against the table; adds the values they use to `used`.
template <class S>
void check_leaves(std::set<std::int32_t>& used) {
    using M = strategy_machine<S>;
    const auto values = active_state_values_of<M>();
    for (std::size_t id = 0; id < M::state_count; ++id) {
        char path[96];
        M::state_path(static_cast<hsm::StateId>(id), path, sizeof path);
        INFO(S::name << " (" << family_name(S::family) << "): " << path);
        if (!M::is_leaf(static_cast<hsm::StateId>(id))) {
            CHECK(values[id] == active_state_other);  // never active: not in the table
            continue;
        }
        REQUIRE(values[id] != active_state_other);
        CHECK(value_name(active_state_values, values[id]) == std::string(path));
        used.insert(values[id]);
    }
    CHECK(value_name(strategy_values, value_of(strategy_values, S::name)) == S::name);
}

}  // namespace

TEST_CASE("every leaf of every strategy's machine has its own ActiveState value, named by its full path", "[state_report]") {
    std::set<std::int32_t> used;
    check_leaves<strategies::study::Independent>(used);
    check_leaves<strategies::study::Basic>(used);
    check_leaves<strategies::study::Preemptive>(used);
    check_leaves<strategies::study::Coordination>(used);
    check_leaves<strategies::Independent>(used);
    check_leaves<strategies::Basic>(used);
    check_leaves<strategies::Preemptive>(used);
    check_leaves<strategies::Coordination>(used);
    // The table lists nothing else (but none and other), each name and value once.
    std::set<std::int32_t> values;
    std::set<std::string_view> names;
    for (const ValueName& v : active_state_values) {
        values.insert(v.value);
        names.insert(v.name);
        if (v.value != active_state_none && v.value != active_state_other) {
            INFO(v.name);
            CHECK(used.count(v.value) == 1);
        }
    }
    CHECK(values.size() == active_state_values.size());
    CHECK(names.size() == active_state_values.size());
    CHECK(active_state_value("A state nobody has") == active_state_other);
    CHECK(active_state_value("none") == active_state_other);
}

TEST_CASE("a Controller's report: none before its machine starts, then its active state and strategy", "[state_report]") {
    SocketCanHAL hal("swbnone0");  // never opened: start_in() does not touch the HAL
    using Ctl = Controller<strategies::Coordination, SocketCanHAL>;
    Ctl controller(hal, 1);
    const ControllerReport<Ctl> report(controller);
    REQUIRE(report.known());
    CHECK(report.now() == HostReport{active_state_none, 0});
    controller.start_in<LeadRotate<strategies::Coordination>>();
    CHECK(report.now() == HostReport{static_cast<std::uint8_t>(value_of(active_state_values, "Lead s-bot / Rotate")), 3});
    controller.start_in<FollowerRotate<strategies::Coordination>>();
    const HostReportSource source = report.source();
    CHECK(source.read(source.context) ==
          HostReport{static_cast<std::uint8_t>(value_of(active_state_values, "Follower s-bot / Rotate")), 3});

    using Basic = Controller<strategies::study::Basic, SocketCanHAL>;
    Basic basic(hal, 1);
    const ControllerReport<Basic> basic_report(basic);
    basic.start_in<Wait<strategies::study::Basic>>();
    CHECK(basic_report.now() == HostReport{7, 1});
}

TEST_CASE("HOST_STATUS carries the report at bits 19-23 and 30-31, the other signals where they were", "[state_report][codec]") {
    const HostReport r{static_cast<std::uint8_t>(value_of(active_state_values, "Follower s-bot / Connected Phototaxis")), 2};
    REQUIRE(r.active_state == 16);
    const CommandFrames frames = encode_commands(ActuatorCommands::safe(), 0x1234, HostState::waiting, host_flag_forged, nullptr, r);
    const Frame& h = frames[4];
    REQUIRE(classify(h).valid);
    CHECK(h.data[0] == 0x34);
    CHECK(h.data[1] == 0x12);
    CHECK(h.data[2] == ((16u << 3) | static_cast<unsigned>(HostState::waiting)));
    CHECK(h.data[3] == ((2u << 6) | (host_flag_forged)));
    CommandDecoder d;
    for (const Frame& f : frames) d.feed(f);
    CHECK(d.last_message().report == r);
    CHECK(d.last_message().tick == 0x1234);
    CHECK(d.last_message().state == HostState::waiting);
    CHECK(d.last_message().flags == host_flag_forged);
    // The highest values fit; a report left out is none.
    const CommandFrames top = encode_commands(ActuatorCommands::safe(), 1, HostState::active, 0x3F, nullptr, HostReport{active_state_other, 3});
    CHECK(classify(top[4]).valid);
    CHECK(top[4].data[3] == 0xFF);
    CommandDecoder e;
    for (const Frame& f : encode_commands(ActuatorCommands::safe(), 2, HostState::active)) e.feed(f);
    CHECK(e.last_message().report == HostReport{});
}

}  // namespace socketcan_test_state_report
