// SPDX-License-Identifier: MIT
#pragma once
// Connected coordination, follower s-bot extension (Figure 9): every s-bot that did not seed
// follows the instructions shown by the LEDs of the s-bot it grips (nearer the lead in a linear
// swarm-bot) and repeats them with its own LEDs, so they travel down the chain. A follower that
// meets the hill first starts the retreat itself, which travels up the chain.
//
// Which LEDs belong to the gripped s-bot: blobs nearer than Parameters::gripped_led_range and
// within Parameters::gripped_led_sector of the gripper (Percepts' `gripped_*` fields); those on
// the left of the gripper axis are "front left", on the right "front right".

#include "swarmbot/coordination/follower_anti_phototaxis.hpp"
#include "swarmbot/coordination/follower_responsive_phototaxis.hpp"
#include "swarmbot/coordination/follower_rotate.hpp"
