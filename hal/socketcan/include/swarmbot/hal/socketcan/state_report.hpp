// SPDX-License-Identifier: MIT
#pragma once
// HOST_STATUS's ActiveState and Strategy for a Controller: each state of the controller's machine
// is looked up once in active_state_values by its full path (hsm::Machine::state_path) when the
// report is made, so that reading the report, once per HOST_STATUS, is one array index. The
// controller's tick is untouched: the report only reads Machine::active(). No allocation.

#include <array>
#include <cstdint>
#include <string_view>

#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/socketcan_hal.hpp"
#include "swarmbot/hsm/tree.hpp"

namespace swarmbot::socketcan {

// The ActiveState value of the state whose full path is `path`; active_state_other when the
// table does not list it.
constexpr std::uint8_t active_state_value(std::string_view path) {
    const std::int32_t v = value_of(active_state_values, path);
    return v < 0 || v == active_state_none ? active_state_other : static_cast<std::uint8_t>(v);
}

// The ActiveState value of every state of machine M, by state id.
template <class M>
std::array<std::uint8_t, M::state_count> active_state_values_of() {
    std::array<std::uint8_t, M::state_count> out{};
    for (std::size_t id = 0; id < M::state_count; ++id) {
        char path[96];
        const std::size_t n = M::state_path(static_cast<hsm::StateId>(id), path, sizeof path);
        out[id] = n < sizeof path ? active_state_value(path) : active_state_other;
    }
    return out;
}

// The report of a Controller<Strategy, HAL> (anything with machine().active() and a `strategy`
// with a `name`): give source() to SocketCanHAL::set_report_source. It must outlive that use.
// A strategy the Strategy table does not list cannot be reported: known() is false, and the
// report says ActiveState none.
template <class Controller>
class ControllerReport {
public:
    explicit ControllerReport(const Controller& c)
        : controller_(c), states_(active_state_values_of<typename Controller::machine_type>()),
          strategy_(value_of(strategy_values, Controller::strategy::name)) {}

    bool known() const { return strategy_ >= 0; }
    HostReport now() const {
        const hsm::StateId s = controller_.machine().active();
        if (!known() || s == hsm::no_state) return HostReport{active_state_none, 0};
        return HostReport{states_[s], static_cast<std::uint8_t>(strategy_)};
    }
    HostReportSource source() const { return HostReportSource{&read, this}; }

private:
    static HostReport read(const void* self) { return static_cast<const ControllerReport*>(self)->now(); }

    const Controller& controller_;
    std::array<std::uint8_t, Controller::machine_type::state_count> states_;
    std::int32_t strategy_;
};

}  // namespace swarmbot::socketcan
