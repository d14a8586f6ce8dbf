// SPDX-License-Identifier: MIT
#pragma once
// One robot's boards on its CAN interface: sends a tick's sensor frames (the codec's board side),
// sends them again when the host did not get them, and collects the host's commands
// (CommandDecoder) with what they reveal about the bus (HostWatch).
//
// The socket passes only the protocol's identifiers, the boards' range too: the kernel never
// returns a socket's own frames, so a board frame received here is another board's.

#include <algorithm>
#include <cstdint>
#include <ctime>
#include <span>
#include <optional>
#include <string>

#include "host_watch.hpp"
#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"

namespace swarmbot::board_emulator {

inline long monotonic_ms() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<long>(ts.tv_sec) * 1000L + ts.tv_nsec / 1000000L;
}

// Lockstep re-sends: a tick is sent again when its host reports it has no whole tick (waiting,
// stalled), announces itself (restarted) or sends an answer that did not arrive whole, at most
// every resend_min_interval_ms; when nothing at all came for resend_silent_ms; at most
// max_resends times per tick.
inline constexpr long resend_min_interval_ms = 100;
inline constexpr long resend_silent_ms = 1000;
inline constexpr std::uint32_t max_resends = 50;

class RobotLink {
public:
    RobotLink(std::string interface_name, const socketcan::MacKey* key) : name_(std::move(interface_name)), key_(key), decoder_(key) {}

    socketcan::CanError open() {
        socketcan::CanError e = socket_.open(name_.c_str());
        if (!e.ok()) return e;
        const auto filters = socketcan::protocol_filters();
        return socket_.set_filters(filters);
    }

    // The boards' frames of one tick; the first tick of a run says "booting" (a host that saw an
    // earlier run follows the new tick count).
    socketcan::CanError send_tick(const SensorSnapshot& s, std::uint16_t tick, bool first) {
        socketcan::BoardStatuses st{};
        if (first)
            for (auto& b : st) b.state = socketcan::BoardState::booting;
        sent_count_ = socketcan::encode_sensor_frames(s, tick, st, sent_, key_);
        sent_tick_ = tick;
        resends_this_tick_ = 0;
        last_send_ms_ = monotonic_ms();
        return send_again();
    }

    enum class Wait : std::uint8_t { got, timeout, failed };

    // Lockstep: receives until the host's whole answer for the tick last sent arrives (got), or
    // the deadline (monotonic ms) passes, sending the tick again when the host asks for it.
    Wait await_answer(long deadline_ms) {
        while (true) {
            const long now = monotonic_ms();
            if (now >= deadline_ms) return Wait::timeout;
            const long resend_at = std::max(last_send_ms_, watch_.last_heard_ms()) + resend_silent_ms;
            const long until = std::min(deadline_ms, resend_at);
            socketcan::Frame f;
            const socketcan::RxResult r = socket_.receive(f, until > now ? static_cast<int>(until - now) : 0);
            if (r.kind == socketcan::RxKind::failure) {
                error_ = r.error;
                return Wait::failed;
            }
            if (r.kind == socketcan::RxKind::timeout) {
                if (monotonic_ms() >= resend_at && resends_this_tick_ < max_resends && !resend()) return Wait::failed;
                continue;
            }
            if (r.kind != socketcan::RxKind::frame) continue;
            const Heard h = hear(f, sent_tick_);
            if (h == Heard::answer) return Wait::got;
            if (h == Heard::wants_resend && monotonic_ms() - last_send_ms_ >= resend_min_interval_ms && resends_this_tick_ < max_resends &&
                !resend())
                return Wait::failed;
        }
    }

    // Lockstep start: receives until the host announced itself (any HOST_STATUS), or the deadline.
    Wait await_host(long deadline_ms) {
        const std::uint32_t before = decoder_.host_status_count();
        while (decoder_.host_status_count() == before) {
            const long left = deadline_ms - monotonic_ms();
            if (left <= 0) return Wait::timeout;
            socketcan::Frame f;
            const socketcan::RxResult r = socket_.receive(f, static_cast<int>(left));
            if (r.kind == socketcan::RxKind::failure) {
                error_ = r.error;
                return Wait::failed;
            }
            if (r.kind == socketcan::RxKind::frame) hear(f, std::nullopt);
        }
        return Wait::got;
    }

    // Everything queued, waiting at most wait_ms for more (clocked mode; the end of a run).
    Wait drain(int wait_ms = 0) {
        const long deadline = monotonic_ms() + wait_ms;
        while (true) {
            const long left = deadline - monotonic_ms();
            socketcan::Frame f;
            const socketcan::RxResult r = socket_.receive(f, left > 0 ? static_cast<int>(left) : 0);
            if (r.kind == socketcan::RxKind::failure) {
                error_ = r.error;
                return Wait::failed;
            }
            if (r.kind == socketcan::RxKind::timeout) return Wait::got;
            if (r.kind == socketcan::RxKind::frame) hear(f, std::nullopt);
        }
    }

    // The commands to apply: the answer taken for the tick (lockstep) or the latest (clocked).
    const ActuatorCommands& commands() const { return watch_.commands(); }
    const HostWatch& watch() const { return watch_; }
    void trial_over() { watch_.trial_over(); }
    const socketcan::CommandDecoder& decoder() const { return decoder_; }
    std::uint32_t rx_dropped() const { return socket_.rx_dropped(); }
    std::uint32_t resends() const { return resends_; }
    std::uint32_t resends_this_tick() const { return resends_this_tick_; }
    const socketcan::CanError& error() const { return error_; }
    const std::string& name() const { return name_; }

private:
    Heard hear(const socketcan::Frame& f, std::optional<std::uint16_t> wanted) {
        const socketcan::CommandFeed c = decoder_.feed(f);
        if (c == socketcan::CommandFeed::board_frame) watch_.on_foreign_board_frame();
        // A HOST_STATUS refused (its tick's commands incomplete, or its code wrong): the host's
        // answer may not have arrived whole.
        if (c == socketcan::CommandFeed::rejected && f.id == socketcan::spec(socketcan::Msg::host_status).id)
            return wanted ? Heard::wants_resend : Heard::nothing;
        if (c != socketcan::CommandFeed::message) return Heard::nothing;
        return watch_.on_message(decoder_.last_message(), wanted, monotonic_ms());
    }

    bool resend() {
        ++resends_this_tick_;
        ++resends_;
        last_send_ms_ = monotonic_ms();
        const socketcan::CanError e = send_again();
        if (!e.ok()) error_ = e;
        return e.ok();
    }
    socketcan::CanError send_again() { return socket_.send_all(std::span<const socketcan::Frame>(sent_.data(), sent_count_)); }

    std::string name_;
    const socketcan::MacKey* key_;
    socketcan::CanSocket socket_;
    socketcan::CommandDecoder decoder_;
    HostWatch watch_;
    socketcan::SensorFrames sent_{};
    std::size_t sent_count_ = 0;
    std::uint16_t sent_tick_ = 0;
    long last_send_ms_ = 0;
    std::uint32_t resends_ = 0;
    std::uint32_t resends_this_tick_ = 0;
    socketcan::CanError error_{};
};

}  // namespace swarmbot::board_emulator
