// SPDX-License-Identifier: MIT
#pragma once
// A user's CAN message (docs/extending.md): the traction board reports its battery on
// BATTERY_STATUS, in the traction board's identifier block. The message is declared once, as a
// row of the protocol's own kind; its DBC is generated with the s-bot's messages, and the
// codec's functions encode and decode it by signal name.

#include <array>

#include "swarmbot/hal/socketcan/dbc_writer.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace user {

namespace can = swarmbot::socketcan;

inline constexpr std::array<can::SignalSpec, 3> battery_signals{{
    {"BatteryVoltage", 0, 14, false, 0.001, 0.0, 0.0, 16.383, "V", "Battery voltage"},
    {"Charging", 14, 1, false, 1.0, 0.0, 0.0, 1.0, "", "The charger is connected", can::flag_values},
    {"BatteryTemperature", 16, 8, true, 1.0, 0.0, -40.0, 85.0, "degC", "Battery temperature"},
}};

inline constexpr std::array<can::MessageSpec, 1> battery_messages{{
    {0x101, "BATTERY_STATUS", 3, can::Node::traction, can::node_bit(can::Node::host), 1000, "Battery state of the traction board",
     battery_signals},
}};

// The s-bot's protocol with BATTERY_STATUS added.
inline constexpr auto protocol = can::extend_table(can::messages, battery_messages);
static_assert(can::table_is_consistent(protocol), "BATTERY_STATUS overlaps a signal or an identifier of the s-bot's protocol");

struct BatteryStatus {
    double voltage = 0.0;      // V
    bool charging = false;
    double temperature = 0.0;  // degC
};

inline const can::SignalSpec& battery_signal(std::string_view name) {
    return *can::find_signal(battery_messages[0], name);
}

inline can::Frame encode(const BatteryStatus& b) {
    can::Frame f;
    f.id = battery_messages[0].id;
    f.len = battery_messages[0].dlc;
    can::set_physical(f, battery_signal("BatteryVoltage"), b.voltage);
    can::set_physical(f, battery_signal("Charging"), b.charging ? 1.0 : 0.0);
    can::set_physical(f, battery_signal("BatteryTemperature"), b.temperature);
    return f;
}

inline BatteryStatus decode(const can::Frame& f) {
    return {can::get_physical(f, battery_signal("BatteryVoltage")), can::get_physical(f, battery_signal("Charging")) != 0.0,
            can::get_physical(f, battery_signal("BatteryTemperature"))};
}

}  // namespace user
