// SPDX-License-Identifier: MIT
// Must NOT compile: a signal name the protocol table does not have (a typo, or a row renamed).
#include "swarmbot/hal/socketcan/codec.hpp"

int main() {
    swarmbot::socketcan::Frame f = swarmbot::socketcan::empty_frame(swarmbot::socketcan::Msg::traction_cmd);
    swarmbot::socketcan::set_raw(f, swarmbot::socketcan::sig(swarmbot::socketcan::Msg::traction_cmd, "LeftSpeedCommand"), 1);
    return static_cast<int>(f.data[0]);
}
