// SPDX-License-Identifier: MIT
#pragma once
// Connected coordination, lead s-bot extension (Figure 9): the s-bot that seeded the assembly
// decides whether the swarm-bot meets a hill appropriately, and instructs the followers with
// its LEDs to advance (red), retreat (green), rotate (red and green) or go (blue).

#include "swarmbot/coordination/lead_anti_phototaxis.hpp"
#include "swarmbot/coordination/lead_responsive_phototaxis.hpp"
#include "swarmbot/coordination/lead_rotate.hpp"
