// SPDX-License-Identifier: MIT
// bench_can: cost of the codec per control tick (host side: encode the commands and decode a
// full tick of board frames into a SensorSnapshot; board side: the reverse), and the bus load
// of the protocol computed from the message table.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bench_can_options.hpp"
#include "swarmbot/hal/socketcan/bus_load.hpp"
#include "swarmbot/hal/socketcan/codec.hpp"
#include "swarmbot/hal/socketcan/snapshot_assembler.hpp"
#include "test_data.hpp"

using namespace swarmbot;
using namespace swarmbot::socketcan;

int main(int argc, char** argv) {
    const bench_can::ParseResult parsed = bench_can::parse_options(argc, argv);
    if (const auto status = swarmbot::programs::exit_before_work("bench_can", parsed)) return *status;
    const auto ticks = static_cast<long>(parsed.options->ticks);

    std::printf("bus load per robot per %.0f ms tick at %.0f kbit/s (worst-case bit stuffing; every frame with its E2E counter\n"
                "and CRC, the status frames and HOST_STATUS with their 24-bit authentication codes, 0 when authentication is off):\n",
                tick_period_s * 1e3, can_bitrate_bps / 1e3);
    for (std::size_t blobs : {std::size_t{0}, std::size_t{8}, max_blobs}) {
        const BusLoad b = bus_load_per_tick(blobs);
        const double load = 100.0 * b.load_worst(can_bitrate_bps, tick_period_s);
        const double codes = 100.0 * b.bits_worst_mac / (can_bitrate_bps * tick_period_s);
        std::printf("  %2zu blobs: %2u frames, %5u bits nominal, %5u bits worst case = %.2f%% of the bus (goal <= %.0f%%); "
                    "of which authentication codes %u bits = %.2f%%\n",
                    blobs, b.frames, b.bits_nominal, b.bits_worst, load, 100.0 * bus_load_goal, b.bits_worst_mac, codes);
    }

    // Inputs prepared up front so that only the codec is timed.
    constexpr std::size_t variants = 64;
    Random rng(1);
    std::vector<ActuatorCommands> cmds(variants);
    std::vector<SensorSnapshot> snaps(variants);
    for (std::size_t i = 0; i < variants; ++i) {
        cmds[i] = test_data::random_commands(rng);
        snaps[i] = test_data::random_snapshot(rng);
        snaps[i].camera.count = max_blobs;  // the worst case: a full blob list
        for (auto& b : snaps[i].camera.blobs) b.colour = Colour::blue;
    }
    SnapshotAssembler host;
    CommandDecoder board;
    SensorSnapshot out;
    SensorFrames frames{};
    std::uint64_t sink = 0, frames_total = 0;

    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    for (long t = 0; t < ticks; ++t) {
        const std::size_t v = static_cast<std::size_t>(t) % variants;
        // host: encode commands; board side: decode them
        const CommandFrames cf = encode_commands(cmds[v], static_cast<std::uint16_t>(t), HostState::active);
        for (const Frame& f : cf) sink += static_cast<std::uint64_t>(board.feed(f));
        // boards: encode a tick of sensor data; host: assemble the snapshot
        const std::size_t n = encode_sensor_frames(snaps[v], static_cast<std::uint16_t>(t), BoardStatuses{}, frames);
        for (std::size_t i = 0; i < n; ++i) sink += static_cast<std::uint64_t>(host.feed(frames[i]));
        host.build(out);
        host.advance();
        sink += out.proximity[v % proximity_sensor_count];
        frames_total += cf.size() + n;
    }
    const double ns = std::chrono::duration<double, std::nano>(clock::now() - t0).count();
    std::printf("codec per tick (encode + decode, commands and a full tick of sensor frames with %zu blobs): %.0f ns, %.1f ns per frame "
                "(%ld ticks, %.1f frames per tick)\n",
                max_blobs, ns / static_cast<double>(ticks), ns / static_cast<double>(frames_total), ticks,
                static_cast<double>(frames_total) / static_cast<double>(ticks));
    if (host.malformed().total() != 0 || host.rejected().total() != 0 || board.malformed().total() != 0 || board.rejected().total() != 0) {
        std::fprintf(stderr, "bench_can: the codec rejected its own frames\n");
        return 1;
    }
    return sink == 0 ? 1 : 0;
}
