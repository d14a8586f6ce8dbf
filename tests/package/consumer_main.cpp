// A consumer of swarmbot, built by the package tests with -fno-exceptions -fno-rtti -Werror:
// it uses the core through the public headers only and checks a few results.
#include <swarmbot/hal.hpp>
#include <swarmbot/random.hpp>

#include <cstdio>

namespace {
class ConsumerHal {
public:
    swarmbot::HalStatus configure() { return {}; }
    swarmbot::HalStatus activate() { return {}; }
    swarmbot::HalStatus deactivate() { return {}; }
    swarmbot::HalStatus read(swarmbot::SensorSnapshot& s) { s = {}; return {}; }
    swarmbot::HalStatus write(const swarmbot::ActuatorCommands& c) { last_ = c; return {}; }
    swarmbot::HalStatus status() const { return {}; }

private:
    swarmbot::ActuatorCommands last_{};
};
static_assert(swarmbot::SBotHAL<ConsumerHal>);
}  // namespace

int main() {
    ConsumerHal hal;
    swarmbot::SensorSnapshot snapshot;
    snapshot.proximity[0] = 1;
    if (!hal.configure().ok() || !hal.activate().ok() || !hal.read(snapshot).ok()) return 1;
    if (snapshot.proximity[0] != 0) return 1;  // read() replaced the snapshot
    swarmbot::Random a(7), b(7);
    for (int i = 0; i < 100; ++i) {
        if (a.next_u32() != b.next_u32()) return 1;
    }
    std::printf("swarmbot consumer ok (pointer size %u)\n", static_cast<unsigned>(sizeof(void*)));
    return 0;
}
