#pragma once
// The four strategies of the study, as configurations of one base machine (Figure 2):
//
//   independent   Independent execution only (Figure 5): the transition to Anti Phototaxis is
//                 disabled; only Independent Phototaxis and Avoid Obstacle ever run.
//   basic         Basic self-assembly response (Figure 2): starts in Independent Phototaxis.
//   preemptive    Preemptive self-assembly (Figure 7): starts in Aggregate.
//   coordination  Connected coordination (Figure 9): the basic machine with Connected
//                 Phototaxis replaced by Responsive Phototaxis of the lead extension (if this
//                 s-bot seeded) or of the follower extension (otherwise).
//
// A configuration X says which states exist (X::nodes), which one starts (X::start) and what
// follows Wait (X::after_wait, X::leave_wait). Every machine also has Safe Stop, the fault state.

#include "swarmbot/control_context.hpp"
#include "swarmbot/coordination/follower.hpp"
#include "swarmbot/coordination/lead.hpp"
#include "swarmbot/hsm/machine.hpp"
#include "swarmbot/linear_self_assembly_weights.hpp"
#include "swarmbot/self_assembly_weights.hpp"
#include "swarmbot/states/aggregate.hpp"
#include "swarmbot/states/anti_phototaxis.hpp"
#include "swarmbot/states/assembly_seed.hpp"
#include "swarmbot/states/avoid_obstacle.hpp"
#include "swarmbot/states/connected_phototaxis.hpp"
#include "swarmbot/states/independent_phototaxis.hpp"
#include "swarmbot/states/safe_stop.hpp"
#include "swarmbot/states/self_assemble.hpp"
#include "swarmbot/states/wait.hpp"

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
    static constexpr behaviours::Morphology morphology = behaviours::Morphology::any;  // whatever shape the s-bots grip into
    // Self Assemble's perceptron, evolved against structures lit all round.
    static constexpr const PerceptronWeights* assembly_weights = &self_assembly_weights;
    using after_wait = hsm::transitions<ConnectedPhototaxis<X, BaseRole>>;
    // Wait may also hand back to Aggregate: a seed nobody joined that sees red (wait.hpp).
    using wait_transitions = hsm::transitions<ConnectedPhototaxis<X, BaseRole>, Aggregate<X>>;
    using nodes = hsm::type_list<hsm::leaf<ConnectedPhototaxis<X, BaseRole>>>;
    template <class Control>
    static void leave_wait(ControlContext&, Control& ctl) {
        ctl.template transit<ConnectedPhototaxis<X, BaseRole>>();
    }
};

// After Wait: the lead or the follower extension of Figure 9.
template <class X>
struct CoordinationAfterWait {
    // The lead/follower protocol assumes a linear swarm-bot (the seed text: the s-bot a follower
    // grips "is guaranteed to be closer to the lead s-bot in a linear morphology").
    static constexpr behaviours::Morphology morphology = behaviours::Morphology::linear;
    // Self Assemble's perceptron, evolved against rear-lit chain ends (evolve_self_assembly --targets linear).
    static constexpr const PerceptronWeights* assembly_weights = &linear_self_assembly_weights;
    // Responsive Phototaxis's hill detection stands clear of the accelerometer's noise, which the
    // controller estimates every tick (AccelerometerNoise); the other strategies skip that work.
    static constexpr bool estimates_accelerometer_noise = true;
    using after_wait = hsm::transitions<LeadResponsivePhototaxis<X>, FollowerResponsivePhototaxis<X>>;
    // Wait may also hand back to Self Assemble (the linear-morphology repair) and to Aggregate
    // (a seed nobody joined that sees red), wait.hpp.
    using wait_transitions =
        hsm::transitions<LeadResponsivePhototaxis<X>, FollowerResponsivePhototaxis<X>, SelfAssemble<X>, Aggregate<X>>;
    using nodes = hsm::type_list<
        hsm::composite<LeadSbot<X>, hsm::leaf<LeadResponsivePhototaxis<X>>, hsm::leaf<LeadAntiPhototaxis<X>>,
                       hsm::leaf<LeadRotate<X>>, hsm::leaf<ConnectedPhototaxis<X, LeadRole>>>,
        hsm::composite<FollowerSbot<X>, hsm::leaf<FollowerResponsivePhototaxis<X>>, hsm::leaf<FollowerAntiPhototaxis<X>>,
                       hsm::leaf<FollowerRotate<X>>, hsm::leaf<ConnectedPhototaxis<X, FollowerRole>>>>;
    template <class Control>
    static void leave_wait(ControlContext& c, Control& ctl) {
        if (c.memory.seeded) {
            ctl.template transit<LeadResponsivePhototaxis<X>>();
        } else {
            ctl.template transit<FollowerResponsivePhototaxis<X>>();
        }
    }
};

// A strategy built on Figure 2: its own starting state, and what follows Wait.
template <class Self, template <class> class Start, template <class> class AfterWait>
struct SelfAssemblyStrategy : AfterWait<Self> {
    using nodes = hsm::concat_t<self_assembly_nodes<Self>, typename AfterWait<Self>::nodes, hsm::type_list<hsm::leaf<SafeStop>>>;
    using start = Start<Self>;
};

template <class X>
using strategy_machine = hsm::Machine<ControlContext, typename detail::tree_of<typename X::nodes>::type,
                                      typename X::start, SafeStop, hsm::history>;

namespace strategies {

struct Independent {
    static constexpr const char* name = "independent";
    static constexpr const char* title = "independent execution only";
    using nodes = hsm::type_list<hsm::leaf<IndependentPhototaxis<Independent>>, hsm::leaf<AvoidObstacle<Independent>>,
                                 hsm::leaf<SafeStop>>;
    using start = IndependentPhototaxis<Independent>;
};

struct Basic : SelfAssemblyStrategy<Basic, IndependentPhototaxis, ConnectedPhototaxisAfterWait> {
    static constexpr const char* name = "basic";
    static constexpr const char* title = "basic self-assembly response";
};

struct Preemptive : SelfAssemblyStrategy<Preemptive, Aggregate, ConnectedPhototaxisAfterWait> {
    static constexpr const char* name = "preemptive";
    static constexpr const char* title = "preemptive self-assembly";
};

struct Coordination : SelfAssemblyStrategy<Coordination, IndependentPhototaxis, CoordinationAfterWait> {
    static constexpr const char* name = "coordination";
    static constexpr const char* title = "connected coordination";
};

}  // namespace strategies

// Call f.template operator()<Strategy>() for the strategy named `name` ("independent",
// "basic", "preemptive", "coordination"); returns false, calling nothing, if it is unknown.
template <class F>
bool with_strategy(const char* name, F&& f) {
    auto is = [name](const char* candidate) {
        const char* a = name;
        const char* b = candidate;
        while (*a != '\0' && *a == *b) {
            ++a;
            ++b;
        }
        return *a == '\0' && *b == '\0';
    };
    if (name == nullptr) return false;
    if (is(strategies::Independent::name)) return f.template operator()<strategies::Independent>(), true;
    if (is(strategies::Basic::name)) return f.template operator()<strategies::Basic>(), true;
    if (is(strategies::Preemptive::name)) return f.template operator()<strategies::Preemptive>(), true;
    if (is(strategies::Coordination::name)) return f.template operator()<strategies::Coordination>(), true;
    return false;
}

}  // namespace swarmbot
