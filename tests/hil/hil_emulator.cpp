// SPDX-License-Identifier: MIT
// Hardware-in-the-loop with the board emulator (one user-mode Linux boot, vcan0..vcan2):
//   3. a whole 3-s-bot hill-crossing trial over CAN: 3 sbot_firmware --lockstep processes and one
//      sbot_board_emulator --lockstep give the record of hill_crossing in-process with the same
//      seed and scenario (trajectory_hash, outcome, ticks and every other observed field), valid;
//      with authentication for the strategies of SWARMBOT_HIL3_AUTHENTICATE;
//   2. candump -L records a firmware + emulator run (10 Hz clocks, no lockstep) and canmatrix
//      decodes every frame of the log with sbot.dbc (tests/socketcan/check_dbc.py);
//   4. the emulator killed mid-run: each firmware pauses its controller, reports stale sensors and
//      commands the safe state within 3 lockstep timeouts, and resumes when a new emulator comes up.
// Paths come from the environment: SWARMBOT_FIRMWARE, SWARMBOT_EMULATOR, SWARMBOT_HILL_CROSSING,
// SWARMBOT_CHECK_DBC, SWARMBOT_DBC; the scenario from SWARMBOT_HIL3_* (see tests/hil/CMakeLists.txt).
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hil_process.hpp"
#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"

extern char** environ;

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

constexpr std::size_t robots = 3;

using hil::env;
using hil::first_trial;
using hil::now_ms;
using hil::slurp;
using hil::spawn;
using hil::temp_path;
using hil::wait_exit;

std::vector<pid_t> start_firmware(const std::string& firmware, const std::string& strategy, const std::string& seed,
                                  int timeout_ms, const std::string& log, const std::vector<std::string>& keys = {}) {
    std::vector<pid_t> pids;
    for (std::size_t k = 0; k < robots; ++k) {
        std::vector<std::string> a = {firmware, "--can", "vcan" + std::to_string(k), "--strategy", strategy, "--seed", seed, "--robot",
                                      std::to_string(k), "--lockstep", "--lockstep-timeout-ms", std::to_string(timeout_ms)};
        if (!keys.empty()) a.insert(a.end(), {"--key-file", keys[k]});
        pids.push_back(spawn(a, log));
    }
    return pids;
}

void stop_firmware(const std::vector<pid_t>& pids) {
    for (pid_t p : pids) kill(p, SIGTERM);
    for (pid_t p : pids) CHECK(wait_exit(p, 5000) == 0);
}

// Every HOST_STATUS seen on one interface.
struct HostStatusLog {
    struct Entry {
        long at_ms;
        std::uint16_t tick;
        HostState state;
    };
    std::vector<Entry> entries;
};

// Watches vcan0..2 (the firmware's HOST_STATUS frames) for `ms` milliseconds.
void watch(std::array<CanSocket, robots>& s, std::array<HostStatusLog, robots>& logs, long ms) {
    const long deadline = now_ms() + ms;
    while (now_ms() < deadline) {
        bool any = false;
        for (std::size_t k = 0; k < robots; ++k) {
            Frame f;
            while (s[k].receive(f, 0).kind == RxKind::frame) {
                any = true;
                if (f.id != spec(Msg::host_status).id || f.len != spec(Msg::host_status).dlc) continue;
                logs[k].entries.push_back({now_ms(), static_cast<std::uint16_t>(get_raw(f, sig(Msg::host_status, "HostTick"))),
                                           static_cast<HostState>(get_raw(f, sig(Msg::host_status, "HostState")))});
            }
        }
        if (!any) usleep(2000);
    }
}

// One trial over CAN against the same trial in-process. The seed is the first of 1..20 whose
// in-process trial ends on its own (a success preferred, else a topple) within max_ticks, so the
// test stays short while the strategies evolve; the comparison itself is exact.
void compare_trial(const std::string& strategy) {
    const std::string firmware = env("SWARMBOT_FIRMWARE"), emulator = env("SWARMBOT_EMULATOR"), hill = env("SWARMBOT_HILL_CROSSING");
    const std::string slope = env("SWARMBOT_HIL3_SLOPE"), limit = env("SWARMBOT_HIL3_TIME_LIMIT");
    const int max_ticks = std::stoi(env("SWARMBOT_HIL3_MAX_TICKS"));
    INFO("strategy " << strategy << ", hill " << slope << " deg, time limit " << limit << " s");

    const std::string in_process = temp_path("inprocess");
    std::vector<std::string> hc = {hill,       "--trials", "20",  "--seed", "1", "--strategy", strategy, "--jobs", "1", "--controller", "refined",
                                   "--json",   in_process, "--hill-slope", slope, "--time-limit", limit};
    REQUIRE(wait_exit(spawn(hc, "/dev/null"), 60000) == 0);
    const nlohmann::json all = nlohmann::json::parse(slurp(in_process));
    nlohmann::json expected;
    for (const bool want_success : {true, false})
        for (const auto& t : all["trials"])
            if (expected.is_null() && t["failure"] != "timeout" && t["success"] == want_success && t["ticks"].get<int>() <= max_ticks)
                expected = t;
    INFO("in-process trials: " << all["trials"].dump());
    REQUIRE(!expected.is_null());  // some trial must end on its own: a timeout would compare a truncated run
    const std::string seed = std::to_string(expected["seed"].get<std::uint64_t>());
    const std::vector<std::string> world = {"--hill-slope", slope, "--seed", seed, "--time-limit", limit};
    INFO("in-process: " << expected.dump());

    const std::string fw_log = temp_path("firmware"), emu_log = temp_path("emulator"), over_can = temp_path("overcan");
    // The strategies of SWARMBOT_HIL3_AUTHENTICATE run with authentication on: the same record.
    const std::string authenticate = std::getenv("SWARMBOT_HIL3_AUTHENTICATE") ? std::getenv("SWARMBOT_HIL3_AUTHENTICATE") : "";
    const bool auth = ("," + authenticate + ",").find("," + strategy + ",") != std::string::npos;
    const std::vector<std::string> keys = auth ? hil::key_files(robots) : std::vector<std::string>{};
    INFO("authentication " << (auth ? "on" : "off"));
    // A lockstep timeout long enough that a loaded machine does not make the firmware pause
    // (a pause changes nothing, it only costs time).
    const std::vector<pid_t> fw = start_firmware(firmware, strategy, seed, 5000, fw_log, keys);
    std::vector<std::string> em = {emulator, "--can", "vcan0,vcan1,vcan2", "--lockstep", "--strategy", strategy, "--json", over_can};
    if (auth) em.insert(em.end(), {"--key-files", keys[0] + "," + keys[1] + "," + keys[2]});
    em.insert(em.end(), world.begin(), world.end());
    // The emulator's deadline grows with the trial: under Valgrind memcheck (hil_memcheck) a
    // tick takes up to about 250 ms in user-mode Linux on a loaded 2-core machine.
    const int emulator_wait_ms = std::max(100000, max_ticks * 300);
    const long t0 = now_ms();
    const int rc = wait_exit(spawn(em, emu_log), emulator_wait_ms);
    const long wall_ms = now_ms() - t0;
    stop_firmware(fw);
    INFO("emulator log:\n" << slurp(emu_log) << "firmware log:\n" << slurp(fw_log));
    REQUIRE(rc == 0);
    const nlohmann::json got = first_trial(over_can);
    INFO("over CAN: " << got.dump());
    WARN("HIL 3 (" << strategy << ", seed " << seed << (auth ? ", authenticated" : "") << "): " << got["ticks"] << " ticks over CAN in " << wall_ms << " ms wall, "
                   << (got["success"] == true ? std::string("success") : got["failure"].get<std::string>()) << ", hash "
                   << got["trajectory_hash"].get<std::string>());
    CHECK(got["trajectory_hash"] == expected["trajectory_hash"]);
    CHECK(got["success"] == expected["success"]);
    CHECK(got["failure"] == expected["failure"]);
    CHECK(got["ticks"] == expected["ticks"]);
    for (const char* field : {"strategy", "completion_time_s", "toppled", "assembled", "swarmbot_size", "time_to_assemble_s",
                              "hill_slope_deg", "hill_angle_deg", "robots", "time_limit_s", "noise", "seed"}) {
        INFO(field);
        CHECK(got[field] == expected[field]);
    }
    const nlohmann::json doc = nlohmann::json::parse(slurp(over_can));
    CHECK(doc["emulator"]["late_host_ticks"] == 0);
    CHECK(got["valid"] == true);
    CHECK(got["invalid"] == nlohmann::json::array());
    CHECK(expected["valid"] == true);  // in-process records are valid
    for (const auto& p : {in_process, fw_log, emu_log, over_can}) unlink(p.c_str());
    for (const auto& p : keys) unlink(p.c_str());
}

}  // namespace

TEST_CASE("HIL 3: 3-s-bot trials over CAN (3 firmware processes, the emulator in lockstep) are hill_crossing's trials", "[hil][emulator]") {
    // Strategies, comma-separated.
    const std::string runs = env("SWARMBOT_HIL3_STRATEGIES");
    std::size_t start = 0;
    while (start < runs.size()) {
        const std::size_t comma = std::min(runs.find(',', start), runs.size());
        compare_trial(runs.substr(start, comma - start));
        start = comma + 1;
    }
}

TEST_CASE("HIL 2: candump -L of a firmware + emulator run decodes with sbot.dbc", "[hil][emulator]") {
    const std::string firmware = env("SWARMBOT_FIRMWARE"), emulator = env("SWARMBOT_EMULATOR");
    const std::string check_dbc = env("SWARMBOT_CHECK_DBC"), dbc = env("SWARMBOT_DBC");
    const std::string log = temp_path("candump"), fw_log = temp_path("firmware2"), emu_log = temp_path("emulator2");
    const pid_t dump = spawn({"sh", "-c", "exec candump -L vcan0 > " + log});
    usleep(300000);  // candump binds before the traffic starts
    std::vector<pid_t> fw;
    for (std::size_t k = 0; k < robots; ++k)  // 10 Hz clocks on both sides: the robot's ordinary mode
        fw.push_back(spawn({firmware, "--can", "vcan" + std::to_string(k), "--strategy", "basic", "--seed", "5", "--robot",
                            std::to_string(k)},
                           fw_log));
    const int rc = wait_exit(spawn({emulator, "--can", "vcan0,vcan1,vcan2", "--seed", "5", "--time-limit", "3"}, emu_log), 20000);
    stop_firmware(fw);
    usleep(100000);
    kill(dump, SIGINT);
    CHECK(wait_exit(dump, 5000) >= 0);
    INFO("emulator log:\n" << slurp(emu_log) << "firmware log:\n" << slurp(fw_log));
    REQUIRE(rc == 0);
    const std::string cmd = "/usr/bin/python3 " + check_dbc + " --dbc " + dbc + " --candump " + log +
                            " --require TRACTION_CMD,TURRET_CMD,GRIPPER_CMD,LED_CMD,HOST_STATUS,TRACTION_SPEED,TURRET_ANGLE,"
                            "GRIPPER_STATE,PROXIMITY_A,PROXIMITY_B,PROXIMITY_C,PROXIMITY_D,IMU_ACCEL,CAMERA_LIGHT,CAMERA_BLOB,"
                            "STATUS_TRACTION,STATUS_TURRET,STATUS_GRIPPER,STATUS_PROXIMITY,STATUS_LEDS,STATUS_IMU,STATUS_CAMERA";
    INFO(cmd);
    CHECK(std::system(cmd.c_str()) == 0);
    for (const auto& p : {log, fw_log, emu_log}) unlink(p.c_str());
}

TEST_CASE("HIL 4: the emulator killed mid-run: every firmware safe-stops within 3 ticks, and resumes with a new emulator", "[hil][emulator]") {
    const std::string firmware = env("SWARMBOT_FIRMWARE"), emulator = env("SWARMBOT_EMULATOR");
    std::array<CanSocket, robots> mon;
    for (std::size_t k = 0; k < robots; ++k) REQUIRE(mon[k].open(("vcan" + std::to_string(k)).c_str()).ok());
    std::array<HostStatusLog, robots> logs;
    const std::string fw_log = temp_path("firmware4"), emu_log = temp_path("emulator4");
    const std::vector<pid_t> fw = start_firmware(firmware, "basic", "9", 100, fw_log);
    const std::vector<std::string> em = {emulator, "--can", "vcan0,vcan1,vcan2", "--lockstep", "--seed", "9", "--time-limit", "600"};
    const pid_t first = spawn(em, emu_log);
    // Running: every firmware answers ticks in state active (processes start slowly in UML).
    auto actives = [&](std::size_t k) {
        std::size_t active = 0;
        for (const auto& e : logs[k].entries) active += e.state == HostState::active;
        return active;
    };
    const long running_deadline = now_ms() + 20000;
    auto all_running = [&] { return actives(0) >= 10 && actives(1) >= 10 && actives(2) >= 10; };
    while (!all_running() && now_ms() < running_deadline) watch(mon, logs, 100);
    INFO("active host ticks seen: " << actives(0) << ", " << actives(1) << ", " << actives(2) << "\nemulator log:\n" << slurp(emu_log));
    REQUIRE(all_running());
    REQUIRE(kill(first, SIGKILL) == 0);
    const long killed_at = now_ms();
    std::array<std::size_t, robots> before{};
    for (std::size_t k = 0; k < robots; ++k) before[k] = logs[k].entries.size();
    watch(mon, logs, 1500);
    waitpid(first, nullptr, 0);
    for (std::size_t k = 0; k < robots; ++k) {
        INFO("vcan" << k);
        const auto& e = logs[k].entries;
        std::size_t stop = e.size();
        for (std::size_t i = before[k]; i < e.size(); ++i)
            if (e[i].state == HostState::stalled) {
                stop = i;
                break;
            }
        REQUIRE(stop < e.size());
        // Every lockstep timeout since the last whole board tick names that tick again (waiting,
        // then stalled): count the host's messages since its answer to it, up to the stall.
        std::size_t same = 0;
        for (std::size_t i = stop + 1; i-- > 0 && e[i].tick == e[stop].tick && e[i].state != HostState::inactive;) ++same;
        const std::size_t ticks_without_data = same - 1;
        INFO("ticks without board data until the safe stop: " << ticks_without_data << ", "
                                                              << (e[stop].at_ms - killed_at) << " ms after the kill");
        CHECK(ticks_without_data >= 1);
        CHECK(ticks_without_data <= 3);
        for (std::size_t i = stop; i < e.size(); ++i) CHECK(e[i].state == HostState::stalled);  // stays stopped
    }
    {
        const std::string fl = slurp(fw_log);
        INFO(fl);
        std::size_t reports = 0;
        for (std::size_t at = fl.find("safe stop: stale_data"); at != std::string::npos; at = fl.find("safe stop: stale_data", at + 1)) ++reports;
        CHECK(reports == robots);  // each firmware reports its stale sensors
    }
    // A new emulator comes up (a new world, ticks from 0 again): every firmware resumes.
    for (auto& l : logs) l.entries.clear();
    const pid_t second = spawn({emulator, "--can", "vcan0,vcan1,vcan2", "--lockstep", "--seed", "9", "--time-limit", "3"}, emu_log);
    const long deadline = now_ms() + 15000;
    int rc = -2;
    while (now_ms() < deadline && rc == -2) {
        watch(mon, logs, 100);
        int status = 0;
        if (waitpid(second, &status, WNOHANG) == second) rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    }
    if (rc == -2) rc = wait_exit(second, 0);
    stop_firmware(fw);
    INFO("emulator log:\n" << slurp(emu_log) << "firmware log:\n" << slurp(fw_log));
    CHECK(rc == 0);  // it got every robot's commands for each of its 30 ticks
    for (std::size_t k = 0; k < robots; ++k) {
        INFO("vcan" << k);
        CHECK(actives(k) >= 25);
    }
    for (const auto& p : {fw_log, emu_log}) unlink(p.c_str());
}
