// SPDX-License-Identifier: MIT
#pragma once
// Drives one strategy machine from scripted Percepts, without any HAL: a state is tested by
// what it commands and where it transits for the percepts it is given.

#include "swarmbot/strategies.hpp"

namespace swarmbot::testing {

template <class Strategy>
struct StateHarness {
    using Machine = strategy_machine<Strategy>;
    Percepts percepts{};
    Parameters params{};
    ActuatorCommands command{};
    Random rng{1};
    Memory memory{};
    std::uint64_t tick = 0;
    Machine machine{};

    ControlContext context() { return ControlContext{percepts, params, command, rng, memory, tick}; }

    template <class S>
    void start_in() {
        ControlContext c = context();
        machine.template start<S>(c);
    }
    void start() {
        ControlContext c = context();
        machine.start(c);
    }
    // One control tick with the current percepts; commands start from the neutral command.
    void step() {
        command = ActuatorCommands{};
        ControlContext c = context();
        machine.update(c);
        ++tick;
    }
    void step(int n) {
        for (int i = 0; i < n; ++i) step();
    }
    template <class S>
    bool in() const {
        return machine.template is<S>();
    }
    bool all_leds(Colour c) const {
        for (Colour l : command.leds) {
            if (l != c) return false;
        }
        return true;
    }
};

inline void see(ColourPercept& cp, float bearing, float distance, const Parameters& prm = Parameters{}) {
    cp.seen = true;
    cp.bearing = bearing;
    cp.distance = distance;
    cp.close = distance < prm.close_distance;
}

inline Percepts light_ahead(float bearing = 0.0f) {
    Percepts p;
    p.light_visible = true;
    p.light_bearing = bearing;
    return p;
}

inline void obstacle_at(Percepts& p, std::size_t sensor, float value = 0.5f) {
    p.proximity[sensor] = value;
    p.proximity_over[sensor] = true;
    p.obstacle = true;
    p.obstacle_bearing = proximity_sensor_bearing(sensor);
}

}  // namespace swarmbot::testing
