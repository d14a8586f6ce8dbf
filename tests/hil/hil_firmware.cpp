// SPDX-License-Identifier: MIT
// HIL 4 (fault part with the firmware): sbot_firmware runs on vcan0 in lockstep while this test
// plays the boards. When the boards fall silent (an emulator killed), the firmware pauses its
// controller and commands the safe state within 3 lockstep timeouts (HOST_STATUS stalled); when
// boards come back (a new emulator, ticks from 0 again, booting) it resumes; SIGTERM ends it
// cleanly after commanding the safe state.
// HIL 2 (with this test playing the boards): `candump -L` records the whole run, and canmatrix
// decodes every frame of the log with sbot.dbc (no unknown identifier, lengths and ranges
// right), through tests/socketcan/check_dbc.py.
// Paths come from the environment: SWARMBOT_FIRMWARE, SWARMBOT_CHECK_DBC, SWARMBOT_DBC.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>
#include <ctime>
#include <spawn.h>
#include <fcntl.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "swarmbot/hal/socketcan/socketcan_hal.hpp"
#include "test_data.hpp"

extern char** environ;

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

long now_ms() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1000L + ts.tv_nsec / 1000000L;
}

struct HostTick {
    bool received = false;
    ActuatorCommands commands;
    std::uint16_t tick = 0;
    HostState state = HostState::inactive;
};

// The next complete set of the host's commands (up to and including its HOST_STATUS).
HostTick next_host_tick(CanSocket& s, CommandDecoder& d, int timeout_ms) {
    const std::uint32_t before = d.host_status_count();
    const long deadline = now_ms() + timeout_ms;
    while (now_ms() < deadline) {
        Frame f;
        const RxResult r = s.receive(f, static_cast<int>(deadline - now_ms()));
        if (r.kind != RxKind::frame) continue;
        d.feed(f);
        if (d.host_status_count() != before) return {true, d.commands(), d.host_tick(), d.host_state()};
    }
    return {};
}

// Feeds board tick `t` (the boards' first after a start: `booting`) and waits for the firmware's
// answer in state `want`.
HostTick feed_and_wait(CanSocket& board, CommandDecoder& d, const SensorSnapshot& s, std::uint16_t t, HostState want, bool booting = false) {
    SensorFrames frames{};
    BoardStatuses st{};
    if (booting)
        for (auto& b : st) b.state = BoardState::booting;
    const std::size_t n = encode_sensor_frames(s, t, st, frames);
    for (std::size_t i = 0; i < n; ++i) REQUIRE(board.send(frames[i]).ok());
    for (int k = 0; k < 20; ++k) {
        const HostTick h = next_host_tick(board, d, 2000);
        if (!h.received) break;
        if (h.state == want && h.tick == t) return h;
    }
    return {};
}

bool is_safe(const ActuatorCommands& c) {
    const ActuatorCommands safe = ActuatorCommands::safe();
    return c.left_track_speed == 0.0f && c.right_track_speed == 0.0f && c.turret_rotation_speed == 0.0f &&
           c.gripper == GripperCommand::hold && c.leds == safe.leds;
}

}  // namespace

TEST_CASE("HIL 4 and 2: the firmware safe-stops within 3 ticks of silent boards, resumes, exits cleanly, and its bus decodes with sbot.dbc", "[hil][firmware]") {
    const char* firmware = std::getenv("SWARMBOT_FIRMWARE");
    REQUIRE(firmware != nullptr);
    const char* check_dbc = std::getenv("SWARMBOT_CHECK_DBC");
    const char* dbc = std::getenv("SWARMBOT_DBC");
    REQUIRE(check_dbc != nullptr);
    REQUIRE(dbc != nullptr);
    CanSocket board;
    REQUIRE(board.open("vcan0").ok());
    CommandDecoder d;

    // candump -L records the bus for the whole run.
    char log_path[] = "/tmp/swarmbot-hil-candump-XXXXXX";
    const int log_fd = mkstemp(log_path);
    REQUIRE(log_fd >= 0);
    close(log_fd);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log_path, O_WRONLY | O_TRUNC, 0644);
    const char* dump_argv[] = {"candump", "-L", "vcan0", nullptr};
    pid_t dump_pid = 0;
    REQUIRE(posix_spawnp(&dump_pid, "candump", &fa, nullptr, const_cast<char* const*>(dump_argv), environ) == 0);
    posix_spawn_file_actions_destroy(&fa);
    usleep(300000);  // let candump bind before the traffic starts

    const char* argv[] = {firmware, "--can", "vcan0", "--strategy", "basic", "--seed", "3", "--robot", "0", "--lockstep",
                          "--lockstep-timeout-ms", "100", nullptr};
    pid_t pid = 0;
    REQUIRE(posix_spawn(&pid, firmware, nullptr, nullptr, const_cast<char* const*>(argv), environ) == 0);

    // Activation: the safe state, before any tick.
    HostTick h = next_host_tick(board, d, 5000);
    REQUIRE(h.received);
    CHECK(h.state == HostState::inactive);
    CHECK(is_safe(h.commands));

    // The boards run: every tick is answered with active commands for that tick.
    Random rng(77);
    SensorSnapshot s = test_data::random_snapshot(rng);
    for (std::uint16_t t = 0; t < 10; ++t) {
        h = feed_and_wait(board, d, s, t, HostState::active);
        REQUIRE(h.received);
    }

    // The boards fall silent: the firmware waits (its controller paused), and the third lockstep
    // timeout without a tick at the latest is a stall with the safe state commanded.
    int ticks_to_safe = 0;
    for (int k = 1; k <= 6; ++k) {
        h = next_host_tick(board, d, 2000);
        REQUIRE(h.received);
        CHECK(h.tick == 9);  // it names the tick answered last
        if (h.state == HostState::stalled) {
            ticks_to_safe = k;
            break;
        }
    }
    INFO("ticks until the safe stop: " << ticks_to_safe);
    CHECK(ticks_to_safe >= 1);
    CHECK(ticks_to_safe <= 3);
    CHECK(is_safe(h.commands));
    // It stays stopped while the boards are silent.
    for (int k = 0; k < 3; ++k) {
        h = next_host_tick(board, d, 2000);
        REQUIRE(h.received);
        CHECK(h.state == HostState::stalled);
        CHECK(is_safe(h.commands));
    }

    // A new emulator comes up, counting from tick 0 again (booting): the firmware resumes.
    for (std::uint16_t t = 0; t < 5; ++t) {
        h = feed_and_wait(board, d, s, t, HostState::active, t == 0);
        REQUIRE(h.received);
    }

    // SIGTERM: the firmware deactivates (safe state, state inactive) and exits with 0.
    REQUIRE(kill(pid, SIGTERM) == 0);
    bool saw_inactive = false;
    for (int k = 0; k < 10 && !saw_inactive; ++k) {
        h = next_host_tick(board, d, 2000);
        if (!h.received) break;
        if (h.state == HostState::inactive) {
            saw_inactive = true;
            CHECK(is_safe(h.commands));
        }
    }
    CHECK(saw_inactive);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);

    // Every frame of the recorded run decodes with sbot.dbc.
    usleep(100000);
    REQUIRE(kill(dump_pid, SIGINT) == 0);
    REQUIRE(waitpid(dump_pid, &status, 0) == dump_pid);
    const std::string cmd = std::string("/usr/bin/python3 ") + check_dbc + " --dbc " + dbc + " --candump " + log_path;
    INFO(cmd);
    const int rc = std::system(cmd.c_str());
    CHECK(rc == 0);
    unlink(log_path);
}
