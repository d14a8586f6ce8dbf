// SPDX-License-Identifier: MIT
#pragma once
// Host side: builds SensorSnapshots from the boards' frames.
//
// Each board's tick is collected whole before it is taken in: its status frame opens it (whole
// tick number), its data frames follow (the tick modulo 16 in their counter, board_tick.hpp), and
// once every frame it needs arrived, with a key once its authentication code verified, the values
// are decoded and the device is fresh. Per board two ticks can be collected at once (the one
// after the last taken in, and a newer one), so a frame of another tick never discards the tick
// being collected; a newer tick that completes first supersedes an older incomplete one (lost).
// A board's tick older than its last (serial arithmetic on 16 bits) is rejected, unless its status
// says the board is booting: a restarted board counts from 0 again, once that tick arrived whole.
//
// Time is counted in read cycles (one cycle = one control tick, `tick_period_s` seconds), not
// on a wall clock: a device's age is the number of cycles since its latest tick was taken in
// times the tick period. This keeps a lockstep run deterministic and makes "3 ticks" exact.
// Every frame is either accepted or rejected for one reason, counted per kind (malformed(),
// rejected(), and the tick counters); the snapshot keeps the last good values and they age. The
// camera's list is part of the camera board's tick: until a newer tick completes, the last list
// is kept (aged), and `camera.complete` is false while a list has arrived in part.

#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/board_tick.hpp"
#include "swarmbot/hal/socketcan/camera_list.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/units.hpp"

namespace swarmbot::socketcan {

struct AssemblerConfig {
    float tick_period_s = static_cast<float>(control_period);  // one read cycle (10 Hz on the s-bot)
    // A device whose latest good data is this many cycles old or older is stale: with the
    // default 3 at 10 Hz, a device silent for 0.3 s takes the controller to its safe stop.
    std::uint32_t stale_limit_ticks = 3;
    // Authentication: with a key, a board's tick is taken in only when its code verifies.
    const MacKey* key = nullptr;
};

enum class FeedResult : std::uint8_t { accepted = 0, rejected = 1, malformed = 2 };

// Why a well-formed frame was rejected.
enum class TickReject : std::uint8_t {
    wrong_tick = 0,  // of no tick being collected: older than its board's last, or never opened by a status
    repeated,        // an identical copy of a frame already received for its tick (a re-send, a replay)
    conflicting,     // a different frame for a place already filled in its tick: a second sender
    foreign_host,    // a frame of the host's own messages: the socket never returns the host's own frames,
                     // so another host is on this robot's bus
};
inline constexpr std::size_t tick_reject_kind_count = 4;
constexpr const char* tick_reject_name(TickReject r) {
    switch (r) {
        case TickReject::wrong_tick: return "wrong_tick";
        case TickReject::repeated: return "repeated";
        case TickReject::conflicting: return "conflicting";
        case TickReject::foreign_host: return "foreign_host";
    }
    return "?";
}
using TickRejectCounts = KindCounts<TickReject, tick_reject_kind_count>;

// Board ticks that were not taken in, and board restarts.
struct TickCounters {
    std::uint32_t forged = 0;    // complete board ticks whose authentication code did not verify
    std::uint32_t lost = 0;      // incomplete board ticks superseded by a newer one
    std::uint32_t restarts = 0;  // a board began again (booting) after a tick was taken in
};

class SnapshotAssembler {
public:
    explicit SnapshotAssembler(AssemblerConfig cfg = {}) : cfg_(cfg) {}

    FeedResult feed(const Frame& f) {
        const Classified c = classify(f);
        if (c.index < message_count && messages[c.index].sender == Node::host) return reject(TickReject::foreign_host);
        if (!c.valid) return malformed(c.why);
        const Msg m = static_cast<Msg>(c.index);
        const Device d = board_of(m);
        if (m >= Msg::status_traction) return feed_status(d, f);
        if (m == Msg::camera_blob) return feed_blob(f);
        return feed_data(d, slot_of(m), f);
    }

    // The snapshot of the current cycle: the last good values and every device's age.
    void build(SensorSnapshot& out) const {
        out = values_;
        out.camera = camera_;
        const Track& cam = track_[static_cast<std::size_t>(Device::camera)];
        out.camera.complete = !(cam.current.holds_data() || cam.newer.holds_data());
        for (std::size_t d = 0; d < device_count; ++d) {
            const auto dev = static_cast<Device>(d);
            out.age[d] = seen(dev) ? static_cast<float>(age_ticks(dev)) * cfg_.tick_period_s : std::numeric_limits<float>::infinity();
        }
    }

    // Missing, stale or failing devices, first in Device order; good() otherwise.
    HalStatus health() const {
        for (std::size_t d = 0; d < device_count; ++d)
            if (!seen(static_cast<Device>(d))) return HalStatus::failed(HalError::device_missing, static_cast<Device>(d));
        for (std::size_t d = 0; d < device_count; ++d)
            if (age_ticks(static_cast<Device>(d)) >= cfg_.stale_limit_ticks) return HalStatus::failed(HalError::stale_data, static_cast<Device>(d));
        for (std::size_t d = 0; d < device_count; ++d) {
            const BoardStatus& s = status_[d];
            if (s.error_flags != 0 || s.state == BoardState::fault) return HalStatus::failed(HalError::device_error, static_cast<Device>(d));
        }
        return HalStatus::good();
    }

    // Ends the current read cycle: what arrives from now on is one cycle newer. Ticks being
    // collected go on being collected.
    void advance() {
        ++cycle_;
        new_tick_ = false;
    }

    // True when every board's tick of one tick number was taken in during this cycle (used by
    // lockstep reads); complete_tick() is that tick.
    bool tick_complete() const { return new_tick_; }
    std::uint16_t complete_tick() const { return complete_tick_; }
    // True (once) when every board sent the last complete tick again, identically: the boards did
    // not get the host's answer and ask for it again. Clears the condition.
    bool take_repeat() {
        const bool r = repeat_ready_;
        repeat_ready_ = false;
        return r;
    }

    bool seen(Device d) const { return ever_[static_cast<std::size_t>(d)]; }
    // Cycles since the device's latest tick was taken in.
    std::uint32_t age_ticks(Device d) const {
        if (!seen(d)) return std::numeric_limits<std::uint32_t>::max();
        return cycle_ - seen_at_[static_cast<std::size_t>(d)];
    }

    std::uint16_t board_tick(Device d) const { return track_[static_cast<std::size_t>(d)].committed.tick; }
    const BoardStatus& board_status(Device d) const { return status_[static_cast<std::size_t>(d)]; }
    const MalformedCounts& malformed() const { return malformed_; }
    const TickRejectCounts& rejected() const { return rejected_; }
    const TickCounters& ticks() const { return ticks_; }
    std::uint32_t accepted() const { return accepted_; }
    // What HOST_STATUS reports (HostFlag bits but rx_overflow, which only the socket knows): what
    // was seen since the boards' run began (their latest tick taken in with every board booting),
    // so that a host that outlives one emulator does not report the last run's findings.
    std::uint8_t seen_flags() const {
        const Findings now = findings();
        std::uint8_t f = 0;
        if (now.foreign_host > base_.foreign_host) f |= host_flag_foreign_host;
        if (now.conflicting > base_.conflicting) f |= host_flag_board_conflict;
        if (now.malformed > base_.malformed) f |= host_flag_invalid_frames;
        if (now.forged > base_.forged) f |= host_flag_forged;
        if (now.restarts > base_.restarts) f |= host_flag_board_restart;
        return f;
    }
    // True (once) when a tick with every board booting was taken in: the boards' run began.
    bool take_run_start() {
        const bool r = run_started_;
        run_started_ = false;
        return r;
    }
    std::uint32_t cycle() const { return cycle_; }
    const AssemblerConfig& config() const { return cfg_; }

private:
    struct Findings {
        std::uint32_t foreign_host = 0, conflicting = 0, malformed = 0, forged = 0, restarts = 0;
    };
    Findings findings() const {
        return {rejected_[TickReject::foreign_host], rejected_[TickReject::conflicting], malformed_.total(), ticks_.forged, ticks_.restarts};
    }

    // One board's ticks: the two being collected (current before newer), the last taken in, and
    // a tick whose status says the board restarted (booting, older than the last taken in).
    struct Track {
        BoardTick current, newer, committed, restart;
        SlotMask repeated = 0;  // slots of `committed` received again, identically
    };

    FeedResult reject(TickReject why) {
        rejected_.add(why);
        return FeedResult::rejected;
    }
    FeedResult malformed(Malformed why) {
        malformed_.add(why);
        return FeedResult::malformed;
    }
    FeedResult accept() {
        ++accepted_;
        return FeedResult::accepted;
    }

    // Serial-number order of 16-bit ticks: how far `t` lies after `base` (0 when equal; above
    // 32767 means before it).
    static std::uint16_t after(std::uint16_t t, std::uint16_t base) { return static_cast<std::uint16_t>(t - base); }
    static bool newer_than(std::uint16_t t, std::uint16_t base) { return after(t, base) != 0 && after(t, base) < 0x8000; }

    FeedResult feed_status(Device d, const Frame& f) {
        Track& t = track_[static_cast<std::size_t>(d)];
        const std::uint16_t tick = decode_status_tick(f);
        if (t.committed.open && tick == t.committed.tick) return against_committed(d, t, 0, f);
        for (BoardTick* b : {&t.current, &t.newer})
            if (b->open && b->tick == tick) return put(d, t, *b, 0, f);
        if (t.restart.open && t.restart.tick == tick) return put(d, t, t.restart, 0, f);
        const bool booting = decode_board_state(f) == BoardState::booting;
        if (t.committed.open && !newer_than(tick, t.committed.tick)) {
            if (!booting) return reject(TickReject::wrong_tick);
            // The board may have restarted: its tick count begins again once this tick arrives
            // whole (a replayed booting status alone discards nothing).
            t.restart = BoardTick::opened(tick, cycle_);
            return put(d, t, t.restart, 0, f);
        }
        BoardTick* b = open_tick(t, tick);
        if (b == nullptr) return reject(TickReject::wrong_tick);
        return put(d, t, *b, 0, f);
    }

    // Opens a tick of a board: `current` holds the older of the two being collected. A third
    // that is older than `newer` (closer to the tick taken in last) replaces it; a newer third
    // replaces `current` only when that was opened in an earlier read cycle (a tick the boards
    // gave up; in lockstep no cycle passes while a tick is awaited, so the awaited tick is never
    // given up); otherwise it is refused. A tick whose counter equals the other open one's is
    // refused too (their data could not be told apart).
    BoardTick* open_tick(Track& t, std::uint16_t tick) {
        const auto older = [&](std::uint16_t a, std::uint16_t b) { return t.committed.open && after(a, t.committed.tick) < after(b, t.committed.tick); };
        const auto same_counter = [&](const BoardTick& b) { return b.open && (b.tick & 0x0F) == (tick & 0x0F); };
        if (!t.current.open && !same_counter(t.newer)) {
            t.current = BoardTick::opened(tick, cycle_);
        } else if (!t.newer.open && !same_counter(t.current)) {
            t.newer = BoardTick::opened(tick, cycle_);
        } else if (t.newer.open && older(tick, t.newer.tick) && !same_counter(t.current)) {
            t.newer = BoardTick::opened(tick, cycle_);
        } else if (t.newer.open && t.current.opened_cycle < cycle_ && !same_counter(t.newer)) {
            ++ticks_.lost;
            t.current = t.newer;
            t.newer = BoardTick::opened(tick, cycle_);
        } else {
            return nullptr;
        }
        if (t.current.open && t.newer.open && older(t.newer.tick, t.current.tick)) std::swap(t.current, t.newer);
        return t.current.open && t.current.tick == tick ? &t.current : &t.newer;
    }

    // The open tick of a board whose counter is `counter`, or nullptr.
    static BoardTick* tick_for(Track& t, std::uint8_t counter) {
        for (BoardTick* b : {&t.current, &t.newer, &t.restart})
            if (b->open && (b->tick & 0x0F) == counter) return b;
        return nullptr;
    }

    FeedResult feed_data(Device d, std::size_t slot, const Frame& f) {
        Track& t = track_[static_cast<std::size_t>(d)];
        const std::uint8_t counter = frame_counter(f, messages[message_index(f.id)]);
        if (BoardTick* b = tick_for(t, counter)) {
            if (f.id == spec(Msg::camera_light).id && !b->has(slot)) b->camera.announce(f);
            return put(d, t, *b, slot, f);
        }
        if (t.committed.open && (t.committed.tick & 0x0F) == counter) return against_committed(d, t, slot, f);
        return reject(TickReject::wrong_tick);
    }

    // A blob frame goes to the camera's tick of its counter, at the place in the list its CRC
    // names; the list (CameraList) says whether it fits there.
    FeedResult feed_blob(const Frame& f) {
        Track& t = track_[static_cast<std::size_t>(Device::camera)];
        const std::uint8_t counter = frame_counter(f, spec(Msg::camera_blob));
        BoardTick* b = tick_for(t, counter);
        const int k = CameraList::index_of(f, b != nullptr ? b->camera.next_index() : -1);
        if (k < 0) return malformed(Malformed::bad_crc);
        const std::size_t slot = blob_slot_base + static_cast<std::size_t>(k);
        if (b == nullptr) {
            if (t.committed.open && (t.committed.tick & 0x0F) == counter) return against_committed(Device::camera, t, slot, f);
            return reject(TickReject::wrong_tick);
        }
        switch (b->camera.fit(f, k)) {
            case CameraList::Fit::taken: break;  // a repeat or a conflict: put() tells which
            case CameraList::Fit::out_of_sequence: return malformed(Malformed::blob_sequence);
            case CameraList::Fit::next: b->camera.take(); break;
        }
        return put(Device::camera, t, *b, slot, f);
    }

    FeedResult put(Device d, Track& t, BoardTick& b, std::size_t slot, const Frame& f) {
        switch (put_frame(b, slot, f)) {
            case SlotPut::repeated: return reject(TickReject::repeated);
            case SlotPut::conflicting:
                if (b.code_failed) finish(d, t, b);  // the second copy may be the genuine one
                return reject(TickReject::conflicting);
            case SlotPut::filled: break;
        }
        if (b.complete(d)) finish(d, t, b);
        return accept();
    }

    // A frame of the tick taken in last: a repeat (when every slot was repeated, the board sent
    // the whole tick again), or a different copy, from another sender.
    FeedResult against_committed(Device d, Track& t, std::size_t slot, const Frame& f) {
        const BoardTick& c = t.committed;
        if (!(c.has(slot) && c.frame[slot] == f)) return reject(TickReject::conflicting);
        t.repeated = static_cast<SlotMask>(t.repeated | (1u << slot));
        if (t.repeated == c.present) {
            t.repeated = 0;
            if (c.tick == complete_tick_ && has_complete_) {
                repeat_boards_ = static_cast<std::uint8_t>(repeat_boards_ | (1u << static_cast<unsigned>(d)));
                if (repeat_boards_ == (1u << board_count) - 1) {
                    repeat_boards_ = 0;
                    repeat_ready_ = true;
                }
            }
        }
        return reject(TickReject::repeated);
    }

    // A board's tick arrived whole: verify it, take it in, and retire what it supersedes. A tick
    // whose code does not verify stays open (counted once as forged): a conflicting copy that
    // arrives later is tried with it.
    void finish(Device d, Track& t, BoardTick& b) {
        if (cfg_.key != nullptr && !authenticate(*cfg_.key, b, d)) {
            if (!b.code_failed) ++ticks_.forged;
            b.code_failed = true;
            return;
        }
        commit(d, b);
        if (&b == &t.restart) {  // the board's new tick count: what was collected belongs to the old one
            ++ticks_.restarts;
            t.committed = b;
            t = Track{BoardTick{}, BoardTick{}, t.committed, BoardTick{}, 0};
            note_board_tick(d, t.committed.tick);
            return;
        }
        if (&b == &t.newer && t.current.open) ++ticks_.lost;
        t.committed = b;
        t.repeated = 0;
        BoardTick later = (&b == &t.current && t.newer.open && newer_than(t.newer.tick, b.tick)) ? t.newer : BoardTick{};
        t.current = later;
        t.newer = BoardTick{};
        note_board_tick(d, t.committed.tick);
    }

    void note_board_tick(Device d, std::uint16_t tick) {
        bool all = true;
        for (std::size_t i = 0; i < board_count; ++i)
            all = all && track_[i].committed.open && (i == static_cast<std::size_t>(d) || track_[i].committed.tick == tick);
        if (!all) return;
        new_tick_ = true;
        has_complete_ = true;
        complete_tick_ = tick;
        repeat_boards_ = 0;
        bool booting = true;
        for (const BoardStatus& st : status_) booting = booting && st.state == BoardState::booting;
        if (booting) {
            base_ = findings();
            run_started_ = true;
        }
    }

    void commit(Device d, const BoardTick& b) {
        const std::size_t i = static_cast<std::size_t>(d);
        status_[i] = decode_status(b.frame[0]);
        decode_data(d, b);
        seen_at_[i] = cycle_;
        ever_[i] = true;
    }

    // The values of a board's tick, by its messages' decoders (slot 1 on: its data in table order).
    void decode_data(Device d, const BoardTick& b) {
        const Frame& f = b.frame[1];
        switch (d) {
            case Device::traction: {
                const TrackSpeeds v = decode_traction_speed(f);
                values_.left_track_speed = v.left;
                values_.right_track_speed = v.right;
                break;
            }
            case Device::turret: values_.turret_angle = decode_turret_angle(f); break;
            case Device::gripper: values_.gripper = decode_gripper_state(f); break;
            case Device::proximity:
                for (std::size_t part = 0; part < proximity_part_count; ++part) decode_proximity(b.frame[1 + part], part, values_.proximity);
                break;
            case Device::leds: break;  // the LED board sends no data
            case Device::imu: values_.accelerometer = decode_imu(f); break;
            case Device::camera:
                camera_ = CameraList::reading(f, std::span<const Frame>(b.frame.data() + blob_slot_base, b.camera.frames_expected()));
                break;
        }
    }

    AssemblerConfig cfg_;
    SensorSnapshot values_{};
    CameraReading camera_{};
    std::uint32_t cycle_ = 0;
    std::array<std::uint32_t, device_count> seen_at_{};
    std::array<bool, device_count> ever_{};
    std::array<BoardStatus, board_count> status_{};
    std::array<Track, board_count> track_{};
    bool new_tick_ = false;
    bool has_complete_ = false;
    std::uint16_t complete_tick_ = 0;
    std::uint8_t repeat_boards_ = 0;  // boards that repeated complete_tick_ whole
    bool repeat_ready_ = false;
    bool run_started_ = false;
    Findings base_{};  // the findings when the boards' run began
    std::uint32_t accepted_ = 0;
    MalformedCounts malformed_{};
    TickRejectCounts rejected_{};
    TickCounters ticks_{};
};

}  // namespace swarmbot::socketcan
