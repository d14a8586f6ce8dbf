// SPDX-License-Identifier: MIT
#pragma once
// One robot's bus as sbot_monitor sees it: every frame is decoded by the protocol's own
// receivers, the host's frames (commands, HOST_STATUS) by the board side's CommandDecoder and the
// boards' by the host side's SnapshotAssembler, and its bits are counted for the bus load.

#include <cstdint>
#include <string>

#include "swarmbot/hal/socketcan/bus_load.hpp"
#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"

namespace sbot_monitor {

namespace sc = swarmbot::socketcan;

struct BusWatch {
    std::string interface;
    sc::CanSocket socket;
    sc::CommandDecoder host;       // the robot's host: HOST_STATUS and its commands
    sc::SnapshotAssembler boards;  // the robot's boards: their ticks, ages and statuses
    std::uint32_t frames = 0;      // every frame received
    std::uint32_t error_frames = 0;
    bool down = false;             // the socket failed (interface down or removed): reopened by refresh()
    // Bits received in the current load window, and the load of the last whole window.
    std::uint64_t window_bits_nominal = 0, window_bits_worst = 0;
    double load_nominal = 0.0, load_worst = 0.0;

    void take(const sc::Frame& f) {
        ++frames;
        window_bits_nominal += sc::frame_bits_nominal(f.len);
        window_bits_worst += sc::frame_bits_worst(f.len);
        if (!f.extended && f.id < 0x100) host.feed(f);  // the host's identifier range
        else boards.feed(f);
    }

    // Drains what the socket has queued.
    void drain() {
        if (down) return;
        for (;;) {
            sc::Frame f;
            const sc::RxResult r = socket.receive(f, 0);
            if (r.kind == sc::RxKind::frame) take(f);
            else if (r.kind == sc::RxKind::error_frame) ++error_frames;
            else {
                if (r.kind == sc::RxKind::failure) down = true;
                return;
            }
        }
    }

    // Ends a load window of `seconds`; reopens a failed socket.
    void end_window(double seconds) {
        load_nominal = static_cast<double>(window_bits_nominal) / (sc::can_bitrate_bps * seconds);
        load_worst = static_cast<double>(window_bits_worst) / (sc::can_bitrate_bps * seconds);
        window_bits_nominal = window_bits_worst = 0;
        if (down && socket.open(interface.c_str()).ok()) down = false;
    }
};

}  // namespace sbot_monitor
