// SPDX-License-Identifier: MIT
#pragma once
// SocketCanHAL: the s-bot's boards over one SocketCAN interface, as an SBotHAL.
//
// Per tick: read() drains the socket (bounded: at most `max_frames_per_read` frames and, in
// lockstep, at most `lockstep_timeout_ms` of waiting), feeds the SnapshotAssembler and reports
// missing/stale/failing devices and bus problems in its HalStatus; write() sends the command
// frames and HOST_STATUS, which reports what the host has seen on its bus (HostFlag). Nothing
// here throws or allocates. Lifecycle: configure() opens the socket, activate() and deactivate()
// command the safe state.
//
// The socket passes only the protocol's identifiers (protocol_filters), the host's own range too:
// a frame of it can only come from another host. The kernel's count of frames dropped from the
// receive queue (SO_RXQ_OVFL) is read with every frame.
//
// Lockstep (against the board emulator): await_tick() waits for the boards' next whole tick
// without ticking anything; a program ticks its controller only when one arrived, and otherwise
// tells the boards it is waiting (send_pause), so that a stall never ticks a controller on
// missing data. When the boards send the tick already answered again, whole (they did not get
// the answer), the answer is sent again.
//
// Faults: bus-off latches (no transmission) until a "restarted" error frame or
// recover_bus_off(); an interface that goes down (ENETDOWN/ENODEV) latches interface_down
// until the interface is up again (the socket is reopened when the interface was removed).
// While read() reports a fault, write() sends the safe state instead of the given commands
// (defence in depth: the controller is expected to do the same).

#include <array>
#include <cstdint>
#include <cstring>
#include <ctime>

#include <net/if.h>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"

namespace swarmbot::socketcan {

// How a SocketCanHAL reads and writes its bus.
struct SocketCanConfig {
    AssemblerConfig assembler{};  // staleness limit and tick period of the snapshot assembler
    // Lockstep (deterministic runs against the board emulator): read() waits until every
    // board's status frame of one tick arrived, at most lockstep_timeout_ms, and HOST_STATUS
    // echoes that tick. Otherwise read() only drains what is already queued.
    bool lockstep = false;
    int lockstep_timeout_ms = 200;  // lockstep: longest wait in read() for a whole tick
    int max_frames_per_read = 256;  // read() drains at most this many frames
    bool safe_state_on_fault = true;  // while read() reports a fault, write() sends the safe state
    // Authentication (authentication.hpp): the boards' ticks must carry this robot's code, and
    // HOST_STATUS carries one. nullptr: off.
    const MacKey* key = nullptr;
};

// Where HOST_STATUS's ActiveState and Strategy come from (state_report.hpp makes one for a
// Controller): read(context) is called once per HOST_STATUS sent. None: ActiveState none.
struct HostReportSource {
    HostReport (*read)(const void* context) = nullptr;
    const void* context = nullptr;
};

// The s-bot's boards over one SocketCAN interface, as an SBotHAL (see the file comment).
class SocketCanHAL {
public:
    // Names the interface (e.g. "can0"); nothing is opened until configure().
    explicit SocketCanHAL(const char* interface_name, SocketCanConfig cfg = {}) : cfg_(cfg), assembler_(with_key(cfg)) {
        const std::size_t n = interface_name ? std::strlen(interface_name) : 0;
        std::memcpy(ifname_.data(), interface_name, n < ifname_.size() - 1 ? n : ifname_.size() - 1);
    }

    // Opens the socket; interface_down or io_error when it cannot.
    HalStatus configure() {
        const CanError e = open_socket();
        if (!e.ok()) {
            last_error_ = e;
            return status_ = HalStatus::failed(e.kind == CanErrorKind::interface_down ? HalError::interface_down : HalError::io_error);
        }
        if (state_ == Lifecycle::unconfigured) state_ = Lifecycle::inactive;
        return status_ = HalStatus::good();
    }

    // Starts the exchange and sends the safe state (HOST_STATUS inactive).
    HalStatus activate() {
        if (state_ == Lifecycle::unconfigured) return status_ = HalStatus::failed(HalError::not_configured);
        state_ = Lifecycle::active;
        return status_ = send_commands(ActuatorCommands::safe(), HostState::inactive);
    }

    // Sends the safe state and stops the exchange.
    HalStatus deactivate() {
        if (state_ == Lifecycle::unconfigured) return status_ = HalStatus::failed(HalError::not_configured);
        const HalStatus s = send_commands(ActuatorCommands::safe(), HostState::inactive);
        state_ = Lifecycle::inactive;
        return status_ = s;
    }

    // One read cycle: drains the bus into `out`; a fault names a stale, missing or failing device or a bus problem.
    HalStatus read(SensorSnapshot& out) {
        if (state_ != Lifecycle::active) return status_ = HalStatus::failed(state_ == Lifecycle::unconfigured ? HalError::not_configured : HalError::not_active);
        cycle_bus_error_ = false;
        if (interface_down_) try_recover_interface();
        if (!interface_down_) drain(cfg_.lockstep ? cfg_.lockstep_timeout_ms : 0);
        assembler_.build(out);
        if (cfg_.lockstep && assembler_.tick_complete()) board_tick_ = assembler_.complete_tick();
        HalStatus s = HalStatus::good();
        if (interface_down_) s = HalStatus::failed(HalError::interface_down);
        else if (bus_off_) s = HalStatus::failed(HalError::bus_off);
        else if (const HalStatus h = assembler_.health(); !h.ok()) s = h;
        else if (cycle_bus_error_) s = HalStatus::degraded(HalError::bus_error, Device::traction);
        assembler_.advance();
        return status_ = s;
    }

    // Sends the command frames and HOST_STATUS (the safe state instead while read() reports a fault).
    HalStatus write(const ActuatorCommands& commands) {
        if (state_ != Lifecycle::active) return HalStatus::failed(state_ == Lifecycle::unconfigured ? HalError::not_configured : HalError::not_active);
        if (cfg_.safe_state_on_fault && status_.is_fault()) {
            const HalStatus s = send_commands(ActuatorCommands::safe(), HostState::safe_stop);
            if (!s.ok()) status_ = s;
            return s;
        }
        const HalStatus s = send_commands(commands, HostState::active);
        if (!s.ok()) status_ = s;
        return s;
    }

    // The status of the last call.
    HalStatus status() const { return status_; }

    // ---- lockstep ----
    // Waits, at most timeout_ms, until the boards' frames of one whole new tick have arrived,
    // without starting a read cycle: the controller's next tick then sees that tick fresh. A
    // whole repeat of the tick answered last is answered again on the way. Returns whether a
    // whole new tick is there.
    bool await_tick(int timeout_ms) {
        if (state_ != Lifecycle::active) return false;
        if (interface_down_) try_recover_interface();
        if (!interface_down_) drain(timeout_ms, true);
        return assembler_.tick_complete();
    }
    // The first tick: as await_tick (the name says what the program waits for).
    bool await_boards(int timeout_ms) { return await_tick(timeout_ms); }

    // While no whole tick arrives (lockstep): HOST_STATUS waiting, with the last commands again,
    // or, once `stalled`, stalled with the safe state; both name the tick answered last.
    HalStatus send_pause(bool stalled) {
        if (state_ != Lifecycle::active) return HalStatus::failed(HalError::not_active);
        return send_commands(stalled ? ActuatorCommands::safe() : last_commands_, stalled ? HostState::stalled : HostState::waiting);
    }
    // Tells the boards (the emulator) that this host is there: the safe state with HOST_STATUS
    // "inactive", as at activation. Sent while waiting for the first tick, so that an emulator
    // started after this host learns of it.
    HalStatus announce() {
        if (state_ != Lifecycle::active) return HalStatus::failed(HalError::not_active);
        return send_commands(ActuatorCommands::safe(), HostState::inactive);
    }

    // What HOST_STATUS reports as the controller's state and strategy, from now on.
    void set_report_source(HostReportSource source) { report_source_ = source; }

    // ---- diagnostics ----
    const MalformedCounts& malformed() const { return assembler_.malformed(); }  // malformed frames, per kind
    std::uint32_t rx_dropped() const { return socket_.rx_dropped() + dropped_before_reopen_; }  // SO_RXQ_OVFL drops, across reopens
    std::uint32_t answers_resent() const { return answers_resent_; }  // answers sent again for a re-sent tick
    // What HOST_STATUS reports: the assembler's findings and the socket's drops, since the boards'
    // run began (sticky until then).
    std::uint8_t seen_flags() const {
        return static_cast<std::uint8_t>(assembler_.seen_flags() | (rx_dropped() > dropped_at_run_start_ ? host_flag_rx_overflow : 0));
    }
    const SnapshotAssembler& assembler() const { return assembler_; }  // per-device ages and last data
    const CanError& last_can_error() const { return last_error_; }  // the last error frame or socket error
    std::uint32_t error_frame_count() const { return error_frames_; }  // error frames received
    bool bus_off() const { return bus_off_; }  // the bus-off latch
    bool interface_down() const { return interface_down_; }  // the interface-down latch
    // Clears the bus-off latch after the controller was restarted out of band.
    void recover_bus_off() { bus_off_ = false; }
    std::uint16_t host_tick() const { return host_tick_; }  // the tick HOST_STATUS carries next
    // Lockstep: the board tick the controller's last answer was for (what HOST_STATUS carries).
    std::uint16_t answered_tick() const { return board_tick_; }
    const char* interface_name() const { return ifname_.data(); }  // as given to the constructor
    const SocketCanConfig& config() const { return cfg_; }  // as given to the constructor

private:
    enum class Lifecycle : std::uint8_t { unconfigured, inactive, active };

    static AssemblerConfig with_key(const SocketCanConfig& c) {
        AssemblerConfig a = c.assembler;
        a.key = c.key;
        return a;
    }

    CanError open_socket() {
        dropped_before_reopen_ += socket_.rx_dropped();
        CanError e = socket_.open(ifname_.data());
        if (!e.ok()) return e;
        const auto filters = protocol_filters();
        return socket_.set_filters(filters);
    }

    static long now_ms() {
        timespec ts{};
        ::clock_gettime(CLOCK_MONOTONIC, &ts);
        return static_cast<long>(ts.tv_sec) * 1000L + ts.tv_nsec / 1000000L;
    }

    // Feeds what is queued to the assembler; with wait_ms > 0, waits at most that long for the
    // rest of a whole tick (`unbounded`: however many frames arrive meanwhile).
    void drain(int wait_ms, bool unbounded = false) {
        const long deadline = now_ms() + wait_ms;
        for (int i = 0; unbounded || i < cfg_.max_frames_per_read; ++i) {
            int wait = 0;
            if (wait_ms > 0) {
                if (assembler_.tick_complete()) return;
                const long left = deadline - now_ms();
                wait = left > 0 ? static_cast<int>(left) : 0;
            }
            Frame f;
            const RxResult r = socket_.receive(f, wait);
            switch (r.kind) {
                case RxKind::frame:
                    assembler_.feed(f);
                    if (assembler_.take_run_start()) dropped_at_run_start_ = rx_dropped();
                    if (cfg_.lockstep && assembler_.take_repeat()) resend_answer();
                    break;
                case RxKind::error_frame: on_error_frame(r.error); break;
                case RxKind::timeout: return;
                case RxKind::failure: on_failure(r.error); return;
            }
        }
    }

    void on_error_frame(const CanError& e) {
        ++error_frames_;
        last_error_ = e;
        if (e.has(CanErrorKind::bus_off)) bus_off_ = true;
        else if (e.has(CanErrorKind::restarted)) bus_off_ = false;
        if (e.kind != CanErrorKind::restarted) cycle_bus_error_ = true;
    }

    void on_failure(const CanError& e) {
        last_error_ = e;
        if (e.kind == CanErrorKind::interface_down) {
            interface_down_ = true;
            if (e.sys_errno == ENODEV || e.sys_errno == ENXIO) socket_.close();  // unbound: reopen later
        }
    }

    void try_recover_interface() {
        if (!socket_.is_open()) {
            if (!open_socket().ok()) {
                socket_.close();
                return;
            }
        }
        if (socket_.interface_up()) interface_down_ = false;
    }

    // The boards sent the answered tick again: they did not get the answer. Sent again as it was.
    void resend_answer() {
        if (!has_answer_ || bus_off_ || interface_down_) return;
        ++answers_resent_;
        (void)socket_.send_all(last_answer_);
    }

    HalStatus send_commands(const ActuatorCommands& c, HostState state) {
        if (bus_off_) return HalStatus::failed(HalError::bus_off);
        if (interface_down_) {
            try_recover_interface();
            if (interface_down_) return HalStatus::failed(HalError::interface_down);
        }
        const std::uint16_t tick = cfg_.lockstep ? board_tick_ : host_tick_;
        const HostReport report = report_source_.read != nullptr ? report_source_.read(report_source_.context) : HostReport{};
        const CommandFrames frames = encode_commands(c, tick, state, seen_flags(), cfg_.key, report);
        if (state == HostState::active || state == HostState::safe_stop) {
            ++host_tick_;
            last_answer_ = frames;
            has_answer_ = true;
        }
        if (state == HostState::active) last_commands_ = c;
        const CanError e = socket_.send_all(frames);  // in order, HOST_STATUS last
        if (e.ok()) return HalStatus::good();
        last_error_ = e;
        switch (e.kind) {
            case CanErrorKind::interface_down: on_failure(e); return HalStatus::failed(HalError::interface_down);
            case CanErrorKind::tx_queue_full: return HalStatus::failed(HalError::transmit_failed);
            default: return HalStatus::failed(HalError::io_error);
        }
    }

    SocketCanConfig cfg_;
    std::array<char, IFNAMSIZ> ifname_{};
    CanSocket socket_;
    SnapshotAssembler assembler_;
    Lifecycle state_ = Lifecycle::unconfigured;
    HalStatus status_ = HalStatus::failed(HalError::not_configured);
    CanError last_error_{};
    std::uint32_t error_frames_ = 0;
    bool bus_off_ = false;
    bool interface_down_ = false;
    bool cycle_bus_error_ = false;
    std::uint16_t host_tick_ = 0;
    std::uint16_t board_tick_ = 0;
    ActuatorCommands last_commands_ = ActuatorCommands::safe();
    CommandFrames last_answer_{};
    bool has_answer_ = false;
    std::uint32_t answers_resent_ = 0;
    std::uint32_t dropped_before_reopen_ = 0;
    std::uint32_t dropped_at_run_start_ = 0;
    HostReportSource report_source_{};
};

static_assert(swarmbot::SBotHAL<SocketCanHAL>);

}  // namespace swarmbot::socketcan
