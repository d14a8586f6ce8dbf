// SPDX-License-Identifier: MIT
#pragma once
// The boards' status frames (STATUS_TRACTION .. STATUS_CAMERA, one layout), encode beside decode:
// the board's tick, its error flags and its state. Signals addressed by name (protocol.hpp).
// No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/e2e.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"
#include "swarmbot/hal/socketcan/signal_codec.hpp"

namespace swarmbot::socketcan {

enum class BoardState : std::uint8_t { booting = 0, operational = 1, safe_state = 2, fault = 3 };

// Error flags of a board's status frame (bits of ErrorFlags, byte 2 of the status frame).
enum BoardError : std::uint8_t {
    board_error_over_current = 1u << 0,
    board_error_over_temperature = 1u << 1,
    board_error_sensor_fault = 1u << 2,
    board_error_command_timeout = 1u << 3,
    board_error_supply_voltage = 1u << 4,
    board_error_internal = 1u << 5,
};
inline constexpr std::size_t board_error_count = 6;

struct BoardStatus {
    std::uint8_t error_flags = 0;  // BoardError bits
    BoardState state = BoardState::operational;
};

constexpr Node board_node(Device d) { return static_cast<Node>(static_cast<unsigned>(d) + 1); }
constexpr Device node_device(Node n) { return static_cast<Device>(static_cast<unsigned>(n) - 1); }
constexpr Msg status_msg(Device d) { return static_cast<Msg>(static_cast<unsigned>(Msg::status_traction) + static_cast<unsigned>(d)); }

namespace detail {
// The Err* flags in the order of their BoardError bits.
inline constexpr std::size_t error_flag_first = signal_run(Msg::status_traction, std::array<std::string_view, board_error_count>{
    "ErrOverCurrent", "ErrOverTemperature", "ErrSensorFault", "ErrCommandTimeout", "ErrSupplyVoltage", "ErrInternal"});
// Every board's status message has the same rows (board_status_signals): STATUS_TRACTION's
// names address them all.
static_assert([] {
    for (std::size_t d = 0; d < board_count; ++d)
        if (spec(status_msg(static_cast<Device>(d))).signals.data() != spec(Msg::status_traction).signals.data()) return false;
    return true;
}());
}  // namespace detail

// A board's status frame, sealed, without an authentication code (encode_sensor_frames sets it).
inline Frame encode_status(Device d, std::uint16_t tick, BoardStatus s) {
    const Msg m = status_msg(d);
    Frame f = empty_frame(m);
    set_raw(f, sig(Msg::status_traction, "Tick"), tick);
    for (std::size_t b = 0; b < board_error_count; ++b) set_raw(f, sig_at(m, detail::error_flag_first + b), (s.error_flags >> b) & 1u);
    set_raw(f, sig(Msg::status_traction, "BoardState"), static_cast<std::int64_t>(s.state) & 3);
    seal(f, spec(m), tick);
    return f;
}
// The tick a status frame opens, and the state its board reports.
inline std::uint16_t decode_status_tick(const Frame& f) { return static_cast<std::uint16_t>(get_raw(f, sig(Msg::status_traction, "Tick"))); }
inline BoardState decode_board_state(const Frame& f) { return static_cast<BoardState>(get_raw(f, sig(Msg::status_traction, "BoardState"))); }
inline BoardStatus decode_status(const Frame& f) {
    std::uint8_t flags = 0;
    for (std::size_t b = 0; b < board_error_count; ++b)
        flags = static_cast<std::uint8_t>(flags | (get_raw(f, sig_at(Msg::status_traction, detail::error_flag_first + b)) << b));
    return BoardStatus{flags, decode_board_state(f)};
}

// The authentication code a status frame carries.
inline std::uint32_t status_mac(const Frame& f) { return static_cast<std::uint32_t>(get_raw(f, sig(Msg::status_traction, "AuthMac"))); }
inline void set_status_mac(Frame& f, std::uint32_t mac) { set_raw(f, sig(Msg::status_traction, "AuthMac"), mac); }

}  // namespace swarmbot::socketcan
