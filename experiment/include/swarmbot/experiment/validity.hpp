// SPDX-License-Identifier: MIT
#pragma once
// Whether a trial's record can be trusted as the trial it describes, and why not: what a run over
// CAN can get wrong that an in-process run cannot. A record is valid when no reason is set; the
// reasons are a bit mask (TrialRecord::invalid), written to JSON as a list of their names.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace swarmbot::experiment {

enum class Invalidity : std::uint8_t {
    late_host_ticks = 0,  // a controller answered another tick than the one its robot was served
    duplicate_senders,    // a second sender of a robot's host messages, or a second board for a device
    frames_dropped,       // a receive queue overflowed (the kernel dropped frames)
    invalid_frames,       // frames failing their CRC or the protocol table
    forged_frames,        // frames failing their authentication code
    safe_stops,           // a controller went to its safe stop during the trial
    host_restarted,       // a robot's firmware restarted during the trial (its controller's memory lost)
};
inline constexpr std::size_t invalidity_count = 7;

inline constexpr std::array<std::string_view, invalidity_count> invalidity_names{
    "late_host_ticks", "duplicate_senders", "frames_dropped", "invalid_frames", "forged_frames", "safe_stops", "host_restarted"};

constexpr std::uint32_t invalidity_bit(Invalidity r) { return 1u << static_cast<unsigned>(r); }

constexpr std::string_view invalidity_name(Invalidity r) { return invalidity_names[static_cast<std::size_t>(r)]; }

inline std::optional<Invalidity> parse_invalidity(std::string_view name) {
    for (std::size_t i = 0; i < invalidity_count; ++i)
        if (invalidity_names[i] == name) return static_cast<Invalidity>(i);
    return std::nullopt;
}

}  // namespace swarmbot::experiment
