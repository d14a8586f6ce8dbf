// SPDX-License-Identifier: MIT
#pragma once
// The states of connected coordination's lead and follower extensions (Figure 9), declared
// ahead so that each state's transitions can name the others.

namespace swarmbot {

template <class X> struct LeadResponsivePhototaxis;
template <class X> struct LeadAntiPhototaxis;
template <class X> struct LeadRotate;
template <class X> struct FollowerResponsivePhototaxis;
template <class X> struct FollowerAntiPhototaxis;
template <class X> struct FollowerRotate;

// The composites that group each extension's states (drawn as "Lead s-bot", "Follower s-bot").
template <class X>
struct LeadSbot {
    static constexpr const char* name = "Lead s-bot";
};
template <class X>
struct FollowerSbot {
    static constexpr const char* name = "Follower s-bot";
};

}  // namespace swarmbot
