// SPDX-License-Identifier: MIT
#pragma once
// The --can row of the programs on CAN buses (sbot_firmware, sbot_board_emulator, sbot_monitor):
// interface names the kernel takes whole. A name of IFNAMSIZ characters or more would be cut
// and open another interface; a blank or a '/' is never a name.

#include <net/if.h>

#include <string>
#include <string_view>

#include "flag_table.hpp"

namespace swarmbot::programs {

inline bool interface_name_valid(std::string_view name) {
    return !name.empty() && name.size() < IFNAMSIZ && name.find_first_of(" /\t,") == std::string_view::npos;
}

// --can IF: one interface.
inline Flag can_interface_row(std::string help) {
    return {"--can", "IF", std::move(help),
            matching("an interface name of 1 to " + std::to_string(IFNAMSIZ - 1) + " characters", interface_name_valid), false,
            true};
}

// --can IF,IF,...: one interface per robot, robot k on the k-th, none twice.
inline Flag can_interfaces_row(std::string help) {
    return {"--can", "IF,IF,...", std::move(help),
            comma_list("interface names (1 to " + std::to_string(IFNAMSIZ - 1) + " characters) separated by commas, none twice",
                       interface_name_valid),
            false, true};
}

}  // namespace swarmbot::programs
