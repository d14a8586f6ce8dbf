// SPDX-License-Identifier: MIT
#pragma once
// Refinements: every rule of ours that the study's controller text does not have, each a named,
// switchable unit. The study family of strategies is the seed's controller; the refined family is
// the same states with the refinements that its strategy configuration honours (X::refinements),
// each switched on or off at run time by Parameters::refinements. With every switch off a refined
// strategy behaves exactly as its study counterpart (tests/integration/test_families.cpp).
// docs/refinements.md gives each one's reason and its ablation figures.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace swarmbot {

enum class Refinement : std::uint8_t {
    independent_slows,
    avoid_slows,
    avoid_retreats,
    downhill_retreat,
    noise_aware_danger,
    competing_seed_window,
    lone_seed_rejoins,
    grasp_lapse,
    self_assemble_downhill,
    self_assemble_unstick,
    self_assemble_give_up,
    linear_invitation,
    branch_release,
    branch_avoidance,
    connected_start_hold,
    lone_steering,
    hill_confirmation,
    noise_aware_hill,
    hill_decision_margin,
    lone_lead,
    narrow_retreat_signal,
    near_go_signal,
    follower_goes_on_blue,
    advance_confirmation,
    rotate_past_tolerance,
    lead_advance_delay,
    signal_timeout,
    lonely_seed,
    blocked_approach,
    front_go_signal,
    branch_release_once,
};
inline constexpr std::size_t refinement_count = 31;

// A set of refinements (a bit per Refinement).
class Refinements {
public:
    constexpr Refinements() = default;
    static constexpr Refinements none() { return Refinements{}; }
    static constexpr Refinements all() { return Refinements{(std::uint32_t{1} << refinement_count) - 1u}; }
    static constexpr Refinements from_bits(std::uint32_t bits) { return Refinements{bits & all().bits_}; }
    template <class... R>
    static constexpr Refinements of(R... r) {
        return Refinements{((std::uint32_t{1} << static_cast<unsigned>(r)) | ... | 0u)};
    }

    constexpr bool has(Refinement r) const { return (bits_ >> static_cast<unsigned>(r)) & 1u; }
    constexpr Refinements with(Refinement r) const { return Refinements{bits_ | bit(r)}; }
    constexpr Refinements without(Refinement r) const { return Refinements{bits_ & ~bit(r)}; }
    constexpr Refinements operator&(Refinements o) const { return Refinements{bits_ & o.bits_}; }
    constexpr Refinements operator|(Refinements o) const { return Refinements{bits_ | o.bits_}; }
    constexpr bool empty() const { return bits_ == 0; }
    constexpr std::uint32_t bits() const { return bits_; }
    constexpr std::size_t size() const {
        std::size_t n = 0;
        for (std::uint32_t b = bits_; b != 0; b &= b - 1) ++n;
        return n;
    }
    friend constexpr bool operator==(Refinements, Refinements) = default;

private:
    constexpr explicit Refinements(std::uint32_t bits) : bits_(bits) {}
    static constexpr std::uint32_t bit(Refinement r) { return std::uint32_t{1} << static_cast<unsigned>(r); }
    std::uint32_t bits_ = 0;
};

// Which strategies of the refined family a refinement applies to.
enum StrategyMask : std::uint8_t {
    for_independent = 1,
    for_basic = 2,
    for_preemptive = 4,
    for_coordination = 8,
    for_self_assembly = for_basic | for_preemptive | for_coordination,
    for_every_strategy = for_independent | for_self_assembly,
};

struct RefinementInfo {
    Refinement id;
    const char* name;         // snake_case, as the command line and --json spell it
    const char* states;       // the states whose rules it changes
    std::uint8_t strategies;  // StrategyMask
    const char* parameters;   // the Parameters it owns, comma-separated ("" if none)
    const char* description;  // one line
};

inline constexpr std::array<RefinementInfo, refinement_count> refinement_table{{
    {Refinement::independent_slows, "independent_slows", "Independent Phototaxis", for_independent, "",
     "independent execution reduces its speed with the inclination (the seed: constant speed irrespective of terrain)"},
    {Refinement::avoid_slows, "avoid_slows", "Avoid Obstacle", for_every_strategy, "",
     "Avoid Obstacle reduces its speed with the inclination, as Independent Phototaxis does"},
    {Refinement::avoid_retreats, "avoid_retreats", "Avoid Obstacle", for_self_assembly, "",
     "danger of toppling in Avoid Obstacle -> Anti Phototaxis (an added edge)"},
    {Refinement::downhill_retreat, "downhill_retreat", "Anti Phototaxis", for_self_assembly, "careful_turn_bearing",
     "on a slope Anti Phototaxis turns on the spot and retreats straight downhill, not away from the light"},
    {Refinement::noise_aware_danger, "noise_aware_danger", "Independent Phototaxis, Avoid Obstacle, Anti Phototaxis, Self Assemble",
     for_coordination, "danger_noise_multiple, danger_hold_margin, noise_estimate_rate",
     "a lone s-bot's danger of toppling reads the mean of enough readings to stand clear of the estimated accelerometer noise, and it holds still while that is uncertain"},
    {Refinement::competing_seed_window, "competing_seed_window", "Assembly Seed", for_self_assembly, "competing_seed_window",
     "Assembly Seed goes back to Aggregate only for red seen within competing_seed_window of entry, or within 3 s red of another swarm-bot while nobody grips it (the seed: any red within 3 s)"},
    {Refinement::lone_seed_rejoins, "lone_seed_rejoins", "Wait", for_self_assembly, "alone_confirm_ticks",
     "a seed nobody gripped that sees red leaves Wait for Aggregate (an added edge)"},
    {Refinement::grasp_lapse, "grasp_lapse", "Self Assemble", for_self_assembly, "grasp_lapse_ticks",
     "while the jaws close, grasping requirements missing for grasp_lapse_ticks open them again"},
    {Refinement::self_assemble_downhill, "self_assemble_downhill", "Self Assemble", for_self_assembly, "",
     "in danger of toppling Self Assemble backs off downhill instead of following its perceptron"},
    {Refinement::self_assemble_unstick, "self_assemble_unstick", "Self Assemble", for_self_assembly,
     "self_assemble_stuck_time, self_assemble_back_off_time, self_assemble_turn_time",
     "pressed forward against something for self_assemble_stuck_time without a grip, Self Assemble backs off and turns"},
    {Refinement::self_assemble_give_up, "self_assemble_give_up", "Self Assemble", for_self_assembly, "self_assemble_give_up_time",
     "no grip within self_assemble_give_up_time -> Wait, as a seed whose timeout expired"},
    {Refinement::linear_invitation, "linear_invitation", "Assembly Seed, Wait, Self Assemble", for_coordination, "grip_signal_ticks",
     "linear swarm-bots: a gripped s-bot goes dark, a gripper invites at its rear only and signals its grip, a follower leaves Wait after the s-bot it holds, and Self Assemble uses the weights evolved for rear-lit chain ends"},
    {Refinement::branch_release, "branch_release", "Wait", for_coordination,
     "release_signal_ticks, second_grip_separation, shared_ring_sector",
     "of two s-bots gripping one, the second lets go and assembles again (Wait -> Self Assemble, an added edge)"},
    {Refinement::branch_avoidance, "branch_avoidance", "Self Assemble", for_coordination, "branch_memory_ticks",
     "Self Assemble does not grip while an assembled s-bot's red touched its side within branch_memory_ticks"},
    {Refinement::connected_start_hold, "connected_start_hold", "Connected Phototaxis, Responsive Phototaxis, Anti Phototaxis, Rotate",
     for_self_assembly, "connected_start_hold, connected_new_motion_jump",
     "at the start of every new motion a connected s-bot only turns its tracks for connected_start_hold, then drives"},
    {Refinement::lone_steering, "lone_steering", "Connected Phototaxis, Responsive Phototaxis, Anti Phototaxis, Rotate",
     for_self_assembly, "alone_confirm_ticks",
     "an s-bot alone in a connected state steers as a lone s-bot (its turret is not fixed)"},
    {Refinement::hill_confirmation, "hill_confirmation", "Responsive Phototaxis", for_coordination, "hill_confirm_ticks",
     "a hill counts once detected on hill_confirm_ticks ticks running, its orientation the mean of those readings"},
    {Refinement::noise_aware_hill, "noise_aware_hill", "Responsive Phototaxis", for_coordination,
     "hill_noise_multiple, noise_estimate_rate",
     "hill detection stands clear of the estimated accelerometer noise"},
    {Refinement::hill_decision_margin, "hill_decision_margin", "Responsive Phototaxis (lead)", for_coordination,
     "hill_decision_margin, hill_measure_max_ticks",
     "the lead judges the orientation once the axis is clear of the tolerance by hill_decision_margin standard errors, measuring on meanwhile"},
    {Refinement::lone_lead, "lone_lead", "Responsive Phototaxis (lead), Rotate (lead)", for_coordination, "",
     "a lead that sees no follower does not judge or rotate: Responsive Phototaxis -> Connected Phototaxis, Rotate -> Responsive Phototaxis"},
    {Refinement::narrow_retreat_signal, "narrow_retreat_signal", "Responsive Phototaxis", for_coordination, "neighbour_range",
     "'perceives green' is green near without red near, or the gripped s-bot retreating, and is read before the hill"},
    {Refinement::near_go_signal, "near_go_signal", "Responsive Phototaxis (follower)", for_coordination, "neighbour_range",
     "a follower's 'perceives blue' is blue within neighbour_range, read before the hill and green"},
    {Refinement::follower_goes_on_blue, "follower_goes_on_blue", "Anti Phototaxis (follower), Rotate (follower)", for_coordination,
     "neighbour_range", "a follower in Anti Phototaxis or Rotate that sees blue near goes on to Connected Phototaxis (added edges)"},
    {Refinement::advance_confirmation, "advance_confirmation", "Rotate (follower)", for_coordination, "advance_confirm_ticks",
     "a follower in Rotate advances only after reading 'only red in front' on advance_confirm_ticks ticks running"},
    {Refinement::rotate_past_tolerance, "rotate_past_tolerance", "Rotate (lead)", for_coordination, "rotate_stop_tolerance",
     "the lead's Rotate turns the swarm-bot to within rotate_stop_tolerance of the hill, inside the 20 deg"},
    {Refinement::lead_advance_delay, "lead_advance_delay", "Responsive Phototaxis (lead)", for_coordination, "lead_advance_delay",
     "leaving Rotate the lead waits lead_advance_delay (and its start hold) before it drives"},
    {Refinement::signal_timeout, "signal_timeout", "Anti Phototaxis (follower), Rotate", for_coordination, "signal_timeout",
     "a follower in Anti Phototaxis or Rotate, or a lead in Rotate, still there after signal_timeout goes on to Responsive Phototaxis (an added edge for the follower's Anti Phototaxis)"},
    {Refinement::lonely_seed, "lonely_seed", "Aggregate", for_self_assembly, "lonely_aggregate_time",
     "an s-bot in Aggregate that has seen neither red nor green for lonely_aggregate_time becomes a seed (then, nobody gripping it, it drives to the light alone)"},
    {Refinement::blocked_approach, "blocked_approach", "Aggregate", for_self_assembly, "blocked_approach_time",
     "an s-bot in Aggregate that approaches red far with an obstacle in its way for blocked_approach_time goes on to Self Assemble"},
    {Refinement::front_go_signal, "front_go_signal", "Responsive Phototaxis (follower), Anti Phototaxis (follower), Rotate (follower)",
     for_coordination, "", "near_go_signal's and follower_goes_on_blue's blue is blue on the s-bot the follower grips"},
    {Refinement::branch_release_once, "branch_release_once", "Wait, Self Assemble", for_coordination, "",
     "an s-bot that let go of a branch once (branch_release) keeps its next grip wherever it is: branch_release and branch_avoidance no longer apply to it"},
}};

constexpr const RefinementInfo& refinement_info(Refinement r) { return refinement_table[static_cast<std::size_t>(r)]; }
constexpr const char* refinement_name(Refinement r) { return refinement_info(r).name; }

// The refinement named `name`; false if none is.
constexpr bool parse_refinement(std::string_view name, Refinement& out) {
    for (const RefinementInfo& info : refinement_table) {
        if (name == info.name) {
            out = info.id;
            return true;
        }
    }
    return false;
}

// The refinements that apply to strategies of `mask` (StrategyMask).
constexpr Refinements refinements_for(std::uint8_t mask) {
    Refinements set;
    for (const RefinementInfo& info : refinement_table) {
        if ((info.strategies & mask) != 0) set = set.with(info.id);
    }
    return set;
}

namespace detail {
constexpr bool refinement_table_in_order() {
    for (std::size_t i = 0; i < refinement_count; ++i) {
        if (static_cast<std::size_t>(refinement_table[i].id) != i) return false;
    }
    return true;
}
}  // namespace detail
static_assert(detail::refinement_table_in_order(), "refinement_table must list the refinements in enum order");
static_assert(static_cast<std::size_t>(Refinement::branch_release_once) + 1 == refinement_count);

// Whether strategy configuration X runs refinement r with parameters of set `on`: X honours it
// (X::refinements; empty for the study family, so the check folds away there) and it is on.
template <class X>
constexpr bool uses(Refinements on, Refinement r) {
    return X::refinements.has(r) && on.has(r);
}

}  // namespace swarmbot
