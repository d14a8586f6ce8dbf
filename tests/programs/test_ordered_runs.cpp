// SPDX-License-Identifier: MIT
// run_in_order: results in index order whatever order the tasks end in, at most `window` held,
// an early stop, and a task's exception rethrown.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "ordered_runs.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_ordered_runs {

using swarmbot::programs::run_in_order;

TEST_CASE("ordered runs: results come in index order, and no task starts more than the window ahead") {
    constexpr std::size_t count = 300, window = 8;
    std::atomic<std::size_t> handed{0}, max_ahead{0};
    std::vector<std::size_t> seen;
    const std::size_t n = run_in_order<std::size_t>(
        count, 4,
        [&](std::size_t i) {
            const std::size_t ahead = i - std::min(i, handed.load());
            for (std::size_t m = max_ahead.load(); ahead > m && !max_ahead.compare_exchange_weak(m, ahead);) {
            }
            // Uneven durations: later tasks often end first.
            std::this_thread::sleep_for(std::chrono::microseconds((i * 7919) % 13 * 50));
            return i * i;
        },
        [&](std::size_t i, std::size_t&& r) {
            CHECK(r == i * i);
            seen.push_back(i);
            handed = i + 1;
            return true;
        },
        window);
    CHECK(n == count);
    REQUIRE(seen.size() == count);
    for (std::size_t i = 0; i < count; ++i) CHECK(seen[i] == i);
    CHECK(max_ahead.load() <= window);
}

TEST_CASE("ordered runs: a sink that says stop stops new tasks, and a task's exception is rethrown") {
    std::atomic<std::size_t> started{0};
    const std::size_t n = run_in_order<int>(
        100000, 2,
        [&](std::size_t) {
            ++started;
            return 1;
        },
        [](std::size_t i, int&&) { return i < 9; });
    CHECK(n == 10);
    CHECK(started.load() < 10 + 2 * 16 + 2);  // at most the window beyond what was handed over

    CHECK_THROWS_AS(run_in_order<int>(
                        50, 3,
                        [](std::size_t i) {
                            if (i == 17) throw std::runtime_error("trial 17");
                            return 0;
                        },
                        [](std::size_t, int&&) { return true; }),
                    std::runtime_error);
    // Nothing to do: no thread, no call.
    CHECK(run_in_order<int>(0, 4, [](std::size_t) { return 0; }, [](std::size_t, int&&) { return true; }) == 0);
}

}  // namespace programs_test_ordered_runs
