#pragma once
// Host side: builds SensorSnapshots from the boards' frames.
//
// Time is counted in read cycles (one cycle = one control tick, `tick_period_s` seconds), not
// on a wall clock: a device's age is the number of cycles since its latest good frame times
// the tick period. This keeps a lockstep run deterministic and makes "3 ticks" exact.
// Malformed frames are counted per kind and ignored; the snapshot keeps the last good values
// and they age. The camera's blob list is committed only when all of its frames arrived in
// order; until then the last complete list is kept (aged) and `camera.complete` is false.

#include <array>
#include <cstdint>
#include <limits>

#include "swarmbot/hal.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"

namespace swarmbot::socketcan {

struct AssemblerConfig {
    float tick_period_s = 0.1f;          // one read cycle (10 Hz on the s-bot)
    // A device whose latest good data is this many cycles old or older is stale: with the
    // default 3 at 10 Hz, a device silent for 0.3 s takes the controller to its safe stop.
    std::uint32_t stale_limit_ticks = 3;
};

enum class FeedResult : std::uint8_t { accepted = 0, ignored = 1, malformed = 2 };

class SnapshotAssembler {
public:
    explicit SnapshotAssembler(AssemblerConfig cfg = {}) : cfg_(cfg) {}

    // Feeds one received frame. Command frames (the host's own range) are ignored, invalid
    // frames are counted in malformed() and ignored.
    FeedResult feed(const Frame& f) {
        const Classified c = classify(f);
        if (!c.valid) {
            if (c.index < message_count && messages[c.index].sender == Node::host) return FeedResult::ignored;
            return reject(c.why);
        }
        const Msg m = static_cast<Msg>(c.index);
        switch (m) {
            case Msg::traction_speed:
                values_.left_track_speed = static_cast<float>(get_physical(f, sig(m, 0)));
                values_.right_track_speed = static_cast<float>(get_physical(f, sig(m, 1)));
                mark(Device::traction);
                break;
            case Msg::turret_angle:
                values_.turret_angle = decoded_bearing(get_physical(f, sig(m, 0)));
                mark(Device::turret);
                break;
            case Msg::gripper_state:
                values_.gripper.aperture = static_cast<float>(get_physical(f, sig(m, 0)));
                values_.gripper.object_between_jaws = get_raw(f, sig(m, 1)) != 0;
                values_.gripper.connected = get_raw(f, sig(m, 2)) != 0;
                mark(Device::gripper);
                break;
            case Msg::proximity_a:
            case Msg::proximity_b:
            case Msg::proximity_c:
            case Msg::proximity_d: {
                const std::size_t part = static_cast<std::size_t>(m) - static_cast<std::size_t>(Msg::proximity_a);
                for (std::size_t i = 0; i < spec(m).signals.size(); ++i)
                    values_.proximity[4 * part + i] = static_cast<std::uint16_t>(get_raw(f, sig(m, i)));
                prox_seen_at_[part] = cycle_;
                prox_ever_[part] = true;
                break;
            }
            case Msg::imu_accel:
                for (int i = 0; i < 3; ++i) values_.accelerometer[i] = static_cast<float>(get_physical(f, sig(m, static_cast<std::size_t>(i))));
                mark(Device::imu);
                break;
            case Msg::camera_light: return feed_light(f);
            case Msg::camera_blob: return feed_blob(f);
            default:
                if (m >= Msg::status_traction) return feed_status(f, m);
                return FeedResult::ignored;  // a command frame (valid, but not for the host)
        }
        return FeedResult::accepted;
    }

    // The snapshot of the current cycle: the last good values and every device's age.
    void build(SensorSnapshot& out) const {
        out = values_;
        out.camera = camera_;
        out.camera.complete = !(incomplete_ || pending_active_);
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
            if (status_ever_[d] && (s.error_flags != 0 || s.state == BoardState::fault))
                return HalStatus::failed(HalError::device_error, static_cast<Device>(d));
        }
        return HalStatus::good();
    }

    // Ends the current read cycle: what arrives from now on is one cycle newer. A complete
    // tick is consumed by it; an incomplete one keeps collecting its statuses, so that a tick
    // whose frames straddle two cycles (a lockstep read that timed out midway) still completes.
    void advance() {
        ++cycle_;
        if (tick_complete()) status_seen_mask_ = 0;
    }

    // True when every board's status frame of one tick (the latest tick a status announced)
    // arrived since the last complete tick was consumed: the boards finished sending that tick
    // (used by lockstep reads).
    bool tick_complete() const { return status_seen_mask_ == (1u << board_count) - 1; }

    bool seen(Device d) const {
        if (d == Device::proximity) return prox_ever_[0] && prox_ever_[1] && prox_ever_[2] && prox_ever_[3];
        return ever_[static_cast<std::size_t>(d)];
    }
    // Cycles since the device's latest good data (for proximity: its oldest part).
    std::uint32_t age_ticks(Device d) const {
        if (!seen(d)) return std::numeric_limits<std::uint32_t>::max();
        if (d == Device::proximity) {
            std::uint32_t oldest = 0;
            for (auto at : prox_seen_at_) oldest = (cycle_ - at) > oldest ? cycle_ - at : oldest;
            return oldest;
        }
        return cycle_ - seen_at_[static_cast<std::size_t>(d)];
    }

    std::uint16_t board_tick(Device d) const { return status_tick_[static_cast<std::size_t>(d)]; }
    const BoardStatus& board_status(Device d) const { return status_[static_cast<std::size_t>(d)]; }
    const MalformedCounts& malformed() const { return malformed_; }
    std::uint32_t cycle() const { return cycle_; }
    const AssemblerConfig& config() const { return cfg_; }

private:
    FeedResult reject(Malformed why) {
        malformed_.add(why);
        return FeedResult::malformed;
    }
    void mark(Device d) {
        seen_at_[static_cast<std::size_t>(d)] = cycle_;
        ever_[static_cast<std::size_t>(d)] = true;
    }

    FeedResult feed_status(const Frame& f, Msg m) {
        const std::size_t d = static_cast<std::size_t>(m) - static_cast<std::size_t>(Msg::status_traction);
        std::uint8_t flags = 0;
        for (std::size_t b = 0; b < 6; ++b) flags = static_cast<std::uint8_t>(flags | (get_raw(f, sig(m, 1 + b)) << b));
        status_[d] = BoardStatus{flags, static_cast<BoardState>(get_raw(f, sig(m, 7)))};
        const auto tick = static_cast<std::uint16_t>(get_raw(f, sig(m, 0)));
        status_tick_[d] = tick;
        status_ever_[d] = true;
        if (tick != collecting_tick_) {  // a newer (or restarted) tick: collect its statuses afresh
            collecting_tick_ = tick;
            status_seen_mask_ = 0;
        }
        status_seen_mask_ = static_cast<std::uint8_t>(status_seen_mask_ | (1u << d));
        if (static_cast<Device>(d) == Device::leds) mark(Device::leds);  // the LED board sends no data
        return FeedResult::accepted;
    }

    FeedResult feed_light(const Frame& f) {
        const Msg m = Msg::camera_light;
        if (pending_active_) incomplete_ = true;  // the previous list lost frames
        pending_active_ = true;
        pending_ = CameraReading{};
        pending_.light_bearing = decoded_bearing(get_physical(f, sig(m, 0)));
        pending_.light_visible = get_raw(f, sig(m, 1)) != 0;
        pending_.count = static_cast<std::uint8_t>(get_raw(f, sig(m, 2)));
        pending_list_ = static_cast<std::uint8_t>(get_raw(f, sig(m, 3)));
        pending_frames_ = static_cast<std::uint8_t>((pending_.count + 1) / 2);
        pending_next_ = 0;
        if (pending_frames_ == 0) commit_camera();
        return FeedResult::accepted;
    }

    FeedResult feed_blob(const Frame& f) {
        const Msg m = Msg::camera_blob;
        const auto index = static_cast<std::uint8_t>(get_raw(f, sig(m, 0)));
        const auto list = static_cast<std::uint8_t>(get_raw(f, sig(m, 1)));
        const auto frames = static_cast<std::uint8_t>(get_raw(f, sig(m, 8)));
        const bool b_expected = 2u * index + 1u < pending_.count;
        const bool b_present = get_raw(f, sig(m, 5)) != 0;
        if (!pending_active_ || list != pending_list_ || index != pending_next_ || frames != pending_frames_ ||
            get_raw(f, sig(m, 2)) == 0 || b_present != b_expected) {
            if (pending_active_) {  // the list being assembled cannot complete any more
                pending_active_ = false;
                incomplete_ = true;
            }
            return reject(Malformed::blob_sequence);
        }
        for (std::size_t j = 0; j < (b_expected ? 2u : 1u); ++j) {
            Blob& b = pending_.blobs[2u * index + j];
            b.colour = static_cast<Colour>(get_raw(f, sig(m, 2 + 3 * j)));
            b.bearing = decoded_bearing(get_physical(f, sig(m, 3 + 3 * j)));
            b.distance = static_cast<float>(get_physical(f, sig(m, 4 + 3 * j)));
        }
        if (++pending_next_ == pending_frames_) commit_camera();
        return FeedResult::accepted;
    }

    void commit_camera() {
        camera_ = pending_;
        camera_.complete = true;
        pending_active_ = false;
        incomplete_ = false;
        mark(Device::camera);
    }

    AssemblerConfig cfg_;
    SensorSnapshot values_{};
    CameraReading camera_{};
    std::uint32_t cycle_ = 0;
    std::array<std::uint32_t, device_count> seen_at_{};
    std::array<bool, device_count> ever_{};
    std::array<std::uint32_t, 4> prox_seen_at_{};
    std::array<bool, 4> prox_ever_{};

    CameraReading pending_{};
    bool pending_active_ = false;
    bool incomplete_ = false;
    std::uint8_t pending_list_ = 0;
    std::uint8_t pending_frames_ = 0;
    std::uint8_t pending_next_ = 0;

    std::array<BoardStatus, board_count> status_{};
    std::array<bool, board_count> status_ever_{};
    std::array<std::uint16_t, board_count> status_tick_{};
    std::uint8_t status_seen_mask_ = 0;   // boards whose status of collecting_tick_ arrived
    std::uint16_t collecting_tick_ = 0;
    MalformedCounts malformed_{};
};

}  // namespace swarmbot::socketcan
