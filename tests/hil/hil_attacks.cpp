// SPDX-License-Identifier: MIT
// The bus under attack (one user-mode Linux boot, vcan0..vcan2; docs/bus-protection.md): a
// 3-s-bot lockstep trial (3 sbot_firmware with their default 200 ms lockstep timeout, one
// sbot_board_emulator) runs once clean and once under each attack, driven by can_injector on
// robot 0's bus, or by what the test does to the processes (an emulator stall, a firmware killed
// and restarted, a second firmware). For every run the record must be the clean in-process
// trial's (same trajectory_hash, outcome, ticks) or say it is invalid, with the reason the attack
// calls for; never a different outcome reported valid. Each attack also has to show what it is
// there to show (a flood dropped nothing, a stall was healed, a rogue host was detected, with
// authentication a forger changed nothing). The results are printed as a Markdown table (and
// written to SWARMBOT_ATTACK_TABLE when set).
// Paths from the environment: SWARMBOT_FIRMWARE, SWARMBOT_EMULATOR, SWARMBOT_HILL_CROSSING,
// SWARMBOT_INJECTOR; the trial from SWARMBOT_ATTACK_STRATEGY, _SLOPE, _SEED, _TIME_LIMIT.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hil_process.hpp"
#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"

using hil::env;
using hil::now_ms;
using hil::slurp;
using hil::spawn;
using hil::temp_path;
using hil::wait_exit;

namespace {

constexpr std::size_t robots = 3;

enum class Expect { exact_valid, exact_or_invalid, invalid, exact_invalid };

struct Attack {
    std::string name;
    std::vector<std::string> injector;  // can_injector's arguments (mode first); empty: none
    Expect expect;
    std::string reason;                 // for invalid runs: a reason the record must give
    std::function<void(std::vector<pid_t>& firmware, pid_t emulator)> act;  // what the test does meanwhile
    bool auth = false;
    bool allow_invalid = true;          // false: the emulator must exit 3 on the invalid trial
};

struct Result {
    nlohmann::json record;
    nlohmann::json injector;  // its summary line
    std::map<std::string, long> firmware;  // counters summed over the firmware processes
    nlohmann::json bus;       // the emulator's per-robot counters
    int emulator_rc = 0;
    long wall_ms = 0;
};

// The firmware's closing counters ("name N" pairs of its last lines), summed over its logs.
void add_counters(const std::string& log, std::map<std::string, long>& out) {
    const auto at = log.rfind("sbot_firmware: frames accepted");
    if (at == std::string::npos) return;
    const std::string line = log.substr(at, log.find('\n', at) - at);
    const std::string keys[] = {"frames accepted", "malformed", "rejected", "wrong_tick", "repeated", "conflicting", "foreign_host",
                                "unsupported_format", "unknown_id", "wrong_length", "out_of_range", "blob_sequence", "bad_crc",
                                "forged", "lost", "restarts", "dropped by the socket", "answers re-sent", "pauses"};
    for (const std::string& k : keys) {
        const std::regex one("(?:^|[;(, ]) *" + k + " (\\d+)");
        std::smatch m;
        if (std::regex_search(line, m, one)) out[k] += std::stol(m[1]);
    }
}

std::vector<std::string> firmware_args(const std::string& firmware, std::size_t k, const std::string& strategy, const std::string& seed,
                                       const std::vector<std::string>& keys) {
    std::vector<std::string> a = {firmware, "--can", "vcan" + std::to_string(k), "--strategy", strategy, "--seed", seed,
                                  "--robot", std::to_string(k), "--lockstep"};
    if (!keys.empty()) a.insert(a.end(), {"--key-file", keys[k]});
    return a;
}

Result run_attack(const Attack& attack, const std::vector<std::string>& keys) {
    const std::string firmware = env("SWARMBOT_FIRMWARE"), emulator = env("SWARMBOT_EMULATOR"), injector = env("SWARMBOT_INJECTOR");
    const std::string strategy = env("SWARMBOT_ATTACK_STRATEGY"), slope = env("SWARMBOT_ATTACK_SLOPE"), seed = env("SWARMBOT_ATTACK_SEED");
    const std::string limit = env("SWARMBOT_ATTACK_TIME_LIMIT");
    const std::vector<std::string> use_keys = attack.auth ? keys : std::vector<std::string>{};
    std::vector<std::string> logs;
    std::vector<pid_t> fw;
    for (std::size_t k = 0; k < robots; ++k) {
        logs.push_back(temp_path("attack-fw"));
        fw.push_back(spawn(firmware_args(firmware, k, strategy, seed, use_keys), logs.back()));
    }
    const std::string inj_log = temp_path("attack-inj"), emu_log = temp_path("attack-emu"), json = temp_path("attack-json");
    pid_t inj = 0;
    if (!attack.injector.empty()) {
        std::vector<std::string> a = {injector};
        a.insert(a.end(), attack.injector.begin(), attack.injector.end());
        a.insert(a.end(), {"--can", "vcan0"});
        inj = spawn(a, inj_log);
    }
    std::vector<std::string> em = {emulator, "--can", "vcan0,vcan1,vcan2", "--lockstep", "--strategy", strategy, "--hill-slope", slope,
                                   "--seed", seed, "--time-limit", limit, "--json", json};
    if (attack.allow_invalid) em.push_back("--allow-invalid");
    if (attack.auth) {
        em.push_back("--key-files");
        em.push_back(keys[0] + "," + keys[1] + "," + keys[2]);
    }
    Result r;
    const long t0 = now_ms();
    const pid_t emu = spawn(em, emu_log);
    if (attack.act) attack.act(fw, emu);
    r.emulator_rc = wait_exit(emu, 90000);
    r.wall_ms = now_ms() - t0;
    if (inj != 0) {
        kill(inj, SIGTERM);
        CHECK(wait_exit(inj, 5000) == 0);
        const std::string out = slurp(inj_log);
        r.injector = nlohmann::json::parse(out.substr(out.find('{')), nullptr, false);
    }
    for (pid_t p : fw) kill(p, SIGTERM);
    for (pid_t p : fw) wait_exit(p, 5000);
    std::string all_fw;
    for (const auto& l : logs) {
        add_counters(slurp(l), r.firmware);
        all_fw += slurp(l);
    }
    const std::string emu_text = slurp(emu_log);
    INFO(attack.name << "\nemulator log:\n" << emu_text << "firmware logs:\n" << all_fw << "injector: " << slurp(inj_log));
    const nlohmann::json doc = nlohmann::json::parse(slurp(json), nullptr, false);
    REQUIRE(doc.is_object());
    r.record = doc["trials"][0];
    r.bus = doc["emulator"]["bus"];
    if (std::getenv("SWARMBOT_ATTACK_KEEP") == nullptr) {  // keep the logs to look at them
        for (const auto& p : {inj_log, emu_log, json}) unlink(p.c_str());
        for (const auto& p : logs) unlink(p.c_str());
    }
    return r;
}

long bus_sum(const Result& r, const char* key) {
    long n = 0;
    for (const auto& b : r.bus) n += b[key].get<long>();
    return n;
}

std::string outcome(const nlohmann::json& rec) {
    return (rec["success"] == true ? std::string("success") : rec["failure"].get<std::string>()) + " at " + std::to_string(rec["ticks"].get<long>());
}

std::string table_row(const Attack& a, const Result& r, bool exact) {
    const auto& f = r.firmware;
    auto fv = [&](const char* k) { return f.count(k) ? f.at(k) : 0L; };
    std::string reasons;
    for (const auto& x : r.record["invalid"]) reasons += (reasons.empty() ? "" : ", ") + x.get<std::string>();
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "| %s | %s | %ld / %ld | %ld malformed (%ld bad CRC, %ld blob sequence), %ld wrong tick, %ld repeated, %ld conflicting, %ld foreign host, "
                  "%ld forged ticks, %ld pauses | %ld foreign board, %ld conflicting answers, %ld late, %ld re-sent ticks | %s | %s | %s | %.1f |",
                  a.name.c_str(), r.injector.is_object() ? std::to_string(r.injector["sent"].get<long>()).c_str() : "-",
                  fv("dropped by the socket"), bus_sum(r, "rx_dropped"), fv("malformed"), fv("bad_crc"), fv("blob_sequence"), fv("wrong_tick"), fv("repeated"),
                  fv("conflicting"), fv("foreign_host"), fv("forged"), fv("pauses"), bus_sum(r, "foreign_board_frames"),
                  bus_sum(r, "conflicting_answers"), bus_sum(r, "late_answers"), bus_sum(r, "ticks_resent"), outcome(r.record).c_str(),
                  exact ? "same" : "differs", r.record["valid"] == true ? "valid" : ("invalid: " + reasons).c_str(),
                  static_cast<double>(r.wall_ms) / 1000.0);
    return buf;
}

void check_result(const Attack& a, const Result& r, const nlohmann::json& ref) {
    const nlohmann::json& rec = r.record;
    const bool exact = rec["trajectory_hash"] == ref["trajectory_hash"] && rec["success"] == ref["success"] && rec["failure"] == ref["failure"] &&
                       rec["ticks"] == ref["ticks"];
    const bool valid = rec["valid"] == true;
    bool has_reason = false;
    for (const auto& x : rec["invalid"]) has_reason = has_reason || x == a.reason;
    INFO(a.name << ": " << rec.dump() << "\nbus: " << r.bus.dump());
    CHECK(r.emulator_rc == (valid || a.allow_invalid ? 0 : 3));
    CHECK((exact || !valid));  // never a different outcome reported valid
    switch (a.expect) {
        case Expect::exact_valid: CHECK(exact); CHECK(valid); break;
        case Expect::exact_or_invalid: CHECK((exact || has_reason)); break;
        case Expect::invalid: CHECK_FALSE(valid); CHECK(has_reason); break;
        case Expect::exact_invalid: CHECK(exact); CHECK_FALSE(valid); CHECK(has_reason); break;
    }
    const std::string row = table_row(a, r, exact);
    WARN(row);
    if (const char* path = std::getenv("SWARMBOT_ATTACK_TABLE")) {
        std::ofstream(path, std::ios::app) << row << '\n';
    }
}

void sleep_ms(long ms) { usleep(static_cast<useconds_t>(ms * 1000)); }

// Waits (at most 30 s) until the host on `interface` answers tick `tick` or later: the trial is
// under way, so that what the test does next happens in the middle of it.
void await_host_tick(const char* interface, std::uint16_t tick) {
    using namespace swarmbot::socketcan;
    CanSocket s;
    REQUIRE(s.open(interface).ok());
    const std::array<CanFilter, 1> f{{{spec(Msg::host_status).id, CAN_SFF_MASK, false, true}}};
    REQUIRE(s.set_filters(f).ok());
    const long deadline = now_ms() + 30000;
    while (now_ms() < deadline) {
        Frame fr;
        if (s.receive(fr, 100).kind != RxKind::frame || fr.len != spec(Msg::host_status).dlc) continue;
        const auto state = static_cast<HostState>(get_raw(fr, sig(Msg::host_status, "HostState")));
        if (state == HostState::active && get_raw(fr, sig(Msg::host_status, "HostTick")) >= tick) return;
    }
    FAIL("no host answered tick " << tick << " on " << interface << " within 30 s");
}

std::vector<Attack> attacks() {
    const std::string firmware = env("SWARMBOT_FIRMWARE");
    const std::string strategy = env("SWARMBOT_ATTACK_STRATEGY"), seed = env("SWARMBOT_ATTACK_SEED");
    auto stall = [](std::vector<pid_t>&, pid_t emu) {
        await_host_tick("vcan0", 80);
        kill(emu, SIGSTOP);
        sleep_ms(3000);
        kill(emu, SIGCONT);
    };
    auto restart = [firmware, strategy, seed](std::vector<pid_t>& fw, pid_t) {
        await_host_tick("vcan1", 80);
        kill(fw[1], SIGKILL);
        waitpid(fw[1], nullptr, 0);
        sleep_ms(1000);
        fw[1] = spawn(firmware_args(firmware, 1, strategy, seed, {}), "/dev/null");
    };
    auto second = [firmware, strategy](std::vector<pid_t>& fw, pid_t) {
        fw.push_back(spawn(firmware_args(firmware, 0, strategy, "2", {}), "/dev/null"));
    };
    return {
        {"none (clean run)", {}, Expect::exact_valid, "", {}},
        {"unused-ID flood, 1,000 frames/s", {"flood", "--rate", "1000"}, Expect::exact_valid, "", {}},
        {"unused-ID flood, 5,000 frames/s", {"flood", "--rate", "5000"}, Expect::exact_valid, "", {}},
        {"stale frames (copies 1-7 ticks old), 200/s", {"stale", "--rate", "200"}, Expect::exact_invalid, "duplicate_senders", {}},
        {"replayed frames (every frame again 300 ms later)", {"replay", "--rate", "5000", "--delay-ms", "300"}, Expect::exact_or_invalid,
         "duplicate_senders", {}},
        {"wrong-tick STATUS bursts (20 frames, 20/s)", {"status-burst", "--rate", "20", "--burst", "20"}, Expect::exact_invalid,
         "duplicate_senders", {}},
        {"emulator stalled 3 s (SIGSTOP)", {}, Expect::exact_valid, "", stall},
        {"firmware of robot 1 killed, restarted 1 s later", {}, Expect::invalid, "host_restarted", restart},
        {"rogue host answering every tick", {"rogue-host"}, Expect::invalid, "duplicate_senders", {}, false, false},
        {"second firmware for robot 0", {}, Expect::invalid, "duplicate_senders", second},
        {"forged IMU frames, 200/s", {"forge", "--rate", "200"}, Expect::invalid, "duplicate_senders", {}},
        {"authenticated: rogue host answering every tick", {"rogue-host"}, Expect::exact_invalid, "forged_frames", {}, true},
        {"authenticated: forged IMU frames, 200/s", {"forge", "--rate", "200"}, Expect::exact_invalid, "duplicate_senders", {}, true},
    };
}

}  // namespace

TEST_CASE("the lockstep bus under attack: each run is the clean trial, or says it is invalid and why", "[hil][attacks]") {
    const std::string hill = env("SWARMBOT_HILL_CROSSING"), strategy = env("SWARMBOT_ATTACK_STRATEGY");
    const std::string slope = env("SWARMBOT_ATTACK_SLOPE"), seed = env("SWARMBOT_ATTACK_SEED"), limit = env("SWARMBOT_ATTACK_TIME_LIMIT");
    const std::string in_process = temp_path("attack-ref");
    // The refined controller family: the one sbot_firmware runs (strategies::*).
    REQUIRE(wait_exit(spawn({hill, "--trials", "1", "--seed", seed, "--strategy", strategy, "--controller", "refined", "--hill-slope", slope,
                             "--time-limit", limit, "--json", in_process},
                            "/dev/null"),
                      60000) == 0);
    const nlohmann::json ref = hil::first_trial(in_process);
    unlink(in_process.c_str());
    REQUIRE(ref["valid"] == true);
    WARN("reference (in-process): " << strategy << ", " << slope << " deg, seed " << seed << ", time limit " << limit << " s: " << outcome(ref) << ", hash "
                                    << ref["trajectory_hash"].get<std::string>());
    const std::vector<std::string> keys = hil::key_files(robots);
    const std::string filter = std::getenv("SWARMBOT_ATTACK_ONLY") ? std::getenv("SWARMBOT_ATTACK_ONLY") : "";
    for (const Attack& a : attacks()) {
        if (!filter.empty() && a.name.find(filter) == std::string::npos) continue;
        check_result(a, run_attack(a, keys), ref);
    }
    for (const auto& k : keys) unlink(k.c_str());
}
