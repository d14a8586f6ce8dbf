// SPDX-License-Identifier: MIT
#pragma once
// HOST_STATUS, its encode beside its decode: the host's tick, state, what it has seen on its bus
// and what its controller does; and the authentication code over the tick's command frames.
// Signals addressed by name (protocol.hpp). No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "swarmbot/hal/socketcan/authentication.hpp"
#include "swarmbot/hal/socketcan/command_messages.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace swarmbot::socketcan {

// waiting and stalled: in lockstep, no whole board tick arrived since HostTick (the one answered
// last); the controller is paused. Waiting repeats the last commands, stalled (after the stale
// limit) commands the safe state. Neither answers a tick.
enum class HostState : std::uint8_t { inactive = 0, active = 1, safe_stop = 2, waiting = 3, stalled = 4 };

constexpr bool answers_tick(HostState s) { return s == HostState::active || s == HostState::safe_stop; }

// What the host has seen on its bus, reported in every HOST_STATUS (bits of its Seen* signals,
// in their order from bit 24; sticky: once seen, reported for the rest of the run).
enum HostFlag : std::uint8_t {
    host_flag_foreign_host = 1u << 0,    // frames of its own robot's host messages from another sender
    host_flag_board_conflict = 1u << 1,  // two different copies of a board frame in one tick
    host_flag_invalid_frames = 1u << 2,  // frames failing their CRC or the table
    host_flag_rx_overflow = 1u << 3,     // its socket dropped received frames
    host_flag_forged = 1u << 4,          // board ticks failing their authentication code
    host_flag_board_restart = 1u << 5,   // a board restarted after its first tick
};
inline constexpr std::size_t host_flag_count = 6;
// The Seen* signals in the order of their HostFlag bits.
inline constexpr std::array<std::string_view, host_flag_count> host_flag_signal_names{
    "SeenForeignHost", "SeenBoardConflict", "SeenInvalidFrames", "SeenRxOverflow", "SeenForgedFrames", "SeenBoardRestart"};

// What HOST_STATUS says the controller does: its active state (a value of active_state_values)
// and its strategy (a value of strategy_values); state_report.hpp derives them from a Controller.
struct HostReport {
    std::uint8_t active_state = active_state_none;
    std::uint8_t strategy = 0;
    friend constexpr bool operator==(const HostReport&, const HostReport&) = default;
};

// HOST_STATUS's values but its authentication code.
struct HostStatus {
    std::uint16_t tick = 0;
    HostState state = HostState::inactive;
    std::uint8_t flags = 0;  // HostFlag bits
    HostReport report{};
};

namespace detail {
inline constexpr std::size_t host_flag_first = signal_run(Msg::host_status, host_flag_signal_names);
}  // namespace detail

// HOST_STATUS without its authentication code (0), unsealed.
inline Frame encode_host_status(const HostStatus& s) {
    Frame f = empty_frame(Msg::host_status);
    set_raw(f, sig(Msg::host_status, "HostTick"), s.tick);
    set_raw(f, sig(Msg::host_status, "HostState"), static_cast<std::int64_t>(s.state));
    for (std::size_t b = 0; b < host_flag_count; ++b) set_raw(f, sig_at(Msg::host_status, detail::host_flag_first + b), (s.flags >> b) & 1u);
    set_raw(f, sig(Msg::host_status, "ActiveState"), s.report.active_state);
    set_raw(f, sig(Msg::host_status, "Strategy"), s.report.strategy);
    return f;
}
inline HostStatus decode_host_status(const Frame& f) {
    HostStatus s;
    s.tick = static_cast<std::uint16_t>(get_raw(f, sig(Msg::host_status, "HostTick")));
    s.state = static_cast<HostState>(get_raw(f, sig(Msg::host_status, "HostState")));
    for (std::size_t b = 0; b < host_flag_count; ++b)
        s.flags = static_cast<std::uint8_t>(s.flags | (get_raw(f, sig_at(Msg::host_status, detail::host_flag_first + b)) << b));
    s.report.active_state = static_cast<std::uint8_t>(get_raw(f, sig(Msg::host_status, "ActiveState")));
    s.report.strategy = static_cast<std::uint8_t>(get_raw(f, sig(Msg::host_status, "Strategy")));
    return s;
}

// The authentication code of a host tick: over its command frames and HOST_STATUS, with `key`.
inline std::uint32_t host_mac(const MacKey& key, std::uint16_t tick, const CommandFrames& f) {
    const std::array<const Frame*, command_frame_count> p{&f[0], &f[1], &f[2], &f[3], &f[4]};
    return tick_mac(key, MacDomain::host, tick, p);
}
inline void set_host_mac(Frame& host_status, std::uint32_t mac) { set_raw(host_status, sig(Msg::host_status, "AuthMac"), mac); }
inline std::uint32_t host_status_mac(const Frame& host_status) {
    return static_cast<std::uint32_t>(get_raw(host_status, sig(Msg::host_status, "AuthMac")));
}

}  // namespace swarmbot::socketcan
