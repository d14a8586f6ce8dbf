// SPDX-License-Identifier: MIT
// libFuzzer target: the mock's world-parameter validation (mock::validate) and the worlds it
// accepts. Input: every WorldParams field in a fixed order (see read_params), each as a tag byte
// and its payload, then the commands of a few steps. A missing byte means "the default", so the
// empty input is the default world and short inputs stay near-valid.
//   double: tag % 4 == 0 default; 1 raw 8 bytes (any bit pattern: NaN, inf, denormals, huge);
//           2 a special value (table below); 3 near the default: d * (1 + a / 64) + b / 128 with
//           two signed bytes a, b.
//   integer: tag % 3 == 0 default; 1 raw 8 bytes; 2 a signed byte.
//   bool: the byte's low bit.
// Invariants, checked with __builtin_trap(): validate() never crashes; whatever it accepts,
// World::create succeeds, and the world stepped with MockHAL commands (configure, activate,
// write, read) keeps every pose finite and every reading finite.
//
// Cap (documented in the report and below): validation accepts worlds up to 100000 robots and
// 1e5 m^2, whose creation allocates ~1 GB (start-zone slots, grids); those are validated but
// only built when small (see small_enough), so that one input runs in milliseconds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "swarmbot/hal/mock/mock.hpp"

using namespace swarmbot;
using namespace swarmbot::mock;

namespace {
void check(bool ok) {
    if (!ok) __builtin_trap();
}

class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return at_ >= size_; }
    std::uint8_t byte() { return at_ < size_ ? data_[at_++] : 0; }
    std::uint64_t raw64() {
        std::uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(byte()) << (8 * i);
        return v;
    }
    double real(double def) {
        if (empty()) return def;
        switch (byte() % 4) {
            case 1: {
                const std::uint64_t bits = raw64();
                double v;
                std::memcpy(&v, &bits, sizeof v);
                return v;
            }
            case 2: {
                constexpr double inf = std::numeric_limits<double>::infinity();
                constexpr double specials[] = {std::numeric_limits<double>::quiet_NaN(), inf, -inf, 0.0, -0.0,
                                               std::numeric_limits<double>::denorm_min(),
                                               std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                                               std::numeric_limits<double>::lowest(),
                                               std::numeric_limits<double>::epsilon(), -1.0, 1.0, 1e-300, 1e300,
                                               0.5, 90.0, 60.0, 1000.0, 1e5, 1e-3};
                return specials[byte() % (sizeof specials / sizeof specials[0])];
            }
            case 3: {
                const auto a = static_cast<std::int8_t>(byte());
                const auto b = static_cast<std::int8_t>(byte());
                return def * (1.0 + a / 64.0) + b / 128.0;
            }
            default: return def;
        }
    }
    template <class Int>
    Int integer(Int def) {
        if (empty()) return def;
        switch (byte() % 3) {
            case 1: return static_cast<Int>(raw64());
            case 2: return static_cast<Int>(static_cast<std::int8_t>(byte()));
            default: return def;
        }
    }
    bool flag(bool def) { return empty() ? def : (byte() & 1u) != 0; }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t at_ = 0;
};

WorldParams read_params(Reader& in) {
    WorldParams p;
    p.arena_length = in.real(p.arena_length);
    p.arena_width = in.real(p.arena_width);
    p.start_zone.centre.x = in.real(p.start_zone.centre.x);
    p.start_zone.centre.y = in.real(p.start_zone.centre.y);
    p.start_zone.length = in.real(p.start_zone.length);
    p.start_zone.width = in.real(p.start_zone.width);
    p.light.x = in.real(p.light.x);
    p.light.y = in.real(p.light.y);
    p.target_zone_radius = in.real(p.target_zone_radius);
    HillParams& h = p.hill;
    h.slope_deg = in.real(h.slope_deg);
    h.angle_deg = in.real(h.angle_deg);
    h.height = in.real(h.height);
    h.plateau_width = in.real(h.plateau_width);
    h.position = in.real(h.position);
    SbotParams& s = p.sbot;
    s.radius = in.real(s.radius);
    s.max_track_speed = in.real(s.max_track_speed);
    s.track_separation = in.real(s.track_separation);
    s.max_turret_rotation_speed = in.real(s.max_turret_rotation_speed);
    s.stall_angle_deg = in.real(s.stall_angle_deg);
    s.com_height = in.real(s.com_height);
    s.support_radius = in.real(s.support_radius);
    s.gripper_reach = in.real(s.gripper_reach);
    s.gripper_tolerance_deg = in.real(s.gripper_tolerance_deg);
    s.grip_gap = in.real(s.grip_gap);
    s.aperture_open = in.real(s.aperture_open);
    s.aperture_closed = in.real(s.aperture_closed);
    s.aperture_gripped = in.real(s.aperture_gripped);
    s.camera_range = in.real(s.camera_range);
    s.camera_self_occlusion = in.flag(s.camera_self_occlusion);
    s.proximity_half_angle_deg = in.real(s.proximity_half_angle_deg);
    p.sim.substeps = in.integer(p.sim.substeps);
    p.sim.collision_iterations = in.integer(p.sim.collision_iterations);
    p.sim.collision_tolerance = in.real(p.sim.collision_tolerance);
    FaultParams& f = p.faults;
    f.camera_miss_probability = in.real(f.camera_miss_probability);
    f.proximity_noise = in.real(f.proximity_noise);
    f.accelerometer_noise_deg = in.real(f.accelerometer_noise_deg);
    f.gripper_failure_probability = in.real(f.gripper_failure_probability);
    f.frozen_robot = in.integer(f.frozen_robot);
    p.robots = in.integer(p.robots);
    p.seed = in.integer(p.seed);
    p.place_robots = in.flag(p.place_robots);
    p.placement_clearance = in.real(p.placement_clearance);
    s.gripper_jaw_speed = in.real(s.gripper_jaw_speed);  // appended: older corpus inputs keep their meaning
    s.connected_drive_efficiency = in.real(s.connected_drive_efficiency);  // appended last, likewise
    return p;
}

// What one input may build: a few robots in a small arena (validation itself accepts far more).
bool small_enough(const WorldParams& p) {
    return p.robots <= 12 && p.arena_length * p.arena_width <= 200.0 &&
           p.start_zone.length * p.start_zone.width <= 50.0 && p.sim.substeps * p.sim.collision_iterations <= 5000;
}

// FUZZ_VERBOSE=1 prints what validation said (for triage and for checking seeds).
const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;

float command_speed(Reader& in, double max) {
    const std::uint8_t tag = in.byte();
    if (tag == 255) {  // any float bit pattern (NaN and inf must be refused by write())
        std::uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits |= static_cast<std::uint32_t>(in.byte()) << (8 * i);
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    return static_cast<float>((static_cast<int>(tag) - 127) / 100.0 * max);  // up to 1.27x the range
}

void check_pose(const World& w, std::size_t i) {
    const RobotView v = w.robot(i);
    check(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.heading) && std::isfinite(v.track_angle));
    check(std::isfinite(v.aperture));
}

void check_snapshot(const SensorSnapshot& s) {
    for (int k = 0; k < 3; ++k) check(std::isfinite(s.accelerometer[k]));
    check(s.camera.count <= max_blobs);
    for (std::size_t k = 0; k < s.camera.count; ++k)
        check(std::isfinite(s.camera.blobs[k].bearing) && std::isfinite(s.camera.blobs[k].distance));
    check(std::isfinite(s.camera.light_bearing));
    check(std::isfinite(s.turret_angle) && std::isfinite(s.left_track_speed) && std::isfinite(s.right_track_speed));
    check(std::isfinite(s.gripper.aperture));
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Reader in(data, size);
    const WorldParams p = read_params(in);
    const auto error = validate(p);
    if (verbose)
        std::fprintf(stderr, "validate: %s %s%s\n", error ? error->parameter : "ok", error ? error->reason : "",
                     !error && !small_enough(p) ? "(not built: too big for one input)" : "");
    if (error) {
        check(error->parameter != nullptr && error->parameter[0] != '\0');
        check(error->reason != nullptr && error->reason[0] != '\0');
        return 0;
    }
    if (!small_enough(p)) return 0;
    WorldResult created = World::create(p);
    check(created.ok());  // validate() accepted it
    World& w = created.world();
    check(w.robot_count() == p.robots);
    const bool boards = in.flag(false);
    for (std::size_t i = 0; i < w.robot_count(); ++i) {
        check_pose(w, i);
        MockHAL& hal = w.hal(i);
        if (boards) hal.set_resolution(MockHAL::Resolution::boards);
        check(hal.configure().ok() && hal.activate().ok());
    }
    const int steps = in.byte() % 9;
    SensorSnapshot snapshot;
    for (int t = 0; t < steps; ++t) {
        for (std::size_t i = 0; i < w.robot_count(); ++i) {
            ActuatorCommands c;
            c.left_track_speed = command_speed(in, p.sbot.max_track_speed);
            c.right_track_speed = command_speed(in, p.sbot.max_track_speed);
            c.turret_rotation_speed = command_speed(in, p.sbot.max_turret_rotation_speed);
            const std::uint8_t g = in.byte();
            c.gripper = static_cast<GripperCommand>(g % 3);
            for (std::size_t k = 0; k < c.leds.size(); ++k) c.leds[k] = static_cast<Colour>((g >> (k % 4 * 2)) % 4);
            const bool finite = std::isfinite(c.left_track_speed) && std::isfinite(c.right_track_speed) &&
                                std::isfinite(c.turret_rotation_speed);
            check(w.hal(i).write(c).ok() == finite);  // non-finite speeds are refused, finite accepted
            check(w.hal(i).read(snapshot).ok());
            check_snapshot(snapshot);
        }
        w.step();
        for (std::size_t i = 0; i < w.robot_count(); ++i) check_pose(w, i);
    }
    return 0;
}
