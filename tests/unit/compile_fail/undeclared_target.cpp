// SPDX-License-Identifier: MIT
// Must NOT compile: a transition to a state that is not part of the machine.
#include "swarmbot/hsm/machine.hpp"

namespace hsm = swarmbot::hsm;
struct Ctx {};
struct Outside {
    static constexpr const char* name = "Outside";
};
struct A {
    static constexpr const char* name = "A";
    using transitions = hsm::transitions<Outside>;
    template <class C>
    void update(Ctx&, C& ctl) { ctl.template transit<Outside>(); }
};
int main() {
    Ctx c;
    hsm::Machine<Ctx, hsm::tree<hsm::leaf<A>>, A> m;
    m.start(c);
    m.update(c);
}
