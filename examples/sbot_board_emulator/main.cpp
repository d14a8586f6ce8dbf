// SPDX-License-Identifier: MIT
// sbot_board_emulator: the boards of N s-bots, one CAN interface each, served from one mock
// world built exactly as hill_crossing builds a trial's world (experiment::world_params). Each
// tick, robot by robot in index order: the robot's MockHAL reading (at the boards' resolution,
// see swarmbot/signal_resolution.hpp) goes out as the boards' frames; its commands come back and
// go to its MockHAL. Then the world steps and the experiment's TrialTracker observes it, the
// same bookkeeping run_trial uses; the program ends when the trial ends.
//
// --lockstep: a robot is served only when its commands for the tick arrived (HOST_STATUS with
// that tick), so robot k's camera sees the LEDs robots 0..k-1 commanded this tick, as in
// run_trial where controllers tick in index order: the run is hill_crossing's, bit for bit.
// Before the first tick it waits until every robot's firmware has announced itself.
// Otherwise: a 10 Hz monotonic clock; each tick applies the last commands received.
// Lost frames heal: a robot whose host says it has no whole tick (or that goes quiet) is sent the
// tick again (robot_link.hpp). The record says whether the run is still the in-process one
// ("valid", validity.hpp): a second host or board, answers for other ticks, drops, invalid or
// forged frames, safe stops and restarted firmware make it invalid, and the exit status 3 unless
// --allow-invalid.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "atomic_output.hpp"
#include "options.hpp"
#include "robot_link.hpp"
#include "swarmbot/experiment/json_record.hpp"
#include "swarmbot/experiment/trial.hpp"
#include "swarmbot/hal/mock/mock.hpp"
#include "swarmbot/hal/socketcan/control_loop.hpp"

namespace {

using namespace swarmbot;
using board_emulator::monotonic_ms;
using board_emulator::RobotLink;
namespace ex = swarmbot::experiment;

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

int can_failure(const RobotLink& link, const char* what, const socketcan::CanError& e) {
    std::fprintf(stderr, "sbot_board_emulator: %s on %s: %s (%s)\n", what, link.name().c_str(), socketcan::can_error_name(e.kind),
                 e.sys_errno != 0 ? std::strerror(e.sys_errno) : "no system error");
    return 1;
}


bool write_json(const std::string& path, const ex::TrialRecord& rec, const board_emulator::Options& o, std::uint64_t late,
                const ex::record_json& bus) {
    ex::record_json r = ex::trial_record_to_json(rec);
    // Not visible on the bus: which controller the firmware runs (unless --strategy says) and
    // the controllers' own counts.
    if (!o.strategy) r["strategy"] = nullptr;
    r["retreat_cycles"] = nullptr;
    ex::record_json interfaces = ex::record_json::array();
    for (const auto& i : o.interfaces) interfaces.push_back(i);
    const ex::record_json doc = {{"trials", ex::record_json::array({r})},
                                 {"emulator", {{"program", "sbot_board_emulator"},
                                               {"interfaces", interfaces},
                                               {"lockstep", o.lockstep},
                                               {"late_host_ticks", late},
                                               {"bus", bus}}}};
    // Whole or not at all, through a fresh temporary never followed through a link (a full
    // disk, a second emulator on the same path or a special file leaves the old record).
    if (auto e = swarmbot::programs::write_file_atomically(path, doc.dump(2) + "\n")) {
        std::fprintf(stderr, "sbot_board_emulator: --json: %s\n", e->c_str());
        return false;
    }
    return true;
}

// Why a robot's answer for a tick never came: from what its host last said.
std::string diagnose(const RobotLink& link, std::uint16_t tick, int timeout_ms) {
    const board_emulator::HostWatch& w = link.watch();
    const long quiet = monotonic_ms() - w.last_heard_ms();
    const std::uint8_t f = static_cast<std::uint8_t>(w.new_flags() | w.last_flags());
    std::string why;
    if (!w.heard() || quiet >= timeout_ms) {
        why = "its firmware is silent (nothing heard for " + std::to_string(w.heard() ? quiet : timeout_ms) + " ms)";
    } else if (w.last_state() == socketcan::HostState::inactive) {
        why = "its firmware never received a first tick whole (it is still announcing itself)";
    } else if (w.last_state() == socketcan::HostState::waiting || w.last_state() == socketcan::HostState::stalled) {
        why = "its firmware never received the tick whole (it is waiting after tick " + std::to_string(w.last_tick()) + ")";
    } else if (socketcan::answers_tick(w.last_state()) && w.last_tick() == tick) {
        why = "its answer never arrived whole here (" + std::to_string(w.counts().incomplete) + " incomplete, " +
              std::to_string(link.decoder().rejected()[socketcan::HostReject::forged]) + " failing authentication)";
    } else {
        why = "its firmware answers other ticks (last tick " + std::to_string(w.last_tick()) + ")";
    }
    why += "; tick sent again " + std::to_string(link.resends_this_tick()) + " times";
    if ((f & socketcan::host_flag_rx_overflow) != 0 || link.rx_dropped() > 0)
        why += "; frames dropped (by the firmware's socket: " + std::string((f & socketcan::host_flag_rx_overflow) ? "yes" : "no") +
               ", here: " + std::to_string(link.rx_dropped()) + ")";
    if ((f & socketcan::host_flag_forged) != 0) why += "; the firmware rejects the boards' authentication codes (another key?)";
    return why;
}

// What made the run other than the in-process one, robot by robot, and the counts behind it.
std::uint32_t invalidity(const RobotLink& link) {
    using ex::Invalidity;
    using namespace socketcan;
    const board_emulator::HostCounts& c = link.watch().counts();
    const std::uint8_t f = link.watch().new_flags();
    std::uint32_t bits = 0;
    auto set = [&](bool on, Invalidity r) { bits |= on ? ex::invalidity_bit(r) : 0u; };
    set(c.late > 0, Invalidity::late_host_ticks);
    // A host repeats an answer only when its tick was sent again, whole: more repeats than
    // re-sent ticks come from another sender (a second host, or a board tick replayed to it); and
    // a board restart the host saw during the run was not this emulator's.
    set(c.foreign_board_frames > 0 || c.conflicting > 0 || c.repeated > link.resends() ||
            link.decoder().rejected()[HostReject::conflicting] > 0 ||
            (f & (host_flag_foreign_host | host_flag_board_conflict | host_flag_board_restart)) != 0,
        Invalidity::duplicate_senders);
    set(link.rx_dropped() > 0 || (f & host_flag_rx_overflow) != 0, Invalidity::frames_dropped);
    set(link.decoder().malformed().total() > 0 || (f & host_flag_invalid_frames) != 0, Invalidity::invalid_frames);
    set(link.decoder().rejected()[HostReject::forged] > 0 || (f & host_flag_forged) != 0, Invalidity::forged_frames);
    set(c.safe_stops > 0, Invalidity::safe_stops);
    set(c.restarts > 0, Invalidity::host_restarted);
    return bits;
}

ex::record_json bus_counts(const RobotLink& link) {
    const board_emulator::HostCounts& c = link.watch().counts();
    ex::record_json flags = ex::record_json::array();
    const char* names[] = {"foreign_host", "board_conflict", "invalid_frames", "rx_overflow", "forged", "board_restart"};
    for (std::size_t b = 0; b < socketcan::host_flag_count; ++b)
        if (link.watch().new_flags() & (1u << b)) flags.push_back(names[b]);
    return {{"interface", link.name()},
            {"answers", c.answers},
            {"ticks_resent", link.resends()},
            {"late_answers", c.late},
            {"repeated_answers", c.repeated},
            {"conflicting_answers", c.conflicting},
            {"incomplete_answers", c.incomplete},
            {"waiting_messages", c.waiting},
            {"safe_stop_answers", c.safe_stops},
            {"host_restarts", c.restarts},
            {"foreign_board_frames", c.foreign_board_frames},
            {"malformed_host_frames", link.decoder().malformed().total()},
            {"conflicting_host_frames", link.decoder().rejected()[socketcan::HostReject::conflicting]},
            {"forged_host_messages", link.decoder().rejected()[socketcan::HostReject::forged]},
            {"rx_dropped", link.rx_dropped()},
            {"host_reported", flags}};
}

// Lockstep start: every firmware announces itself (HOST_STATUS, any state) until it gets a first tick.
int await_hosts(std::vector<std::unique_ptr<RobotLink>>& links, int timeout_ms) {
    for (std::size_t i = 0; i < links.size() && !stop_requested; ++i) {
        const auto w = links[i]->await_host(monotonic_ms() + timeout_ms);
        if (w == RobotLink::Wait::failed) return can_failure(*links[i], "receive failed", links[i]->error());
        if (w == RobotLink::Wait::timeout) {
            std::fprintf(stderr, "sbot_board_emulator: no host answered on %s within %d ms (robot %zu's firmware not running?)\n",
                         links[i]->name().c_str(), timeout_ms, i);
            return 1;
        }
    }
    return 0;
}

// One tick of every robot: its boards' frames out, its commands in (lockstep: its answer to this
// tick, the tick sent again as it asks). Returns an exit status when the run must end, else -1.
int serve_tick(mock::World& world, std::vector<std::unique_ptr<RobotLink>>& links, const board_emulator::Options& o, timespec& next) {
    const auto tick = static_cast<std::uint16_t>(world.tick() & 0xFFFF);
    SensorSnapshot snapshot{};
    for (std::size_t i = 0; i < links.size(); ++i) {
        RobotLink& link = *links[i];
        world.hal(i).read(snapshot);
        if (const socketcan::CanError e = link.send_tick(snapshot, tick, world.tick() == 0); !e.ok()) return can_failure(link, "send failed", e);
        if (!o.lockstep) continue;
        const auto w = link.await_answer(monotonic_ms() + o.lockstep_timeout_ms);
        if (w == RobotLink::Wait::failed) return can_failure(link, "receive failed", link.error());
        if (w == RobotLink::Wait::timeout) {
            if (stop_requested) return -1;
            std::fprintf(stderr, "sbot_board_emulator: robot %zu (%s) sent no commands for tick %llu within %d ms: %s\n", i, link.name().c_str(),
                         static_cast<unsigned long long>(world.tick()), o.lockstep_timeout_ms, diagnose(link, tick, o.lockstep_timeout_ms).c_str());
            return 1;
        }
        world.hal(i).write(link.commands());
    }
    if (!o.lockstep && !stop_requested) {
        socketcan::sleep_until_next_period(next, swarmbot::control_period_ns, stop_requested);
        for (std::size_t i = 0; i < links.size(); ++i) {
            if (links[i]->drain() == RobotLink::Wait::failed) return can_failure(*links[i], "receive failed", links[i]->error());
            world.hal(i).write(links[i]->commands());  // the last commands received (safe until the first)
        }
    }
    return -1;
}

int run(const board_emulator::Options& o) {
    const ex::TrialSpec spec{o.strategy.value_or(ex::StrategyId::basic), o.scenario, o.seed};
    auto created = mock::World::create(ex::world_params(o.scenario, o.seed));
    if (!created.ok()) {  // validated before: only a mock that changed its mind gets here
        std::fprintf(stderr, "sbot_board_emulator: scenario rejected by the mock: %s\n", created.error().parameter);
        return 2;
    }
    mock::World& world = created.world();
    const std::size_t n = world.robot_count();
    std::vector<std::unique_ptr<RobotLink>> links;
    for (std::size_t i = 0; i < n; ++i) {
        links.push_back(std::make_unique<RobotLink>(o.interfaces[i], o.keys.empty() ? nullptr : &o.keys[i]));
        if (const socketcan::CanError e = links.back()->open(); !e.ok()) return can_failure(*links.back(), "cannot open CAN interface", e);
        world.hal(i).set_resolution(mock::MockHAL::Resolution::boards);  // as run_trial's robots
        world.hal(i).configure();
        world.hal(i).activate();
    }
    std::string names;
    for (std::size_t i = 0; i < n; ++i) names += (i ? "," : "") + o.interfaces[i];
    std::fprintf(stderr, "sbot_board_emulator: %zu robot(s) on %s, hill %g deg at %g deg, seed %llu, time limit %g s%s%s\n", n,
                 names.c_str(), o.scenario.hill_slope_deg, o.scenario.hill_angle_deg, static_cast<unsigned long long>(o.seed),
                 o.scenario.time_limit_s, o.lockstep ? " (lockstep)" : "", o.keys.empty() ? "" : ", authenticated");
    if (o.lockstep)
        if (const int rc = await_hosts(links, o.lockstep_timeout_ms); rc != 0) return rc;

    ex::TrialTracker tracker(spec);
    timespec next{};
    ::clock_gettime(CLOCK_MONOTONIC, &next);
    const long started_ms = monotonic_ms();
    while (!tracker.done() && !stop_requested) {
        if (const int rc = serve_tick(world, links, o, next); rc >= 0) return rc;
        if (stop_requested) break;
        world.step();
        tracker.observe(world);
    }
    if (stop_requested && !tracker.done()) {
        std::fprintf(stderr, "sbot_board_emulator: stopped by a signal at tick %llu, before the trial ended\n",
                     static_cast<unsigned long long>(world.tick()));
        return 1;
    }
    // Copies of the last answers, and whatever else is on the buses, still count.
    for (auto& l : links) {
        l->trial_over();
        if (l->drain(100) == RobotLink::Wait::failed) return can_failure(*l, "receive failed", l->error());
    }
    ex::TrialRecord rec = tracker.finish(world);
    std::uint64_t late = 0;
    ex::record_json bus = ex::record_json::array();
    for (const auto& l : links) {
        rec.invalid |= invalidity(*l);
        late += l->watch().counts().late;
        bus.push_back(bus_counts(*l));
    }
    rec.valid = rec.invalid == 0;
    std::string reasons;
    for (std::size_t b = 0; b < ex::invalidity_count; ++b)
        if (rec.invalid & (1u << b)) reasons += std::string(reasons.empty() ? "" : ", ") + std::string(ex::invalidity_names[b]);
    const double wall_s = static_cast<double>(monotonic_ms() - started_ms) / 1000.0;
    std::fprintf(stderr, "sbot_board_emulator: trial ended after %llu ticks (%.1f s simulated, %.1f s wall): %s%s, hash %s%s%s\n",
                 static_cast<unsigned long long>(rec.ticks), swarmbot::seconds_of(rec.ticks), wall_s,
                 rec.success ? "success" : "failure ", rec.success ? "" : ex::failure_name(rec.failure), ex::hash_hex(rec.trajectory_hash).c_str(),
                 rec.valid ? "" : "; INVALID: ", reasons.c_str());
    if (o.json && !write_json(*o.json, rec, o, late, bus)) {
        std::fprintf(stderr, "sbot_board_emulator: cannot write %s\n", o.json->c_str());
        return 1;
    }
    return rec.valid || o.allow_invalid ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
    const board_emulator::ParseResult p = board_emulator::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("sbot_board_emulator", p)) return *status;
    swarmbot::socketcan::on_stop_signals(on_signal);
    return run(*p.options);
}
