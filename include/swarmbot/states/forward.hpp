// SPDX-License-Identifier: MIT
#pragma once
// The seed's states are templates over a strategy configuration X (see strategies.hpp), so
// one set of state types serves every strategy: X decides what follows Wait.

namespace swarmbot {

template <class X> struct IndependentPhototaxis;
template <class X> struct AvoidObstacle;
template <class X> struct AntiPhototaxis;
template <class X> struct Aggregate;
template <class X> struct AssemblySeed;
template <class X> struct SelfAssemble;
template <class X> struct Wait;
template <class X, class Role> struct ConnectedPhototaxis;
struct SafeStop;

// Roles for states that appear in more than one place of a machine.
struct BaseRole {};      // Figure 2's Connected Phototaxis (red LEDs)
struct LeadRole {};      // the lead s-bot's extension (Figure 9)
struct FollowerRole {};  // the follower s-bots' extension (Figure 9)

}  // namespace swarmbot
