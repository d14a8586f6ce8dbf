// SPDX-License-Identifier: MIT
#pragma once
// Board side: collects the host's command frames of a tick until its HOST_STATUS (what a board,
// or the board emulator, receives), with a key only an authentic host tick. Decoding is the
// messages' own (command_messages.hpp, host_status_message.hpp). No allocation, no exceptions.

#include <array>
#include <cstddef>
#include <cstdint>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/authentication.hpp"
#include "swarmbot/hal/socketcan/classify.hpp"
#include "swarmbot/hal/socketcan/command_messages.hpp"
#include "swarmbot/hal/socketcan/e2e.hpp"
#include "swarmbot/hal/socketcan/frame.hpp"
#include "swarmbot/hal/socketcan/host_status_message.hpp"
#include "swarmbot/hal/socketcan/protocol.hpp"

namespace swarmbot::socketcan {

// One HOST_STATUS as the boards received it, with the commands of its tick when they all arrived.
struct HostMessage {
    std::uint16_t tick = 0;
    HostState state = HostState::inactive;
    std::uint8_t flags = 0;            // HostFlag bits
    HostReport report{};               // the controller's active state and strategy
    bool complete = false;             // the tick's four command frames arrived (and, with a key, verified)
    ActuatorCommands commands = ActuatorCommands::safe();  // when complete
    CommandFrames frames{};            // what arrived, HOST_STATUS last (for comparing duplicates)
};

// Why the board side ignored a host-range frame (besides Malformed kinds).
enum class HostReject : std::uint8_t {
    incomplete = 0,  // a HOST_STATUS whose tick's command frames did not all arrive
    conflicting,     // a second, different command frame for one tick: a second host
    forged,          // a HOST_STATUS whose authentication code is wrong
};
inline constexpr std::size_t host_reject_kind_count = 3;
constexpr const char* host_reject_name(HostReject r) {
    switch (r) {
        case HostReject::incomplete: return "incomplete";
        case HostReject::conflicting: return "conflicting";
        case HostReject::forged: return "forged";
    }
    return "?";
}
using HostRejectCounts = KindCounts<HostReject, host_reject_kind_count>;

enum class CommandFeed : std::uint8_t { staged, message, rejected, board_frame };

// Board side: collects the host's command frames (what a board, or the emulator, receives). The
// command frames of a tick are collected by their counter until the HOST_STATUS of that tick.
class CommandDecoder {
public:
    explicit CommandDecoder(const MacKey* key = nullptr) : key_(key) {}

    // Feeds one frame. `message`: a HOST_STATUS was taken in (last_message(); with a key only
    // when its code verified). `board_frame`: a valid frame of the boards' range (another board's,
    // or, for the emulator, somebody else's). Malformed host-range frames are counted.
    CommandFeed feed(const Frame& f) {
        const Classified c = classify(f);
        const bool host_range = !f.extended && f.id < 0x100;
        if (!c.valid) {
            if (host_range || c.index < message_count) {
                if (c.index < message_count && messages[c.index].sender != Node::host) return CommandFeed::board_frame;
                malformed_.add(c.why);
            }
            return CommandFeed::rejected;
        }
        const Msg m = static_cast<Msg>(c.index);
        if (m == Msg::host_status) return feed_status(f);
        if (c.index >= command_frame_count) return CommandFeed::board_frame;
        const std::uint8_t counter = frame_counter(f, spec(m));
        if (staged_mask_ != 0 && counter != staged_counter_) staged_mask_ = 0;  // a newer set began: the old one is incomplete
        staged_counter_ = counter;
        const std::uint8_t bit = static_cast<std::uint8_t>(1u << c.index);
        if (staged_mask_ & bit) {
            if (staged_[c.index] == f) return CommandFeed::staged;  // an identical repeat
            rejected_.add(HostReject::conflicting);
            alternative_[c.index] = f;
            alternative_mask_ = static_cast<std::uint8_t>(alternative_mask_ | bit);
            return CommandFeed::rejected;
        }
        staged_[c.index] = f;
        staged_mask_ = static_cast<std::uint8_t>(staged_mask_ | bit);
        alternative_mask_ = static_cast<std::uint8_t>(alternative_mask_ & ~bit);
        return CommandFeed::staged;
    }

    const HostMessage& last_message() const { return last_; }
    const ActuatorCommands& commands() const { return commands_; }  // of the latest complete message
    std::uint16_t host_tick() const { return last_.tick; }
    HostState host_state() const { return last_.state; }
    std::uint32_t host_status_count() const { return host_status_count_; }  // HOST_STATUS frames taken in
    const MalformedCounts& malformed() const { return malformed_; }
    const HostRejectCounts& rejected() const { return rejected_; }

private:
    CommandFeed feed_status(const Frame& f) {
        HostMessage msg;
        const HostStatus st = decode_host_status(f);
        msg.tick = st.tick;
        msg.state = st.state;
        msg.flags = st.flags;
        msg.report = st.report;
        msg.complete = staged_mask_ == 0x0F && staged_counter_ == (msg.tick & 0x0F);
        for (std::size_t i = 0; i < 4; ++i) msg.frames[i] = staged_[i];
        msg.frames[4] = f;
        const std::uint8_t alternatives = msg.complete ? alternative_mask_ : 0;
        if (key_ != nullptr) {
            if (!msg.complete) {  // nothing to verify the code with
                rejected_.add(HostReject::incomplete);
                return CommandFeed::rejected;
            }
            if (!verify(msg, alternatives)) {  // the commands stay: the genuine HOST_STATUS may follow
                rejected_.add(HostReject::forged);
                return CommandFeed::rejected;
            }
        } else if (!msg.complete) {
            rejected_.add(HostReject::incomplete);
        }
        staged_mask_ = 0;
        alternative_mask_ = 0;
        if (msg.complete) msg.commands = decode_command_data(msg.frames);
        last_ = msg;
        if (msg.complete) commands_ = msg.commands;
        ++host_status_count_;
        return CommandFeed::message;
    }

    // The code over the frames as staged, else with conflicting copies swapped in
    // (find_verifying_swap: a second host's frames may interleave with the genuine ones).
    bool verify(HostMessage& msg, std::uint8_t alternatives) const {
        const std::uint32_t mac = host_status_mac(msg.frames[4]);
        return find_verifying_swap(alternatives, [&](unsigned swap) {
            CommandFrames trial = msg.frames;
            for (std::size_t i = 0; i < 4; ++i)
                if (swap & (1u << i)) trial[i] = alternative_[i];
            if (host_mac(*key_, msg.tick, trial) != mac) return false;
            msg.frames = trial;
            return true;
        });
    }

    const MacKey* key_ = nullptr;
    CommandFrames staged_{};
    CommandFrames alternative_{};
    std::uint8_t staged_mask_ = 0;
    std::uint8_t alternative_mask_ = 0;
    std::uint8_t staged_counter_ = 0;
    HostMessage last_{};
    ActuatorCommands commands_ = ActuatorCommands::safe();
    std::uint32_t host_status_count_ = 0;
    MalformedCounts malformed_{};
    HostRejectCounts rejected_{};
};

}  // namespace swarmbot::socketcan
