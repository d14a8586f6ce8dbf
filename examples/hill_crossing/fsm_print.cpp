// SPDX-License-Identifier: MIT
#include "fsm_print.hpp"

#include "swarmbot/hsm/diagram.hpp"
#include "swarmbot/strategies.hpp"

namespace swarmbot::hill_crossing {

std::string fsm_diagram(Family family, ex::StrategyId strategy, FsmFormat format) {
    std::string out;
    auto sink = [&out](const char* s) { out += s; };
    with_strategy(family, ex::strategy_name(strategy), [&]<class S>() {
        using M = strategy_machine<S>;
        if (format == FsmFormat::dot) {
            hsm::write_dot<M>(sink, S::title);
        } else {
            hsm::write_mermaid<M>(sink, S::title);
        }
    });
    return out;
}

}  // namespace swarmbot::hill_crossing
