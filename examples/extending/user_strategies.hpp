// SPDX-License-Identifier: MIT
#pragma once
// Two strategies a user derives from the library's basic self-assembly response without copying
// a state body (docs/extending.md):
//   BasicWithoutAntiPhototaxis  drops Anti Phototaxis from the base machine
//   CarefulBasic                replaces Independent Phototaxis by a new state, Careful Phototaxis

#include "swarmbot/hsm/edit.hpp"
#include "swarmbot/strategies.hpp"
#include "swarmbot/strategy_set.hpp"

namespace user {

using namespace swarmbot;

// Dropping a state: the configuration's node list is the basic one without Anti Phototaxis.
// Independent Phototaxis, which leads there only where the machine has it, now heads for the
// light at full speed as in independent execution (Figure 5), so no s-bot ever aggregates.
struct BasicWithoutAntiPhototaxis
    : SelfAssemblyStrategy<BasicWithoutAntiPhototaxis, IndependentPhototaxis, ConnectedPhototaxisAfterWait> {
    using nodes = hsm::without_t<SelfAssemblyStrategy::nodes, AntiPhototaxis<BasicWithoutAntiPhototaxis>>;
    static constexpr const char* name = "basic-without-anti-phototaxis";
    static constexpr const char* title = "basic self-assembly response without Anti Phototaxis";
    static constexpr Family family = Family::refined;
    static constexpr Refinements refinements = strategies::Basic::refinements;
};

// A new state that stands in for Independent Phototaxis: it does what Independent Phototaxis
// does (same transitions, same LEDs) but never drives faster than `speed_fraction` of the
// maximum track speed. Every transition the other states request to Independent Phototaxis
// reaches it.
template <class X>
struct CarefulPhototaxis : IndependentPhototaxis<X> {
    using replaces = IndependentPhototaxis<X>;
    static constexpr const char* name = "Careful Phototaxis";
    static constexpr float speed_fraction = 0.5f;

    template <class Control>
    void update(ControlContext& c, Control& ctl) {
        IndependentPhototaxis<X>::update(c, ctl);
        const float limit = speed_fraction * c.params.max_track_speed;
        c.command.left_track_speed = std::clamp(c.command.left_track_speed, -limit, limit);
        c.command.right_track_speed = std::clamp(c.command.right_track_speed, -limit, limit);
    }
};

struct CarefulBasic : SelfAssemblyStrategy<CarefulBasic, IndependentPhototaxis, ConnectedPhototaxisAfterWait> {
    using nodes = hsm::replace_t<SelfAssemblyStrategy::nodes, IndependentPhototaxis<CarefulBasic>,
                                 CarefulPhototaxis<CarefulBasic>>;
    static constexpr const char* name = "careful-basic";
    static constexpr const char* title = "basic self-assembly response, careful phototaxis";
    static constexpr Family family = Family::refined;
    static constexpr Refinements refinements = strategies::Basic::refinements;
};

// The strategies this user's programs accept by name.
using Strategies = StrategySet<strategies::Basic, BasicWithoutAntiPhototaxis, CarefulBasic>;

}  // namespace user
