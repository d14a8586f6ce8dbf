// SPDX-License-Identifier: MIT
#pragma once
// One board's frames of one tick, as the host collects them (SnapshotAssembler): a status frame
// opens the board's tick (whole tick number), its data frames follow with the tick modulo 16.
// Every place ("slot") of a board's tick is filled once; an identical second copy is a repeat, a
// different one a conflict (a second sender), kept as the alternative that authentication may
// prove genuine. No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/camera_list.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"

namespace swarmbot::socketcan {

// Slots of a board's tick: 0 its status, then its data messages in table order (1..4), and for
// the camera its blob frames by index from slot 2 (CAMERA_LIGHT is slot 1).
inline constexpr std::size_t blob_slot_base = 2;
inline constexpr std::size_t max_board_slots = blob_slot_base + max_blob_frames;
using SlotMask = std::uint16_t;
static_assert(max_board_slots <= 16);

constexpr Device board_of(Msg m) { return node_device(spec(m).sender); }

// The slot of a board message other than CAMERA_BLOB.
constexpr std::size_t slot_of_message(Msg m) {
    if (m >= Msg::status_traction) return 0;
    std::size_t slot = 1;
    for (std::size_t i = 0; i < static_cast<std::size_t>(m); ++i)
        if (messages[i].sender == spec(m).sender) ++slot;
    return slot;
}
inline constexpr std::array<std::uint8_t, message_count> message_slots = [] {
    std::array<std::uint8_t, message_count> s{};
    for (std::size_t i = 0; i < message_count; ++i) s[i] = static_cast<std::uint8_t>(slot_of_message(static_cast<Msg>(i)));
    return s;
}();
constexpr std::size_t slot_of(Msg m) { return message_slots[static_cast<std::size_t>(m)]; }
static_assert(slot_of(Msg::proximity_d) == 4 && slot_of(Msg::camera_light) == 1 && slot_of(Msg::status_camera) == 0);

// The slots a board's tick needs: its status and data, and for the camera as many blob frames as
// its CAMERA_LIGHT announces (unknown until it arrived: then the light's slot is missing anyway).
inline constexpr std::array<std::uint16_t, board_count> board_data_slots = [] {
    std::array<std::uint16_t, board_count> out{};
    for (std::size_t d = 0; d < board_count; ++d) {
        std::uint16_t m = 1;
        for (std::size_t i = 0; i < message_count; ++i) {
            const Msg msg = static_cast<Msg>(i);
            if (messages[i].sender == board_node(static_cast<Device>(d)) && msg < Msg::camera_blob)
                m = static_cast<std::uint16_t>(m | (1u << slot_of_message(msg)));
        }
        out[d] = m;
    }
    return out;
}();
constexpr SlotMask data_slots(Device d) { return board_data_slots[static_cast<std::size_t>(d)]; }

struct BoardTick {
    bool open = false;
    std::uint16_t tick = 0;
    std::uint32_t opened_cycle = 0;  // the host's read cycle in which its status arrived
    SlotMask present = 0;
    SlotMask alternatives = 0;  // slots that also hold a different second copy
    bool code_failed = false;      // whole, but its authentication code did not verify (yet)
    CameraList camera{};           // the camera's blob list (camera only)
    std::array<Frame, max_board_slots> frame{};
    std::array<Frame, max_board_slots> alternative{};

    static BoardTick opened(std::uint16_t t, std::uint32_t cycle) {
        BoardTick b;
        b.open = true;
        b.tick = t;
        b.opened_cycle = cycle;
        return b;
    }
    bool has(std::size_t slot) const { return (present >> slot) & 1u; }
    SlotMask needed(Device d) const {
        return static_cast<SlotMask>(data_slots(d) | (((1u << camera.frames_expected()) - 1u) << blob_slot_base));
    }
    bool complete(Device d) const { return open && (present & needed(d)) == needed(d); }
    // A data frame (not the status) of this tick arrived.
    bool holds_data() const { return open && (present & ~SlotMask{1}) != 0; }
};

// Outcome of putting a frame into a slot.
enum class SlotPut : std::uint8_t { filled, repeated, conflicting };

inline SlotPut put_frame(BoardTick& b, std::size_t slot, const Frame& f) {
    const SlotMask bit = static_cast<SlotMask>(1u << slot);
    if (b.present & bit) {
        if (b.frame[slot] == f) return SlotPut::repeated;
        b.alternative[slot] = f;
        b.alternatives = static_cast<SlotMask>(b.alternatives | bit);
        return SlotPut::conflicting;
    }
    b.frame[slot] = f;
    b.present = static_cast<SlotMask>(b.present | bit);
    return SlotPut::filled;
}

// The board tick's frames in the protocol's order (status, data, blobs), for its code.
inline std::uint32_t board_tick_mac(const MacKey& key, const BoardTick& b, Device d) {
    std::array<const Frame*, max_board_slots> p{};
    std::size_t n = 0;
    const SlotMask need = b.needed(d);
    for (std::size_t s = 0; s < max_board_slots; ++s)
        if ((need >> s) & 1u) p[n++] = &b.frame[s];
    return tick_mac(key, MacDomain::boards, b.tick, std::span<const Frame* const>(p.data(), n));
}

// Whether the tick carries the robot's code; conflicting copies that make it verify replace the
// first ones (find_verifying_swap says which combinations are tried).
inline bool authenticate(const MacKey& key, BoardTick& b, Device d) {
    const auto code = [](const BoardTick& t) { return status_mac(t.frame[0]); };
    return find_verifying_swap(b.alternatives, [&](unsigned swap) {
        BoardTick trial = b;
        for (std::size_t s = 0; s < max_board_slots; ++s)
            if ((swap >> s) & 1u) trial.frame[s] = b.alternative[s];
        if (board_tick_mac(key, trial, d) != code(trial)) return false;
        b.frame = trial.frame;
        return true;
    });
}

}  // namespace swarmbot::socketcan
