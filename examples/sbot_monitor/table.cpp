// SPDX-License-Identifier: MIT
#include "table.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

namespace sbot_monitor {

namespace {

using swarmbot::Device;

std::string text(std::string_view s) { return std::string(s); }

std::string host_column(const BusWatch& r) {
    if (r.host.host_status_count() == 0) return "unseen";
    return text(sc::value_name(sc::host_state_values, static_cast<std::int64_t>(r.host.host_state())));
}

std::string state_column(const BusWatch& r) {
    if (r.host.host_status_count() == 0) return "-";
    const std::uint8_t v = r.host.last_message().report.active_state;
    const std::string_view name = sc::value_name(sc::active_state_values, v);
    return name.empty() ? "state " + std::to_string(v) : text(name);
}

std::string strategy_column(const BusWatch& r) {
    const sc::HostReport& rep = r.host.last_message().report;
    if (r.host.host_status_count() == 0 || rep.active_state == sc::active_state_none) return "-";
    return text(sc::value_name(sc::strategy_values, rep.strategy));
}

// The commanded LED ring, group 0 first: r, g, b, or - for off.
std::string leds_column(const BusWatch& r) {
    if (r.host.host_status_count() == 0) return "-";
    std::string s;
    for (const swarmbot::Colour c : r.host.commands().leds) s += "-rgb"[static_cast<std::size_t>(c) & 3u];
    return s;
}

// The boards' health as the host's HAL would see it, and what the host reports it saw.
std::string health_column(const BusWatch& r) {
    std::string s;
    if (r.boards.accepted() == 0) {
        s = "no boards";
    } else {
        const swarmbot::HalStatus h = r.boards.health();
        s = h.ok() ? "ok" : std::string(swarmbot::hal_error_name(h.error)) + " " + swarmbot::device_name(h.device);
    }
    const std::uint8_t seen = r.host.host_status_count() ? r.host.last_message().flags : 0;
    std::string saw;
    for (std::size_t b = 0; b < sc::host_flag_count; ++b) {
        if (!(seen & (1u << b))) continue;
        std::string_view name = sc::host_flag_signal_names[b];
        if (name.substr(0, 4) == "Seen") name.remove_prefix(4);
        saw += saw.empty() ? "" : ",";
        saw += name;
    }
    if (!saw.empty()) {
        s += "; host saw ";
        s += saw;
    }
    if (r.error_frames) {
        s += "; error frames ";
        s += std::to_string(r.error_frames);
    }
    return s;
}

// Devices never seen or whose latest tick is at least the stale limit old.
std::string stale_column(const BusWatch& r) {
    std::string s;
    std::size_t n = 0;
    for (std::size_t d = 0; d < swarmbot::device_count; ++d) {
        const auto dev = static_cast<Device>(d);
        if (r.boards.seen(dev) && r.boards.age_ticks(dev) < r.boards.config().stale_limit_ticks) continue;
        s += n++ ? "," : "";
        s += swarmbot::device_name(dev);
    }
    if (n == swarmbot::device_count) return "all";
    return n == 0 ? "-" : s;
}

// Malformed frames of both ranges, with the kinds seen.
std::string malformed_column(const BusWatch& r) {
    std::array<std::uint32_t, sc::malformed_kind_count> k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = r.boards.malformed().count[i] + r.host.malformed().count[i];
    std::uint32_t total = 0;
    std::string kinds;
    for (std::size_t i = 0; i < k.size(); ++i) {
        if (k[i] == 0) continue;
        total += k[i];
        kinds += kinds.empty() ? "" : ", ";
        kinds += sc::malformed_name(static_cast<sc::Malformed>(i));
        kinds += ' ';
        kinds += std::to_string(k[i]);
    }
    return total == 0 ? "0" : std::to_string(total) + " (" + kinds + ")";
}

std::string load_column(const BusWatch& r) {
    char b[48];
    std::snprintf(b, sizeof b, "%.2f-%.2f%%", 100.0 * r.load_nominal, 100.0 * r.load_worst);
    return b;
}

}  // namespace

std::string table(std::span<const BusWatch> robots) {
    std::vector<std::vector<std::string>> rows = {
        {"robot", "bus", "host", "tick", "state", "strategy", "leds", "health", "stale", "malformed", "load"}};
    for (std::size_t k = 0; k < robots.size(); ++k) {
        const BusWatch& r = robots[k];
        rows.push_back({std::to_string(k), r.interface + (r.down ? " (down)" : ""), host_column(r),
                        r.host.host_status_count() ? std::to_string(r.host.host_tick()) : "-", state_column(r), strategy_column(r),
                        leds_column(r), health_column(r), stale_column(r), malformed_column(r), load_column(r)});
    }
    std::vector<std::size_t> width(rows[0].size(), 0);
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    std::string out;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        for (std::size_t c = 0; c < rows[i].size(); ++c) {
            out += c ? " | " : "";
            out += rows[i][c];
            if (c + 1 < rows[i].size()) out.append(width[c] - rows[i][c].size(), ' ');
        }
        out += '\n';
        if (i == 0) {
            for (std::size_t c = 0; c < width.size(); ++c) {
                out += c ? "-+-" : "";
                out.append(width[c], '-');
            }
            out += '\n';
        }
    }
    return out;
}

}  // namespace sbot_monitor
