#pragma once
// What every state sees in one control tick.

#include <algorithm>
#include <cstdint>

#include "swarmbot/accelerometer_noise.hpp"
#include "swarmbot/behaviours.hpp"
#include "swarmbot/hal.hpp"
#include "swarmbot/parameters.hpp"
#include "swarmbot/percepts.hpp"
#include "swarmbot/random.hpp"

namespace swarmbot {

// Memory that outlives a single state.
struct Memory {
    // Set when this s-bot stayed Assembly Seed until the timeout: in the connected
    // coordination strategy it continues as the lead s-bot; otherwise as a follower.
    bool seeded = false;
    // Set when Self Assemble gave up (Parameters::self_assemble_give_up_time) and this s-bot
    // waits as a seed would; cleared when it becomes a seed. Such an s-bot does not go back to
    // Aggregate from Wait (wait.hpp): it gave up on the red it saw.
    bool gave_up_assembly = false;
    // Who has gripped this one since it last became a seed or assembled (linear morphology: it
    // invites no more grips, and asks a second gripper to let go). Reset by Assembly Seed and
    // Self Assemble on entry.
    behaviours::GripInvitation invitation{};
    // Lead s-bot: the remembered hill orientation, as the direction of steepest ascent measured
    // relative to the bearing of the light (so it stays valid while the swarm-bot rotates).
    bool hill_remembered = false;
    float hill_relative_to_light = 0.0f;
    int retreat_cycles = 0;  // lead: how many retreat-and-rotate cycles it has started
    // Lead: no driving in Responsive Phototaxis before this tick (set on leaving Rotate,
    // Parameters::lead_advance_delay).
    std::uint64_t lead_drive_after = 0;
    // A connected s-bot's track steering (behaviours::TrackSteering), across its states.
    behaviours::TrackSteering tracks{};
    // The accelerometer's noise, estimated every tick (Controller::tick), for hill detection.
    AccelerometerNoise accelerometer_noise{};
};

struct ControlContext {
    const Percepts& percepts;
    const Parameters& params;
    ActuatorCommands& command;
    Random& rng;
    Memory& memory;
    std::uint64_t tick;  // control ticks since the controller started

    float time() const { return static_cast<float>(tick) * params.control_period; }
    // Seconds since the tick `since` (e.g. when a state was entered).
    float seconds_since(std::uint64_t since) const { return static_cast<float>(tick - since) * params.control_period; }
    // Whether this s-bot is alone, not part of a swarm-bot: it grips nothing, no red LED has
    // touched its ring for Parameters::alone_confirm_ticks steering ticks running (every s-bot
    // of a basic or preemptive swarm-bot shows red in the connected states), and, linear,
    // nothing gripped it while it invited grips (Memory::invitation). A seed whose timeout
    // expired with nobody gripping it goes on alone through the connected states. (Not caught:
    // an s-bot pressed against a linear swarm-bot while it invited grips can take the LEDs
    // touching it for a grip; asking for LEDs within a swarm-bot's length as well cost connected
    // coordination 38 of 500 trials on the hill met straight on.)
    bool alone() const {
        return !percepts.gripper.connected && !memory.invitation.gripped_by_another &&
               memory.invitation.untouched_ticks >= params.alone_confirm_ticks;
    }
    // Danger of toppling of an s-bot on its own (strategy configuration X), the uphill bearing to
    // back off from, and whether it stands on a slope: where X's controller estimates the
    // accelerometer's noise, under noise the mean of the last few readings
    // (AccelerometerNoise::topple_risk, uphill_bearing, on_slope); otherwise this tick's reading.
    template <class X>
    ToppleRisk topple_risk() const {
        if constexpr (EstimatesAccelerometerNoise<X>) return memory.accelerometer_noise.topple_risk(percepts, params);
        return percepts.topple_danger ? ToppleRisk::danger : ToppleRisk::clear;
    }
    template <class X>
    float uphill_bearing() const {
        if constexpr (EstimatesAccelerometerNoise<X>) return memory.accelerometer_noise.uphill_bearing(percepts, params);
        return percepts.uphill_bearing;
    }
    template <class X>
    bool on_slope() const {
        if constexpr (EstimatesAccelerometerNoise<X>) return memory.accelerometer_noise.on_slope(percepts, params);
        return percepts.hill_detected;
    }
    // A connected s-bot: steer the tracks towards `bearing` (turret frame) and drive at `speed`
    // once every member can have turned its tracks (behaviours::TrackSteering). An s-bot that
    // is alone (alone()) drives there as a lone s-bot instead: its turret is not fixed, so
    // turning the tracks relative to it turns the turret over the tracks and leaves the tracks
    // where they point (found in the mock: lone seeds stood still in Connected Phototaxis,
    // tracks more than 45 deg off the light, for the rest of the trial).
    // Count the ticks running on which nothing touched this s-bot's ring (alone()).
    void note_ring_contact() {
        int& untouched = memory.invitation.untouched_ticks;
        untouched = (percepts.gripper.connected || percepts.red_attached()) ? 0 : std::min(untouched + 1, params.alone_confirm_ticks);
    }
    void steer_connected(float bearing, float speed) {
        note_ring_contact();
        if (alone()) {
            memory.tracks = behaviours::TrackSteering{};  // a new motion if it is gripped later
            behaviours::head_towards(command, percepts, params, bearing, speed);
            behaviours::align_tracks_with_turret(command, percepts, params);
            return;
        }
        memory.tracks.steer(command, percepts, params, tick, bearing, speed);
    }
};

}  // namespace swarmbot
