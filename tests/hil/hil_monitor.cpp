// SPDX-License-Identifier: MIT
// HIL 5, observability (in hil_emulator's boot, vcan0..vcan2): three sbot_firmware --lockstep
// processes (connected coordination) and the board emulator run while candump -L records the
// three buses and sbot_monitor watches them.
//   - canmatrix decodes every HOST_STATUS of the log with sbot.dbc (tests/hil/host_status_log.py):
//     each one the host sent while running carries the strategy the firmware runs and the active
//     state, by its full path, that the firmware logged for that HostTick; the first of each bus,
//     sent before the controller started, says "none";
//   - sbot_monitor's table during the run names each robot, its strategy, a state its firmware
//     was in, healthy boards and a bus load; after the emulator is killed, the state each firmware
//     stopped in, its host stalled and every device stale.
// Paths come from the environment: SWARMBOT_FIRMWARE, SWARMBOT_EMULATOR, SWARMBOT_MONITOR,
// SWARMBOT_HOST_STATUS_LOG (the script), SWARMBOT_DBC.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "hil_process.hpp"

namespace {

using hil::env;
using hil::now_ms;
using hil::slurp;
using hil::spawn;
using hil::temp_path;
using hil::wait_exit;

constexpr std::size_t robots = 3;

std::vector<std::string> split(const std::string& text, const std::string& sep) {
    std::vector<std::string> out;
    for (std::size_t start = 0;;) {
        const std::size_t at = text.find(sep, start);
        out.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) return out;
        start = at + sep.size();
    }
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

// The firmware's log of state changes: "state PATH (HostTick T)" lines, in order.
struct Logged {
    unsigned host_tick;
    std::string path;
};
std::vector<Logged> logged_states(const std::string& log) {
    std::vector<Logged> out;
    for (const std::string& l : lines(log)) {
        const std::size_t at = l.find(": state "), tick = l.rfind(" (HostTick ");
        if (at == std::string::npos || tick == std::string::npos || tick < at) continue;
        out.push_back({static_cast<unsigned>(std::stoul(l.substr(tick + 11))), l.substr(at + 8, tick - at - 8)});
    }
    return out;
}

// The state the firmware logged as current at HostTick t: the last change at or before it.
std::string logged_at(const std::vector<Logged>& log, unsigned t) {
    std::string s;
    for (const Logged& e : log)
        if (e.host_tick <= t) s = e.path;
    return s;
}

// HOST_STATUS frames of a candump -L log, decoded by canmatrix.
struct Decoded {
    std::string interface;
    unsigned tick;
    std::string host_state, active_state, strategy;
};
std::vector<Decoded> decode_host_status(const std::string& candump) {
    const std::string out = temp_path("hoststatus");
    const std::string cmd = "/usr/bin/python3 " + env("SWARMBOT_HOST_STATUS_LOG") + " --dbc " + env("SWARMBOT_DBC") + " --candump " + candump + " > " + out;
    INFO(cmd);
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::vector<Decoded> frames;
    for (const std::string& l : lines(slurp(out))) {
        const auto f = split(l, "\t");
        REQUIRE(f.size() == 5);
        frames.push_back({f[0], static_cast<unsigned>(std::stoul(f[1])), f[2], f[3], f[4]});
    }
    unlink(out.c_str());
    return frames;
}

// sbot_monitor --duration SECONDS on the three buses: its table's rows, cells trimmed.
std::vector<std::vector<std::string>> monitor(const std::string& seconds) {
    const std::string out = temp_path("monitor");
    REQUIRE(wait_exit(spawn({env("SWARMBOT_MONITOR"), "--can", "vcan0,vcan1,vcan2", "--duration", seconds}, out), 30000) == 0);
    const std::string text = slurp(out);
    unlink(out.c_str());
    INFO("sbot_monitor:\n" << text);
    const auto ls = lines(text);
    REQUIRE(ls.size() == 3 + robots);  // title, header, rule, one row per robot
    std::vector<std::vector<std::string>> rows;
    for (std::size_t k = 0; k < robots; ++k) {
        auto cells = split(ls[3 + k], " | ");
        for (auto& c : cells) c.erase(c.find_last_not_of(' ') + 1);
        REQUIRE(cells.size() == 11);
        rows.push_back(cells);
    }
    WARN("sbot_monitor --duration " << seconds << ":\n" << text);
    return rows;
}

// Waits (at most ms) until `ready`; returns its last answer.
template <class F>
bool wait_until(F ready, long ms) {
    const long deadline = now_ms() + ms;
    while (!ready() && now_ms() < deadline) usleep(100000);
    return ready();
}

// Robot k's HOST_STATUS frames against its firmware's log: the first says "none" (activation,
// before the machine starts); every one that answers or pauses a tick carries the state the
// firmware logged for its HostTick; every one with a state, the strategy. Adds the states seen.
void check_bus(std::size_t k, const std::vector<Decoded>& frames, const std::vector<Logged>& log, std::set<std::string>& seen) {
    const std::string bus = "vcan" + std::to_string(k);
    std::vector<const Decoded*> mine;
    for (const Decoded& d : frames)
        if (d.interface == bus) mine.push_back(&d);
    REQUIRE(!mine.empty());
    CHECK(mine.front()->host_state == "inactive");
    CHECK(mine.front()->active_state == "none");
    std::size_t compared = 0, wrong = 0;
    std::string first_wrong;
    for (const Decoded* d : mine) {
        if (d->active_state != "none" && d->strategy != "coordination") ++wrong;
        if (d->host_state == "inactive") continue;  // announcing or stopping: not about a tick
        ++compared;
        seen.insert(d->active_state);
        const std::string expected = logged_at(log, d->tick);
        if (d->active_state != expected && ++wrong == 1)
            first_wrong = "HostTick " + std::to_string(d->tick) + " " + d->host_state + ": HOST_STATUS says '" + d->active_state + "' (" +
                          d->strategy + "), the firmware logged '" + expected + "'";
    }
    INFO(bus << ": " << compared << " frames compared; " << first_wrong);
    CHECK(compared >= 20);
    CHECK(wrong == 0);
}

// Robot k's rows of sbot_monitor's tables, during the run (`live`) and after the emulator was
// killed (`after`), against its firmware's log.
void check_rows(std::size_t k, const std::vector<std::string>& live, const std::vector<std::string>& after, const std::vector<Logged>& log) {
    std::set<std::string> paths;
    for (const Logged& e : log) paths.insert(e.path);
    INFO("robot " << k);
    CHECK(live[0] == std::to_string(k));
    CHECK(live[1] == "vcan" + std::to_string(k));
    CHECK((live[2] == "active" || live[2] == "waiting"));
    CHECK(paths.count(live[4]) == 1);  // a state this robot's firmware was in
    CHECK(live[5] == "coordination");
    CHECK(live[7].rfind("ok", 0) == 0);
    CHECK(live[8] == "-");
    CHECK(live[9] == "0");
    CHECK(std::stod(live[10]) > 0.0);
    CHECK(after[2] == "stalled");
    CHECK(after[4] == log.back().path);  // the state it stopped in
    CHECK(after[5] == "coordination");
    CHECK(after[7] == "no boards");
    CHECK(after[8] == "all");
}

}  // namespace

TEST_CASE("HIL 5: HOST_STATUS carries the state and strategy the firmware runs (canmatrix), and sbot_monitor shows them", "[hil][monitor]") {
    const std::string firmware = env("SWARMBOT_FIRMWARE"), emulator = env("SWARMBOT_EMULATOR");
    const std::string dump_log = temp_path("candump5"), emu_log = temp_path("emulator5");
    const pid_t dump = spawn({"sh", "-c", "exec candump -L vcan0 vcan1 vcan2 > " + dump_log});
    usleep(300000);  // candump binds before the traffic starts
    std::vector<std::string> fw_logs;
    std::vector<pid_t> fw;
    for (std::size_t k = 0; k < robots; ++k) {
        fw_logs.push_back(temp_path("firmware5"));
        fw.push_back(spawn({firmware, "--can", "vcan" + std::to_string(k), "--strategy", "coordination", "--seed", "1", "--robot",
                            std::to_string(k), "--lockstep", "--lockstep-timeout-ms", "200"},
                           fw_logs[k]));
    }
    const pid_t em = spawn({emulator, "--can", "vcan0,vcan1,vcan2", "--lockstep", "--seed", "1", "--hill-slope", "30", "--time-limit", "600",
                            "--lockstep-timeout-ms", "5000"},
                           emu_log);
    // Running: every firmware logged its first state.
    REQUIRE(wait_until(
        [&] {
            for (const auto& l : fw_logs)
                if (logged_states(slurp(l)).empty()) return false;
            return true;
        },
        30000));
    // Time for the trial to reach a state inside Lead s-bot or Follower s-bot (a path of two
    // names; seed 1 assembles at about tick 180), bounded: the checks below hold either way.
    wait_until(
        [&] {
            for (const auto& l : fw_logs)
                for (const Logged& e : logged_states(slurp(l)))
                    if (e.path.find(" / ") != std::string::npos) return true;
            return false;
        },
        20000);

    const auto live = monitor("3");
    REQUIRE(kill(em, SIGKILL) == 0);  // the boards fall silent: each firmware pauses, then stalls
    waitpid(em, nullptr, 0);
    usleep(1500000);
    const auto after = monitor("1.5");
    for (pid_t p : fw) kill(p, SIGTERM);
    for (pid_t p : fw) CHECK(wait_exit(p, 5000) == 0);
    usleep(100000);
    kill(dump, SIGINT);
    CHECK(wait_exit(dump, 5000) >= 0);

    const std::vector<Decoded> frames = decode_host_status(dump_log);
    std::set<std::string> seen;
    for (std::size_t k = 0; k < robots; ++k) {
        const std::vector<Logged> log = logged_states(slurp(fw_logs[k]));
        INFO("vcan" << k << ", firmware log:\n" << slurp(fw_logs[k]));
        REQUIRE(!log.empty());
        check_bus(k, frames, log, seen);
        check_rows(k, live[k], after[k], log);
    }
    std::string all;
    for (const auto& st : seen) all += " '" + st + "'";
    WARN("HIL 5: " << frames.size() << " HOST_STATUS frames decoded by canmatrix; states seen:" << all);
    CHECK(seen.size() >= 2);
    for (const auto& p : fw_logs) unlink(p.c_str());
    for (const auto& p : {dump_log, emu_log}) unlink(p.c_str());
}
