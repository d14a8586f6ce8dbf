// SPDX-License-Identifier: MIT
#pragma once
// Bus load of the s-bot protocol, computed from the message table: frames and bits per robot
// per tick, with the worst-case bit stuffing of classic CAN.
//
// A standard (11-bit) data frame with n data bytes has 34 + 8n bits exposed to stuffing (SOF,
// identifier, RTR, IDE, r0, DLC, data, CRC) and 13 that are not (CRC delimiter, ACK slot and
// delimiter, 7 EOF bits, 3 bits of interframe space). In the worst case a stuff bit follows
// every 4 bits after the first 5: floor((34 + 8n - 1) / 4) stuff bits (Davis et al., "Controller
// Area Network (CAN) schedulability analysis: refuted, revisited and revised", 2007).

#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/units.hpp"

namespace swarmbot::socketcan {

constexpr std::uint32_t frame_bits_nominal(std::uint32_t data_bytes) { return 47u + 8u * data_bytes; }
constexpr std::uint32_t frame_bits_worst(std::uint32_t data_bytes) {
    return 47u + 8u * data_bytes + (34u + 8u * data_bytes - 1u) / 4u;
}
static_assert(frame_bits_worst(8) == 135 && frame_bits_worst(0) == 55);

struct BusLoad {
    std::uint32_t frames = 0;
    std::uint32_t bits_nominal = 0;  // without stuff bits
    std::uint32_t bits_worst = 0;    // worst-case stuffing
    // Of bits_worst: what the authentication codes' bytes cost (the frames without their AuthMac
    // bytes would be that much shorter; the codes are in the frames whether authentication is on
    // or not, 0 when it is off).
    std::uint32_t bits_worst_mac = 0;
    constexpr double load_worst(double bitrate_bps, double tick_s) const { return bits_worst / (bitrate_bps * tick_s); }
};

// Per robot per tick with `blobs` camera blobs (each message sent once per cycle, except
// CAMERA_BLOB, sent ceil(blobs / 2) times). Re-sent ticks (lockstep healing) come on top, only
// after a loss.
constexpr BusLoad bus_load_per_tick(std::size_t blobs) {
    BusLoad b;
    for (const auto& m : messages) {
        std::uint32_t times = 1;
        if (m.name == "CAMERA_BLOB") times = static_cast<std::uint32_t>((blobs + 1) / 2);
        b.frames += times;
        b.bits_nominal += times * frame_bits_nominal(m.dlc);
        b.bits_worst += times * frame_bits_worst(m.dlc);
        for (const auto& s : m.signals)
            if (s.name == "AuthMac") b.bits_worst_mac += times * (frame_bits_worst(m.dlc) - frame_bits_worst(m.dlc - s.length / 8u));
    }
    return b;
}

inline constexpr double can_bitrate_bps = 1e6;
inline constexpr double tick_period_s = control_period;
inline constexpr double bus_load_goal = 0.05;  // at most 5% of the bus per robot at 10 Hz
static_assert(bus_load_per_tick(max_blobs).load_worst(can_bitrate_bps, tick_period_s) <= bus_load_goal,
              "the s-bot protocol exceeds its bus-load budget");

}  // namespace swarmbot::socketcan
