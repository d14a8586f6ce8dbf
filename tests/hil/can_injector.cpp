// SPDX-License-Identifier: MIT
// can_injector: a hostile node on one CAN interface, for the bus-protection HIL tests
// (docs/bus-protection.md). A raw socket; it sends at a given rate (frames per second, token
// bucket on a monotonic clock, batched with sendmmsg) until --duration-s passes or SIGINT/SIGTERM,
// then prints one JSON line on stdout: {"mode", "interface", "sent", "send_failures", "observed"}.
//
//   flood         frames of identifiers the protocol does not use (0x200..0x6FF), random data
//   stale         copies of board frames seen 1..7 ticks before the newest tick seen
//   replay        copies of every protocol frame seen, each sent --delay-ms after it was seen
//   status-burst  every 1/rate s a burst of --burst STATUS frames (every board) of ticks 1..20
//                 before the newest seen, sealed (right CRC): statuses of the wrong tick
//   forge         IMU_ACCEL frames with the newest tick's counter and a right CRC, reading a
//                 steep slope (a forger that knows the protocol but not the key)
//   rogue-host    answers every board tick it sees with commands of its own (full speed
//                 ahead) and HOST_STATUS for that tick, sealed: a second host for this robot
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <string>
#include <vector>

#include "swarmbot/hal/socketcan/can_socket.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/random.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

namespace {

volatile std::sig_atomic_t stop_requested = 0;
extern "C" void on_signal(int) { stop_requested = 1; }

long now_us() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1000000L + ts.tv_nsec / 1000L;
}

struct Options {
    std::string mode, can;
    double rate = 100.0;
    double duration_s = 0.0;  // 0: until a signal
    long delay_ms = 500;
    int burst = 20;
    std::uint64_t seed = 1;
};

[[noreturn]] void usage_error(const std::string& what) {
    std::fprintf(stderr, "can_injector: %s; see can_injector --help\n", what.c_str());
    std::exit(2);
}

bool number(const char* s, double& out) {
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s, &end);
    return errno == 0 && end != s && *end == '\0' && out >= 0.0 && out < 1e7;
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help") {
            std::puts("usage: can_injector MODE --can IF [--rate FPS] [--duration-s S] [--delay-ms MS] [--burst N] [--seed S]\n"
                      "modes: flood stale replay status-burst forge rogue-host (see the source's header)");
            std::exit(0);
        }
        if (i + 1 >= argc && a.rfind("--", 0) == 0) usage_error(a + ": missing value");
        double v = 0.0;
        if (a == "--can") o.can = argv[++i];
        else if (a == "--rate") { if (!number(argv[++i], o.rate) || o.rate <= 0.0) usage_error("--rate: expected frames per second > 0"); }
        else if (a == "--duration-s") { if (!number(argv[++i], o.duration_s)) usage_error("--duration-s: expected seconds >= 0"); }
        else if (a == "--delay-ms") { if (!number(argv[++i], v)) usage_error("--delay-ms: expected milliseconds >= 0"); o.delay_ms = static_cast<long>(v); }
        else if (a == "--burst") { if (!number(argv[++i], v) || v < 1 || v > 1000) usage_error("--burst: expected 1..1000"); o.burst = static_cast<int>(v); }
        else if (a == "--seed") { if (!number(argv[++i], v)) usage_error("--seed: expected an integer"); o.seed = static_cast<std::uint64_t>(v); }
        else if (o.mode.empty() && a.rfind("--", 0) != 0) o.mode = a;
        else usage_error(a + ": unexpected argument");
    }
    const char* modes[] = {"flood", "stale", "replay", "status-burst", "forge", "rogue-host"};
    bool known = false;
    for (const char* m : modes) known = known || o.mode == m;
    if (!known) usage_error("MODE: '" + o.mode + "' is not one of flood, stale, replay, status-burst, forge, rogue-host");
    if (o.can.empty()) usage_error("--can: required");
    return o;
}

// What the injector has seen of the bus: the newest board tick, and recent frames.
struct Seen {
    bool have_tick = false;
    std::uint16_t tick = 0;        // newest tick a STATUS_TRACTION carried
    bool new_tick = false;         // a tick newer than the last one answered (rogue-host)
    std::uint64_t observed = 0;
    struct Timed {
        long at_us;
        std::uint16_t tick;  // the newest tick when it was seen
        Frame frame;
    };
    std::deque<Timed> recent;  // the last few seconds of protocol frames
};

void observe(CanSocket& s, Seen& seen, const Options& o) {
    Frame f;
    while (s.receive(f, 0).kind == RxKind::frame) {
        ++seen.observed;
        if (f.extended || message_index(f.id) == message_count) continue;
        if (f.id == spec(Msg::status_traction).id && f.len == spec(Msg::status_traction).dlc) {
            const auto t = static_cast<std::uint16_t>(get_raw(f, sig(Msg::status_traction, "Tick")));
            if (!seen.have_tick || t != seen.tick) seen.new_tick = true;
            seen.tick = t;
            seen.have_tick = true;
        }
        if (o.mode == "stale" || o.mode == "replay") {
            seen.recent.push_back({now_us(), seen.tick, f});
            while (!seen.recent.empty() && seen.recent.front().at_us < now_us() - 4000000L) seen.recent.pop_front();
        }
    }
}

// The next `n` frames of the mode (fewer when there is nothing to send yet).
std::vector<Frame> make_frames(const Options& o, Seen& seen, Random& rng, std::size_t n) {
    std::vector<Frame> out;
    if (o.mode == "flood") {
        for (std::size_t i = 0; i < n; ++i) {
            Frame f;
            f.id = 0x200 + static_cast<std::uint32_t>(rng.below(0x500));
            f.len = 8;
            for (auto& b : f.data) b = static_cast<std::uint8_t>(rng.below(256));
            out.push_back(f);
        }
    } else if (o.mode == "stale") {
        // Board frames of 1..7 ticks before the newest, exact copies.
        std::vector<const Frame*> old;
        for (const auto& r : seen.recent) {
            const auto behind = static_cast<std::uint16_t>(seen.tick - r.tick);
            if (behind >= 1 && behind <= 7 && r.frame.id >= 0x100) old.push_back(&r.frame);
        }
        for (std::size_t i = 0; i < n && !old.empty(); ++i) out.push_back(*old[rng.below(static_cast<std::uint32_t>(old.size()))]);
    } else if (o.mode == "replay") {
        const long due = now_us() - o.delay_ms * 1000L;
        while (out.size() < n && !seen.recent.empty() && seen.recent.front().at_us <= due) {
            out.push_back(seen.recent.front().frame);
            seen.recent.pop_front();
        }
    } else if (o.mode == "status-burst") {
        // Ticks 1..20 before the newest are the run's own past ticks only from tick 20 on
        // (earlier they would wrap round to ticks the run never had).
        if (!seen.have_tick || seen.tick < 20) return out;
        for (std::size_t i = 0; i < n; ++i) {
            const auto d = static_cast<Device>(rng.below(board_count));
            out.push_back(encode_status(d, static_cast<std::uint16_t>(seen.tick - 1 - rng.below(20)), BoardStatus{}));
        }
    } else if (o.mode == "forge") {
        if (!seen.have_tick) return out;
        for (std::size_t i = 0; i < n; ++i) {
            Frame f = encode_imu(Eigen::Vector3f(4.9f, 0.0f, 8.5f));  // a 30 deg tilt
            seal(f, spec(Msg::imu_accel), seen.tick);
            out.push_back(f);
        }
    } else if (o.mode == "rogue-host") {
        if (!seen.new_tick) return out;
        seen.new_tick = false;
        ActuatorCommands c;
        c.left_track_speed = c.right_track_speed = 0.3f;
        for (const Frame& f : encode_commands(c, seen.tick, HostState::active)) out.push_back(f);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    const Options o = parse(argc, argv);
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    CanSocket s;
    if (const CanError e = s.open(o.can.c_str()); !e.ok()) {
        std::fprintf(stderr, "can_injector: cannot open %s: %s\n", o.can.c_str(), can_error_name(e.kind));
        return 1;
    }
    // Only what the mode reads: nothing for a flood, the boards' statuses, or every frame.
    const std::array<CanFilter, 1> statuses{{{spec(Msg::status_traction).id, CAN_SFF_MASK, false, true}}};
    if (o.mode == "flood") s.set_filters({});
    else if (o.mode == "status-burst" || o.mode == "forge" || o.mode == "rogue-host") s.set_filters(statuses);
    Random rng(o.seed);
    Seen seen;
    std::uint64_t sent = 0, failures = 0, due = 0;
    const long start = now_us();
    const bool bursts = o.mode == "status-burst";
    const bool reactive = o.mode == "rogue-host";
    while (!stop_requested && (o.duration_s <= 0.0 || now_us() - start < static_cast<long>(o.duration_s * 1e6))) {
        pollfd p{s.fd(), POLLIN, 0};
        poll(&p, 1, 1);
        observe(s, seen, o);
        const double elapsed = static_cast<double>(now_us() - start) / 1e6;
        const auto target = static_cast<std::uint64_t>(elapsed * o.rate);
        std::size_t n = 0;
        if (reactive) n = command_frame_count;
        else if (target > due) n = bursts ? static_cast<std::size_t>(o.burst) * (target - due) : static_cast<std::size_t>(target - due);
        if (n == 0) continue;
        const std::vector<Frame> frames = make_frames(o, seen, rng, n);
        if (!reactive) due = target;
        if (frames.empty()) continue;
        std::size_t ok = 0;
        if (!s.send_all(frames, &ok).ok()) failures += frames.size() - ok;
        sent += ok;
    }
    std::printf("{\"mode\": \"%s\", \"interface\": \"%s\", \"sent\": %llu, \"send_failures\": %llu, \"observed\": %llu}\n", o.mode.c_str(),
                o.can.c_str(), static_cast<unsigned long long>(sent), static_cast<unsigned long long>(failures),
                static_cast<unsigned long long>(seen.observed));
    return 0;
}
