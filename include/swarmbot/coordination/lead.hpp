#pragma once
// Connected coordination, lead s-bot extension (Figure 9): the s-bot that seeded the assembly
// decides whether the swarm-bot meets a hill appropriately, and instructs the followers with
// its LEDs to advance (red), retreat (green), rotate (red and green) or go (blue).

#include <cmath>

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
// toppling), and its orientation is the mean of the horizontal gravity of those ticks. A
// connected s-bot's turret is fixed in the swarm-bot, which turns slowly, so the readings of a
// few ticks share one frame.
struct HillMeasurement {
    int ticks = 0;       // consecutive ticks with a hill detected
    float sum_x = 0.0f;  // sum of their horizontal gravity, turret frame (sin(inclination) uphill)
    float sum_y = 0.0f;

    void reset() { *this = HillMeasurement{}; }
    // Take this tick's percepts; true when the hill is confirmed.
    bool observe(const Percepts& p, const Parameters& prm) {
        if (!p.hill_detected) {
            reset();
            return false;
        }
        ++ticks;
        sum_x += std::sin(p.inclination) * std::cos(p.uphill_bearing);
        sum_y += std::sin(p.inclination) * std::sin(p.uphill_bearing);
        return ticks >= prm.hill_confirm_ticks || p.topple_danger;
    }
    float uphill_bearing() const { return std::atan2(sum_y, sum_x); }
};

// A neighbouring s-bot signals retreat: it shows green and no red. (An s-bot still in Rotate
// shows red and green; taking that for a retreat would restart the cycle the moment it ends.)
inline bool retreat_signalled(const Percepts& p, const Parameters& prm) {
    const bool green_near = p.green.seen && p.green.distance < prm.neighbour_range;
    const bool red_near = p.red.seen && p.red.distance < prm.neighbour_range;
    return green_near && !red_near;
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
        if (hill.observe(p, c.params)) {
            const float uphill = hill.uphill_bearing();
            // A lone lead (no follower seen) has no axis to get wrong.
            if (!p.neighbours_seen || coordination::orientation_appropriate(p.neighbour_bearing, uphill, c.params)) {
                ctl.template transit<ConnectedPhototaxis<X, LeadRole>>();
                return;
            }
            c.memory.hill_relative_to_light = wrap_angle(uphill - p.light_bearing);
            c.memory.hill_remembered = true;
            ctl.template transit<LeadAntiPhototaxis<X>>();
            return;
        }
        if (p.light_visible) {
            c.steer_connected(p.light_bearing, c.params.max_track_speed);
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
        if (std::fabs(last_error) <= prm.orientation_tolerance) {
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
