#pragma once
// One robot's boards on its CAN interface: sends a tick's sensor frames (the codec's board side)
// and collects the host's commands (CommandDecoder).

#include <cstdint>
#include <ctime>
#include <string>

#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"

namespace swarmbot::board_emulator {

inline long monotonic_ms() {
    timespec ts{};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<long>(ts.tv_sec) * 1000L + ts.tv_nsec / 1000000L;
}

class RobotLink {
public:
    explicit RobotLink(std::string interface_name) : name_(std::move(interface_name)) {}

    socketcan::CanError open() {
        socketcan::CanError e = socket_.open(name_.c_str());
        if (!e.ok()) return e;
        // The host's range only (commands and HOST_STATUS): the boards' own traffic is not ours.
        const std::array<socketcan::CanFilter, 1> filters{{{0x000, 0x700, false}}};
        return socket_.set_filters(filters);
    }

    // The boards' frames of one tick.
    socketcan::CanError send_tick(const SensorSnapshot& s, std::uint16_t tick) {
        socketcan::SensorFrames frames{};
        const std::size_t n = socketcan::encode_sensor_frames(s, tick, socketcan::BoardStatuses{}, frames);
        return socket_.send_all(std::span<const socketcan::Frame>(frames.data(), n));
    }

    enum class Wait : std::uint8_t { got, timeout, failed };

    // Receives until a HOST_STATUS arrives that satisfies `want(tick, state)` or the deadline
    // (monotonic ms) passes. Frames are fed to the decoder on the way, so commands() holds the
    // latest of everything received.
    template <class Want>
    Wait receive_until(long deadline_ms, Want want) {
        while (true) {
            const long left = deadline_ms - monotonic_ms();
            socketcan::Frame f;
            const socketcan::RxResult r = socket_.receive(f, left > 0 ? static_cast<int>(left) : 0);
            if (r.kind == socketcan::RxKind::failure) {
                error_ = r.error;
                return Wait::failed;
            }
            if (r.kind == socketcan::RxKind::timeout) return Wait::timeout;
            if (r.kind != socketcan::RxKind::frame) continue;
            const std::uint32_t before = decoder_.host_status_count();
            decoder_.feed(f);
            if (decoder_.host_status_count() != before && want(decoder_.host_tick(), decoder_.host_state())) return Wait::got;
        }
    }

    // Everything queued, without waiting.
    Wait drain() {
        return receive_until(0, [](std::uint16_t, socketcan::HostState) { return false; }) == Wait::failed ? Wait::failed
                                                                                                           : Wait::got;
    }

    const ActuatorCommands& commands() const { return decoder_.commands(); }
    std::uint32_t host_status_count() const { return decoder_.host_status_count(); }
    const socketcan::MalformedCounts& malformed() const { return decoder_.malformed(); }
    const socketcan::CanError& error() const { return error_; }
    const std::string& name() const { return name_; }

private:
    std::string name_;
    socketcan::CanSocket socket_;
    socketcan::CommandDecoder decoder_;
    socketcan::CanError error_{};
};

}  // namespace swarmbot::board_emulator
