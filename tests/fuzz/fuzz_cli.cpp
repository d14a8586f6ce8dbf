// SPDX-License-Identifier: MIT
// libFuzzer target: hill_crossing's command line (parse_cli). Input: the argument words after
// the program name, separated by NUL bytes (a real argv word cannot hold a NUL; every other
// byte, newline included, can reach the parser). Invariants, checked with __builtin_trap():
// parse_cli never throws; an error is one non-empty line that starts by naming what it is
// about (a flag, merge, the mock's scenario check, or the offending argument); a success
// satisfies every limit hill_crossing documents (cli.cpp's table, scenario_flags.hpp), and
// every scenario it would run makes a valid mock world.
//
// parse_cli probes output paths by creating and removing a temporary file next to them, so the
// parser runs in a fresh scratch directory (relative paths land there), which also holds two
// regular files a.json, b.json (for merge) and a directory d.
#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"
#include "swarmbot/parameter_table.hpp"

using namespace swarmbot;
using namespace swarmbot::hill_crossing;

namespace {
void check(bool ok) {
    if (!ok) __builtin_trap();
}

constexpr const char* known_flags[] = {"--strategy", "--hill-slope", "--hill-angle", "--robots", "--trials",
                                       "--seed", "--time-limit", "--jobs", "--shard", "--json", "--csv", "--svg",
                                       "--replay", "--noise", "--print-fsm", "--format", "--yes", "--controller",
                                       "--without", "--only", "--set", "--params", "--list-parameters",
                                       "--list-refinements", "sweep",
                                       "FILE", "NAME=VALUES"};  // merge's and sweep's positional arguments

bool valid_strategy(ex::StrategyId s) {
    return static_cast<unsigned>(s) <= static_cast<unsigned>(ex::StrategyId::coordination);
}

// An error starts by naming its subject, then ": ".
void check_error(const CliResult& r, const std::vector<std::string>& words) {
    const std::string& m = r.error.message;
    check(!m.empty());
    for (const char ch : m) check(static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f);  // one printable line
    const auto names = [&m](const std::string& subject) { return m.rfind(subject + ": ", 0) == 0; };
    bool named = names("merge") || names("scenario rejected by the mock");
    for (const char* f : known_flags) named |= names(f);
    // An unknown option or an unexpected argument: the word itself, quoted or not.
    for (const std::string& w : words) {
        const std::string shown = printable_argument(w);
        named |= (!shown.empty() && names(shown)) || names("'" + shown + "'");
    }
    check(named);
}

void check_success(const Cli& c) {
    switch (c.mode) {
        case Mode::help: check(!c.help.empty()); return;
        case Mode::print_fsm:
            check(valid_strategy(c.fsm_strategy));
            check(c.fsm_format == FsmFormat::dot || c.fsm_format == FsmFormat::mermaid);
            return;
        case Mode::merge: {
            check(!c.merge_inputs.empty() && !c.merge_output.empty());
            std::error_code ec;
            for (const std::string& f : c.merge_inputs) check(std::filesystem::is_regular_file(f, ec));
            return;
        }
        case Mode::list_refinements:
        case Mode::list_parameters:
            check(c.list_format == ListFormat::text || c.list_format == ListFormat::markdown);
            return;
        case Mode::sweep:
            check(!c.sweep_parameter.empty() && !c.sweep_values.empty());
            break;
        case Mode::ablate:
        case Mode::run: break;
    }
    check(!c.config.controllers.empty() && c.config.controllers.size() <= 2);
    check(!swarmbot::invalid_parameter(c.config.settings.controller));
    const RunConfig& cfg = c.config;
    check(!cfg.strategies.empty() && cfg.strategies.size() <= 4);
    for (ex::StrategyId s : cfg.strategies) check(valid_strategy(s));
    check(!cfg.scenarios.empty() && cfg.scenarios.size() <= 4);
    for (const ex::Scenario& sc : cfg.scenarios) {
        check(std::isfinite(sc.hill_slope_deg) && sc.hill_slope_deg >= 0.0 &&
              sc.hill_slope_deg < ex::max_hill_slope_deg);
        check(ex::hill_angle_accepted(sc.hill_angle_deg));
        check(sc.robots >= 1 && sc.robots <= ex::max_robots);
        check(std::isfinite(sc.time_limit_s) && sc.time_limit_s > 0.0 && sc.time_limit_s <= ex::max_time_limit_s);
        check(std::isfinite(sc.noise) && sc.noise >= 0.0 && sc.noise <= 1.0);
        check(!mock::validate(ex::world_params(sc, cfg.seed, cfg.settings.world)).has_value());
    }
    check(cfg.trials_per_cell >= 1 && cfg.trials_per_cell <= 1000000);
    check(c.jobs >= 1 && c.jobs <= 1024);
    check(cfg.shard_k >= 1 && cfg.shard_k <= cfg.shard_n && cfg.shard_n <= 1000000);
    std::set<std::string> outputs;
    std::size_t given = 0;
    for (const auto* o : {&c.outputs.json, &c.outputs.csv, &c.outputs.svg, &c.outputs.replay}) {
        if (!o->has_value()) continue;
        check(!(*o)->empty());
        ++given;
        std::error_code ec;
        // Absolute first: weakly_canonical leaves a path with no existing prefix ("out.json") as
        // it is, so "out.json" and "./out.json" would look like two files.
        outputs.insert(std::filesystem::weakly_canonical(std::filesystem::absolute(**o, ec), ec).string());
    }
    check(outputs.size() == given);  // no two outputs the same file
}
}  // namespace

// The scratch directory, entered for each parse_cli call only: libFuzzer itself reads and
// writes corpus and artifact paths relative to the directory it was started in.
namespace {
int scratch_fd = -1, home_fd = -1;
std::filesystem::path scratch;
void remove_scratch() {
    std::error_code ec;
    std::filesystem::remove_all(scratch, ec);
}
// FUZZ_VERBOSE=1 prints each result (for triage of a crash input run on its own).
const bool verbose = std::getenv("FUZZ_VERBOSE") != nullptr;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    char dir[] = "/tmp/fuzz_cli-XXXXXX";
    if (::mkdtemp(dir) == nullptr) {
        std::perror("fuzz_cli: scratch directory");
        std::abort();
    }
    scratch = dir;
    std::atexit(remove_scratch);  // libFuzzer ends a run with exit()
    std::ofstream(scratch / "a.json") << "{}\n";
    std::ofstream(scratch / "b.json") << "{}\n";
    std::filesystem::create_directory(scratch / "d");
    scratch_fd = ::open(dir, O_RDONLY | O_DIRECTORY);
    home_fd = ::open(".", O_RDONLY | O_DIRECTORY);
    if (scratch_fd < 0 || home_fd < 0) {
        std::perror("fuzz_cli: open directories");
        std::abort();
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> words;
    std::string word;
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            words.push_back(word);
            word.clear();
        } else {
            word.push_back(static_cast<char>(data[i]));
        }
    }
    if (size > 0) words.push_back(word);
    if (::fchdir(scratch_fd) != 0) std::abort();
    const CliResult r = parse_cli(words);  // an exception escaping here is a finding
    if (verbose) std::fprintf(stderr, "parse_cli: %s\n", r.ok() ? "ok" : r.error.message.c_str());
    if (r.ok()) {
        check_success(*r.cli);
    } else {
        check_error(r, words);
    }
    if (::fchdir(home_fd) != 0) std::abort();
    return 0;
}
