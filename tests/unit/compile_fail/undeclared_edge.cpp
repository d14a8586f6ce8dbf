// SPDX-License-Identifier: MIT
// Must NOT compile: a transition the source state did not declare (the diagram would lie).
#include "swarmbot/hsm/machine.hpp"

namespace hsm = swarmbot::hsm;
struct Ctx {};
struct B {
    static constexpr const char* name = "B";
};
struct A {
    static constexpr const char* name = "A";
    template <class C>
    void update(Ctx&, C& ctl) { ctl.template transit<B>(); }
};
int main() {
    Ctx c;
    hsm::Machine<Ctx, hsm::tree<hsm::leaf<A>, hsm::leaf<B>>, A> m;
    m.start(c);
    m.update(c);
}
