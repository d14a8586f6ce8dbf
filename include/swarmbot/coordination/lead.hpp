#pragma once
// Connected coordination, lead s-bot extension (Figure 9): the s-bot that seeded the assembly
// decides whether the swarm-bot meets a hill appropriately, and instructs the followers with
// its LEDs to advance (red), retreat (green), rotate (red and green) or go (blue).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "swarmbot/angles.hpp"
#include "swarmbot/behaviours.hpp"
#include "swarmbot/control_context.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"

namespace swarmbot {

template <class X> struct LeadResponsivePhototaxis;
template <class X> struct LeadAntiPhototaxis;
template <class X> struct LeadRotate;

// The composite that groups the lead's extension states (drawn as "Lead s-bot").
template <class X>
struct LeadSbot {
    static constexpr const char* name = "Lead s-bot";
};

namespace coordination {
// The swarm-bot meets the hill appropriately when its axis is perpendicular to the ridge,
// i.e. parallel to the slope direction, within the tolerance (20 degrees).
inline bool orientation_appropriate(float axis_bearing, float uphill_bearing, const Parameters& prm) {
    return axis_difference(axis_bearing, uphill_bearing) <= prm.orientation_tolerance;
}
// A hill met in Responsive Phototaxis, measured over consecutive ticks. One accelerometer
// reading decides badly under noise: with 2 deg of noise an s-bot on flat ground reads more than
// the 6 deg detection threshold about once in 90 ticks (each such reading would start a retreat),
// and just past the threshold the uphill bearing of one reading is off by about atan(2 / 6) =
// 18 deg, as much as the 20 deg tolerance. So a hill counts once it is detected on
// Parameters::hill_confirm_ticks ticks running (or at once when the s-bot is in danger of
// toppling), and its orientation is the mean of the horizontal gravity of those ticks. Under
// more noise the threshold itself rises (AccelerometerNoise::hill_threshold). A
// connected s-bot's turret is fixed in the swarm-bot, which turns slowly, so the readings of a
// few ticks share one frame.
struct HillMeasurement {
    int ticks = 0;       // consecutive ticks with a hill detected
    float sum_x = 0.0f;  // sum of their horizontal gravity, turret frame (sin(inclination) uphill)
    float sum_y = 0.0f;
    float sum_xx = 0.0f;  // and of its squares and product, for the scatter across the mean
    float sum_yy = 0.0f;
    float sum_xy = 0.0f;

    void reset() { *this = HillMeasurement{}; }
    // Take this tick's percepts; true when the hill is confirmed.
    // `threshold` is the inclination that counts as a hill (AccelerometerNoise::hill_threshold);
    // the danger of toppling confirms at once when it lies as far above it as
    // topple_danger_inclination lies above hill_detection_inclination.
    bool observe(const Percepts& p, const Parameters& prm, float threshold) {
        if (!(p.inclination > threshold)) {
            reset();
            return false;
        }
        ++ticks;
        const auto [x, y] = horizontal_gravity(p);
        sum_x += x;
        sum_y += y;
        sum_xx += x * x;
        sum_yy += y * y;
        sum_xy += x * y;
        const float danger = threshold + (prm.topple_danger_inclination - prm.hill_detection_inclination);
        return ticks >= prm.hill_confirm_ticks || p.inclination > danger;
    }
    // Standard error (rad) of the mean uphill bearing: the readings' scatter across the mean
    // direction, over the mean's length. Climbing onto a hill the readings grow along the mean,
    // so without noise it stays near 0; with accelerometer noise it shrinks with more readings
    // and with steeper ground. Infinite below two readings.
    float bearing_standard_error() const {
        if (ticks < 2) return std::numeric_limits<float>::infinity();
        const float n = static_cast<float>(ticks);
        const float mx = sum_x / n, my = sum_y / n;
        const float length2 = mx * mx + my * my;
        if (!(length2 > 0.0f)) return std::numeric_limits<float>::infinity();
        // Sum over the readings of (v . w)^2, w the unit vector across the mean; the mean's own
        // component across is 0, so the variance has n - 1 degrees of freedom.
        const float across = (my * my * sum_xx - 2.0f * mx * my * sum_xy + mx * mx * sum_yy) / length2;
        const float variance = std::max(across, 0.0f) / (n - 1.0f);
        return std::atan(std::sqrt(variance / n) / std::sqrt(length2));
    }
    // The mean reading, not one of them, is in danger of toppling.
    bool mean_topple_danger(const Parameters& prm) const {
        const float n = static_cast<float>(ticks);
        return ticks > 0 && std::hypot(sum_x / n, sum_y / n) > std::sin(prm.topple_danger_inclination);
    }
    float uphill_bearing() const { return std::atan2(sum_y, sum_x); }
};

// The lead's verdict on a confirmed hill. The mean uphill bearing carries a standard error
// (HillMeasurement::bearing_standard_error): while the axis's difference from it is within
// Parameters::hill_decision_margin standard errors of the 20 deg tolerance, either verdict may
// be wrong, so the lead measures on (up to hill_measure_max_ticks, or until the mean reading is
// in danger of toppling). Without noise the error stays near zero and it decides at once.
enum class Judgement : std::uint8_t { appropriate, inappropriate, undecided };
inline Judgement judge_orientation(const HillMeasurement& hill, float axis_bearing, const Parameters& prm) {
    const float difference = axis_difference(axis_bearing, hill.uphill_bearing());
    const bool appropriate = orientation_appropriate(axis_bearing, hill.uphill_bearing(), prm);
    const bool forced = hill.ticks >= prm.hill_measure_max_ticks || hill.mean_topple_danger(prm) ||
                        hill.ticks < prm.hill_confirm_ticks;  // confirmed by one reading's danger
    const float margin = prm.hill_decision_margin * hill.bearing_standard_error();
    if (forced || std::fabs(difference - prm.orientation_tolerance) > margin) {
        return appropriate ? Judgement::appropriate : Judgement::inappropriate;
    }
    return Judgement::undecided;
}

// A neighbouring s-bot signals retreat: it shows green and no red. (An s-bot still in Rotate
// shows red and green; taking that for a retreat would restart the cycle the moment it ends.)
// A follower also reads the s-bot it grips on its own: green on both sides of it and no red is
// that s-bot's retreat ("if the follower s-bot ... perceives green"), whatever the s-bot that
// grips this one still shows behind it. Read together with every other near LED, that s-bot's
// red hid the green: the middle follower of a chain of three passed the lead's retreat on only
// once it met the hill itself, a second or two later, while the lead backed away at one end
// and the last follower still climbed at the other, turning the chain on the slope. (A gripped
// s-bot in Rotate shows red on one side, as Follower Rotate reads it, so this is no Rotate.)
inline bool retreat_signalled(const Percepts& p, const Parameters& prm) {
    const bool green_near = p.green.seen && p.green.distance < prm.neighbour_range;
    const bool red_near = p.red.seen && p.red.distance < prm.neighbour_range;
    const bool gripped_retreats =
        p.gripper.connected && p.green.gripped_left && p.green.gripped_right && !p.red.gripped_seen;
    return (green_near && !red_near) || gripped_retreats;
}
// Lead, in Rotate: signed angle (turret frame) by which the swarm-bot must turn so that the
// followers lie on the side away from the remembered hill (the lead then meets it first).
inline float lead_rotation_error(const Percepts& p, const Memory& m) {
    const float hill = p.light_bearing + m.hill_relative_to_light;  // remembered uphill direction now
    return wrap_angle(hill + pi - p.neighbour_bearing);
}
}  // namespace coordination

// Responsive Phototaxis (red LEDs), lead: collective phototaxis while checking any hill met
// (measured over a few ticks: coordination::HillMeasurement). Hill appropriate -> Connected
// Phototaxis, no further checks. Not appropriate -> remember the hill's orientation relative to
// the light -> Anti Phototaxis. Green perceived (a follower met the hill first) -> Anti
// Phototaxis, estimating the hill as lying towards the nearest follower (hill orientation
// perpendicular to the swarm-bot's axis).
template <class X>
struct LeadResponsivePhototaxis {
    static constexpr const char* name = "Responsive Phototaxis";
    using transitions = hsm::transitions<ConnectedPhototaxis<X, LeadRole>, LeadAntiPhototaxis<X>>;

    coordination::HillMeasurement hill{};

    template <class Control>
    void enter(ControlContext&, Control&) {
        hill.reset();
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        behaviours::set_leds(c.command, Colour::red);
        c.command.gripper = GripperCommand::hold;
        if (coordination::retreat_signalled(p, c.params) && p.neighbours_seen) {
            c.memory.hill_relative_to_light = wrap_angle(p.neighbour_bearing - p.light_bearing);
            c.memory.hill_remembered = true;
            ctl.template transit<LeadAntiPhototaxis<X>>();
            return;
        }
        if (hill.observe(p, c.params, c.memory.accelerometer_noise.hill_threshold(c.params))) {
            const float uphill = hill.uphill_bearing();
            // A lone lead (no follower seen) has no axis to get wrong.
            if (!p.neighbours_seen) {
                ctl.template transit<ConnectedPhototaxis<X, LeadRole>>();
                return;
            }
            switch (coordination::judge_orientation(hill, p.neighbour_bearing, c.params)) {
                case coordination::Judgement::appropriate:
                    ctl.template transit<ConnectedPhototaxis<X, LeadRole>>();
                    return;
                case coordination::Judgement::inappropriate:
                    c.memory.hill_remembered = true;
                    c.memory.hill_relative_to_light = wrap_angle(uphill - p.light_bearing);
                    ctl.template transit<LeadAntiPhototaxis<X>>();
                    return;
                case coordination::Judgement::undecided:
                    break;  // measure on, driving on
            }
        }
        if (p.light_visible) {
            // Leaving Rotate, it waits for the chain's far end (Parameters::lead_advance_delay).
            const bool waiting = c.tick < c.memory.lead_drive_after;
            c.steer_connected(p.light_bearing, waiting ? 0.0f : c.params.max_track_speed);
        } else {
            behaviours::stop_tracks(c.command);
        }
    }
};

// Anti Phototaxis (green LEDs), lead: retreat from the light; after a timeout -> Rotate.
template <class X>
struct LeadAntiPhototaxis {
    static constexpr const char* name = "Anti Phototaxis";
    using transitions = hsm::transitions<LeadRotate<X>>;

    std::uint64_t entered_at = 0;

    template <class Control>
    void enter(ControlContext& c, Control&) {
        entered_at = c.tick;
        ++c.memory.retreat_cycles;
    }

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        behaviours::set_leds(c.command, Colour::green);
        if (c.seconds_since(entered_at) >= prm.lead_retreat_duration) {
            ctl.template transit<LeadRotate<X>>();
            return;
        }
        c.steer_connected(p.light_bearing + pi, prm.max_track_speed * prm.anti_phototaxis_speed_fraction);
    }
};

// Rotate (red and green LEDs), lead: turn the swarm-bot until its axis is appropriate for the
// remembered hill with the lead nearest the hill, by moving perpendicular to the axis; green
// LEDs on the side it moves towards, red on the other. Then -> Responsive Phototaxis.
// "Appropriate" here is Parameters::rotate_stop_tolerance, well inside the 20 deg the lead
// judges the hill by, so that the axis still lies inside those 20 deg when it meets the hill.
template <class X>
struct LeadRotate {
    static constexpr const char* name = "Rotate";
    using transitions = hsm::transitions<LeadResponsivePhototaxis<X>>;

    float last_error = 0.0f;  // for tests and logs

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        const Percepts& p = c.percepts;
        const Parameters& prm = c.params;
        if (!p.neighbours_seen) {  // nobody to rotate: the swarm-bot is this s-bot alone
            ctl.template transit<LeadResponsivePhototaxis<X>>();
            return;
        }
        last_error = coordination::lead_rotation_error(p, c.memory);
        if (std::fabs(last_error) <= prm.rotate_stop_tolerance) {
            const float wait = prm.connected_start_hold + prm.lead_advance_delay;
            c.memory.lead_drive_after = c.tick + static_cast<std::uint64_t>(ticks_of(wait, prm));
            ctl.template transit<LeadResponsivePhototaxis<X>>();
            return;
        }
        // Anti-clockwise rotation (error > 0) moves the lead, at the end opposite the followers,
        // towards axis - 90 degrees; clockwise towards axis + 90 degrees.
        const float move = p.neighbour_bearing + (last_error > 0.0f ? -pi / 2 : pi / 2);
        behaviours::set_led_halves(c.command, move, Colour::green, Colour::red);
        c.steer_connected(move, prm.max_track_speed * prm.rotate_speed_fraction);
    }
};

}  // namespace swarmbot
