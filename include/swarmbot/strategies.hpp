// SPDX-License-Identifier: MIT
#pragma once
// The four strategies of the study, as configurations of one base machine (Figure 2), in two
// families that share every state type:
//
//   strategies::study::X   the seed's controller, as literally as its text allows
//   strategies::X          the refined family: the same, plus our refinements (refinements.hpp),
//                          each switched by Parameters::refinements; all off == study
//
//   independent   Independent execution only (Figure 5): the transition to Anti Phototaxis is
//                 disabled; only Independent Phototaxis and Avoid Obstacle ever run.
//   basic         Basic self-assembly response (Figure 2): starts in Independent Phototaxis.
//   preemptive    Preemptive self-assembly (Figure 7): starts in Aggregate.
//   coordination  Connected coordination (Figure 9): the basic machine with Connected
//                 Phototaxis replaced by Responsive Phototaxis of the lead extension (if this
//                 s-bot seeded) or of the follower extension (otherwise).
//
// A configuration X says which states exist (X::nodes), which one starts (X::start), what follows
// Wait (X::wait_transitions, X::leave_wait) and which refinements its states honour
// (X::refinements: none in the study family). Every machine also has Safe Stop, the fault state.

#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/follower.hpp"
#include "swarmbot/coordination/lead.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/refinement_edges.hpp"
#include "swarmbot/refinements.hpp"
#include "swarmbot/states/aggregate.hpp"
#include "swarmbot/states/anti_phototaxis.hpp"
#include "swarmbot/states/assembly_seed.hpp"
#include "swarmbot/states/avoid_obstacle.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"
#include "swarmbot/states/independent_phototaxis.hpp"
#include "swarmbot/states/safe_stop.hpp"
#include "swarmbot/states/self_assemble.hpp"
#include "swarmbot/states/wait.hpp"
#include "swarmbot/strategy_set.hpp"

namespace swarmbot {

namespace detail {
template <class List>
struct tree_of;
template <class... Nodes>
struct tree_of<hsm::type_list<Nodes...>> {
    using type = hsm::tree<Nodes...>;
};
}  // namespace detail

// Figure 2's states up to Wait; a configuration appends what follows Wait.
template <class X>
using self_assembly_nodes =
    hsm::type_list<hsm::leaf<IndependentPhototaxis<X>>, hsm::leaf<AvoidObstacle<X>>, hsm::leaf<AntiPhototaxis<X>>,
                   hsm::leaf<Aggregate<X>>, hsm::leaf<AssemblySeed<X>>, hsm::leaf<SelfAssemble<X>>, hsm::leaf<Wait<X>>>;

// After Wait: Figure 2's Connected Phototaxis.
template <class X>
struct ConnectedPhototaxisAfterWait {
    // A template, so that it is formed once X is complete (X derives from this).
    template <class Y = X>
    using wait_transitions = hsm::concat_t<hsm::transitions<ConnectedPhototaxis<Y, BaseRole>>,
                                           refinement_edge<Y, Refinement::lone_seed_rejoins, Aggregate<Y>>>;
    using nodes = hsm::type_list<hsm::leaf<ConnectedPhototaxis<X, BaseRole>>>;
    template <class Control>
    static void leave_wait(ControlContext&, Control& ctl) {
        hsm::transit<ConnectedPhototaxis<X, BaseRole>>(ctl);
    }
};

// After Wait: the lead or the follower extension of Figure 9.
template <class X>
struct CoordinationAfterWait {
    template <class Y = X>
    using wait_transitions =
        hsm::concat_t<hsm::transitions<LeadResponsivePhototaxis<Y>, FollowerResponsivePhototaxis<Y>>,
                      refinement_edge<Y, Refinement::branch_release, SelfAssemble<Y>>,
                      refinement_edge<Y, Refinement::lone_seed_rejoins, Aggregate<Y>>>;
    using nodes = hsm::type_list<
        hsm::composite<LeadSbot<X>, hsm::leaf<LeadResponsivePhototaxis<X>>, hsm::leaf<LeadAntiPhototaxis<X>>,
                       hsm::leaf<LeadRotate<X>>, hsm::leaf<ConnectedPhototaxis<X, LeadRole>>>,
        hsm::composite<FollowerSbot<X>, hsm::leaf<FollowerResponsivePhototaxis<X>>, hsm::leaf<FollowerAntiPhototaxis<X>>,
                       hsm::leaf<FollowerRotate<X>>, hsm::leaf<ConnectedPhototaxis<X, FollowerRole>>>>;
    template <class Control>
    static void leave_wait(ControlContext& c, Control& ctl) {
        if (c.memory.assembly.seeded) {
            hsm::transit<LeadResponsivePhototaxis<X>>(ctl);
        } else {
            hsm::transit<FollowerResponsivePhototaxis<X>>(ctl);
        }
    }
};

// A strategy built on Figure 2: its own starting state, and what follows Wait.
template <class Self, template <class> class Start, template <class> class AfterWait>
struct SelfAssemblyStrategy : AfterWait<Self> {
    using nodes = hsm::concat_t<self_assembly_nodes<Self>, typename AfterWait<Self>::nodes, hsm::type_list<hsm::leaf<SafeStop>>>;
    using start = Start<Self>;
};

// Independent execution only: Figure 5.
template <class Self>
struct IndependentStrategy {
    using nodes =
        hsm::type_list<hsm::leaf<IndependentPhototaxis<Self>>, hsm::leaf<AvoidObstacle<Self>>, hsm::leaf<SafeStop>>;
    using start = IndependentPhototaxis<Self>;
};

// Observer: see hsm/observer.hpp (none by default).
template <class X, class Observer = hsm::no_observer>
using strategy_machine = hsm::Machine<ControlContext, typename detail::tree_of<typename X::nodes>::type,
                                      typename X::start, SafeStop, hsm::history, Observer>;

namespace strategies {

namespace study {
struct Independent : IndependentStrategy<Independent> {
    static constexpr const char* name = "independent";
    static constexpr const char* title = "independent execution only (study)";
    static constexpr Family family = Family::study;
    static constexpr Refinements refinements{};
};
struct Basic : SelfAssemblyStrategy<Basic, IndependentPhototaxis, ConnectedPhototaxisAfterWait> {
    static constexpr const char* name = "basic";
    static constexpr const char* title = "basic self-assembly response (study)";
    static constexpr Family family = Family::study;
    static constexpr Refinements refinements{};
};
struct Preemptive : SelfAssemblyStrategy<Preemptive, Aggregate, ConnectedPhototaxisAfterWait> {
    static constexpr const char* name = "preemptive";
    static constexpr const char* title = "preemptive self-assembly (study)";
    static constexpr Family family = Family::study;
    static constexpr Refinements refinements{};
};
struct Coordination : SelfAssemblyStrategy<Coordination, IndependentPhototaxis, CoordinationAfterWait> {
    static constexpr const char* name = "coordination";
    static constexpr const char* title = "connected coordination (study)";
    static constexpr Family family = Family::study;
    static constexpr Refinements refinements{};
};
}  // namespace study

struct Independent : IndependentStrategy<Independent> {
    static constexpr const char* name = "independent";
    static constexpr const char* title = "independent execution only";
    static constexpr Family family = Family::refined;
    static constexpr Refinements refinements = refinements_for(for_independent);
};
struct Basic : SelfAssemblyStrategy<Basic, IndependentPhototaxis, ConnectedPhototaxisAfterWait> {
    static constexpr const char* name = "basic";
    static constexpr const char* title = "basic self-assembly response";
    static constexpr Family family = Family::refined;
    static constexpr Refinements refinements = refinements_for(for_basic);
};
struct Preemptive : SelfAssemblyStrategy<Preemptive, Aggregate, ConnectedPhototaxisAfterWait> {
    static constexpr const char* name = "preemptive";
    static constexpr const char* title = "preemptive self-assembly";
    static constexpr Family family = Family::refined;
    static constexpr Refinements refinements = refinements_for(for_preemptive);
};
struct Coordination : SelfAssemblyStrategy<Coordination, IndependentPhototaxis, CoordinationAfterWait> {
    static constexpr const char* name = "coordination";
    static constexpr const char* title = "connected coordination";
    static constexpr Family family = Family::refined;
    static constexpr Refinements refinements = refinements_for(for_coordination);
};

}  // namespace strategies

// The library's strategies: one set per family.
using StudyStrategies = StrategySet<strategies::study::Independent, strategies::study::Basic, strategies::study::Preemptive,
                                    strategies::study::Coordination>;
using RefinedStrategies =
    StrategySet<strategies::Independent, strategies::Basic, strategies::Preemptive, strategies::Coordination>;

// f.template operator()<Set>() with the strategy set of `family`.
template <class F>
decltype(auto) with_family(Family family, F&& f) {
    if (family == Family::study) return f.template operator()<StudyStrategies>();
    return f.template operator()<RefinedStrategies>();
}

// Call f.template operator()<Strategy>() for the strategy of `family` named `name`
// ("independent", "basic", "preemptive", "coordination"); returns false, calling nothing, if it is
// unknown.
template <class F>
bool with_strategy(Family family, const char* name, F&& f) {
    if (name == nullptr) return false;
    return with_family(family, [&]<class Set>() { return Set::with(name, f); });
}
// The refined family's strategy named `name`.
template <class F>
bool with_strategy(const char* name, F&& f) {
    return with_strategy(Family::refined, name, static_cast<F&&>(f));
}

}  // namespace swarmbot
