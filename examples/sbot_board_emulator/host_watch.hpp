// SPDX-License-Identifier: MIT
#pragma once
// What the emulator learns about one robot's host from its HOST_STATUS messages: the answer to
// take for a tick, and everything that says the run is no longer the in-process one (a second
// host, answers for other ticks, restarts, safe stops) or that the bus was attacked (the host's
// own findings, reported in its HostFlag bits).

#include <cstdint>
#include <optional>

#include "swarmbot/hal/socketcan/codec.hpp"

namespace swarmbot::board_emulator {

enum class Heard : std::uint8_t { nothing, answer, wants_resend };

struct HostCounts {
    std::uint32_t answers = 0;              // answers taken
    std::uint32_t late = 0;                 // answers for another tick than the one awaited (not a repeat)
    std::uint32_t repeated = 0;             // identical copies of an answer already taken (re-sent answers)
    std::uint32_t conflicting = 0;          // a different answer for a tick already answered: a second host
    std::uint32_t incomplete = 0;           // answers whose command frames did not all arrive
    std::uint32_t waiting = 0;              // waiting or stalled heartbeats (no whole tick at the host)
    std::uint32_t safe_stops = 0;           // answers in safe_stop after the first active one
    std::uint32_t restarts = 0;             // announcements (inactive) after the host had answered
    std::uint32_t foreign_board_frames = 0; // board frames on this bus that the emulator did not send
};

class HostWatch {
public:
    // A HOST_STATUS taken in by the decoder. `wanted`: lockstep, the tick whose answer is awaited.
    Heard on_message(const socketcan::HostMessage& m, std::optional<std::uint16_t> wanted, long now_ms) {
        using socketcan::HostState;
        last_heard_ms_ = now_ms;
        heard_ = true;
        // The host reports what it saw since the boards' run began; an announcement (before the
        // run, or of a restarted host) says nothing of this run.
        if (m.state != HostState::inactive && !over_) flags_ = static_cast<std::uint8_t>(flags_ | m.flags);
        last_flags_ = m.flags;
        last_state_ = m.state;
        last_tick_ = m.tick;
        if (m.state == HostState::inactive) {
            if (answered_ && !announcing_ && !over_) ++counts_.restarts;
            announcing_ = true;
            return wanted ? Heard::wants_resend : Heard::nothing;
        }
        announcing_ = false;
        if (!socketcan::answers_tick(m.state)) {
            if (!over_) ++counts_.waiting;
            return wanted ? Heard::wants_resend : Heard::nothing;
        }
        if (!m.complete) {
            ++counts_.incomplete;
            return wanted ? Heard::wants_resend : Heard::nothing;
        }
        if (answered_ && m.tick == last_answer_.tick) {
            if (m.frames == last_answer_.frames) ++counts_.repeated;
            else ++counts_.conflicting;
            return Heard::nothing;
        }
        if (over_) return Heard::nothing;  // after the trial: only copies of the answers taken count
        if (wanted && m.tick != *wanted) {
            ++counts_.late;
            return Heard::nothing;
        }
        last_answer_ = m;
        answered_ = true;
        ++counts_.answers;
        if (m.state == HostState::safe_stop && seen_active_) ++counts_.safe_stops;
        if (m.state == HostState::active) seen_active_ = true;
        return Heard::answer;
    }
    void on_foreign_board_frame() { ++counts_.foreign_board_frames; }
    // The trial ended: what the host says from now on (a clocked firmware safe-stops when the
    // boards fall silent) is not the trial's, except copies of its answers and other senders.
    void trial_over() { over_ = true; }

    const ActuatorCommands& commands() const { return answered_ ? last_answer_.commands : safe_; }
    const HostCounts& counts() const { return counts_; }
    // HostFlag bits the host reported during this run.
    std::uint8_t new_flags() const { return flags_; }
    long last_heard_ms() const { return last_heard_ms_; }
    bool heard() const { return heard_; }
    socketcan::HostState last_state() const { return last_state_; }
    std::uint8_t last_flags() const { return last_flags_; }  // of the latest message, whatever its state
    std::uint16_t last_tick() const { return last_tick_; }

private:
    HostCounts counts_{};
    socketcan::HostMessage last_answer_{};
    bool answered_ = false;
    bool seen_active_ = false;
    bool announcing_ = false;
    bool heard_ = false;
    bool over_ = false;
    std::uint8_t flags_ = 0;
    std::uint8_t last_flags_ = 0;
    long last_heard_ms_ = 0;
    socketcan::HostState last_state_ = socketcan::HostState::inactive;
    std::uint16_t last_tick_ = 0;
    ActuatorCommands safe_ = ActuatorCommands::safe();
};

}  // namespace swarmbot::board_emulator
