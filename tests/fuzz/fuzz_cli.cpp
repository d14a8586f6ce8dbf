// SPDX-License-Identifier: MIT
// libFuzzer target: every program's command line (programs::Table and each program's rules).
// Input: the argument words after the program name, separated by NUL bytes (a real argv word
// cannot hold a NUL; every other byte, newline included, can reach the parser). A first word
// "@fault_sweep", "@evolve_self_assembly", "@sbot_firmware", "@sbot_board_emulator",
// "@sbot_monitor", "@bench_controller", "@bench_mock", "@bench_can", "@bench_hsm" or "@bench_model_parameter" sends the rest to
// that program's parser; any other input is hill_crossing's.
// Invariants, checked with __builtin_trap(): no parser throws; an error is one non-empty printable
// line that starts by naming what it is about (a row of the program's table, merge or sweep, the
// mock's scenario check, or the offending argument); a hill_crossing success satisfies every limit
// it documents (cli.cpp's table, scenario_rows.hpp), and every scenario it would run makes a valid
// mock world; another program's success holds the values its rows allow.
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

#include "bench_controller/options.hpp"
#include "cli.hpp"
#include "evolve_self_assembly/cli.hpp"
#include "fault_sweep/cli.hpp"
#include "printable.hpp"
#include "sbot_board_emulator/options.hpp"
#include "sbot_firmware/options.hpp"
#include "sbot_monitor/options.hpp"
#include "tests/experiment/bench_model_parameter_options.hpp"
#include "tests/bench/bench_hsm_options.hpp"
#include "tests/mock/bench_mock_options.hpp"
#include "tests/socketcan/bench_can_options.hpp"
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
        const std::string shown = programs::printable(w);
        named |= (!shown.empty() && names(shown)) || names("'" + shown + "'");
    }
    check(named);
}

// An error of a program other than hill_crossing: one printable line whose subject (before the
// first ": ") is a row of its table, a word given (shown printably, quoted or not) or the mock's
// scenario check.
void check_table_error(const std::string& m, const programs::Table& t, const std::vector<std::string>& words) {
    check(!m.empty());
    for (const char ch : m) check(static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f);
    const auto names = [&m](const std::string& subject) { return m.rfind(subject + ": ", 0) == 0; };
    bool named = names("scenario rejected by the mock");
    for (const programs::Flag& f : t.flags) named |= names(f.name);
    for (const std::string& w : words) {
        const std::string shown = programs::printable(w);
        named |= (!shown.empty() && names(shown)) || names("'" + shown + "'");
    }
    check(named);
}

// argv for the parsers that take main's (argc, argv).
struct Argv {
    std::vector<std::string> words;
    std::vector<const char*> ptrs;
    Argv(const char* program, const std::vector<std::string>& args) : words(args) {
        ptrs.push_back(program);
        for (const std::string& w : words) ptrs.push_back(w.c_str());
        ptrs.push_back(nullptr);
    }
    int argc() const { return static_cast<int>(ptrs.size()) - 1; }
};

template <class Result>
void check_options(const Result& r, const programs::Table& t, const std::vector<std::string>& words) {
    if (!r.help.empty()) return;
    if (!r.options) check_table_error(r.error, t, words);
}

void fuzz_other(const std::string& program, const std::vector<std::string>& args) {
    const Argv a(program.c_str() + 1, args);
    if (program == "@fault_sweep") {
        const fault_sweep::CliResult r = fault_sweep::parse_cli(args);
        if (!r.ok()) return check_table_error(r.error, fault_sweep::cli_table(), args);
        const fault_sweep::Cli& c = *r.cli;
        check(c.jobs >= 1 && c.jobs <= 1024 && c.sweep.robots >= 1 && c.sweep.trials_per_cell >= 1);
        check(c.mode != fault_sweep::Mode::soak || c.soak.trials >= 1);
    } else if (program == "@evolve_self_assembly") {
        const evolution::EvolveCliResult r = evolution::parse_cli(a.argc(), a.ptrs.data());
        if (!r.help.empty()) return;
        if (!r.cli) return check_table_error(r.error, evolution::cli_table(), args);
        const evolution::EvolutionOptions& o = r.cli->options;
        check(o.population >= 4 && o.generations >= 1 && o.jobs >= 1 && o.jobs <= 256 && r.cli->held_out >= 1);
        check(!(r.cli->evaluating && r.cli->output));
    } else if (program == "@sbot_firmware") {
        const sbot_firmware::ParseResult r = sbot_firmware::parse_options(a.argc(), a.ptrs.data());
        check_options(r, sbot_firmware::options_table(), args);
        if (r.options) check(!r.options->can.empty() && r.options->robot <= 999 && r.options->lockstep_timeout_ms >= 1);
    } else if (program == "@sbot_board_emulator") {
        const board_emulator::ParseResult r = board_emulator::parse_options(a.argc(), a.ptrs.data());
        check_options(r, board_emulator::options_table(), args);
        if (r.options) {
            check(!r.options->interfaces.empty() && r.options->scenario.robots == r.options->interfaces.size());
            check(!mock::validate(ex::world_params(r.options->scenario, r.options->seed, {})).has_value());
        }
    } else if (program == "@sbot_monitor") {
        const sbot_monitor::ParseResult r = sbot_monitor::parse_options(a.argc(), a.ptrs.data());
        check_options(r, sbot_monitor::options_table(), args);
        if (r.options) check(!r.options->interfaces.empty() && r.options->duration_s >= 0.0 && r.options->duration_s <= 86400.0);
    } else if (program == "@bench_controller") {
        const bench_controller::ParseResult r = bench_controller::parse_options(a.argc(), a.ptrs.data());
        check_options(r, bench_controller::options_table(), args);
        if (r.options) check(r.options->ticks >= 1 && r.options->ticks <= 10000000000ull);
    } else if (program == "@bench_mock") {
        const bench_mock::ParseResult r = bench_mock::parse_options(a.argc(), a.ptrs.data());
        check_options(r, bench_mock::options_table(), args);
        if (r.options) check(!r.options->sizes.empty() && r.options->robot_steps >= 1);
    } else if (program == "@bench_can") {
        const bench_can::ParseResult r = bench_can::parse_options(a.argc(), a.ptrs.data());
        check_options(r, bench_can::options_table(), args);
        if (r.options) check(r.options->ticks >= 1);
    } else if (program == "@bench_hsm") {
        const bench_hsm::ParseResult r = bench_hsm::parse_options(a.argc(), a.ptrs.data());
        check_options(r, bench_hsm::options_table(), args);
        if (r.options) check(r.options->updates >= 1 && r.options->repeat >= 1 && r.options->repeat <= 100);
    } else if (program == "@bench_model_parameter") {
        const bench_model_parameter::ParseResult r = bench_model_parameter::parse_options(a.argc(), a.ptrs.data());
        check_options(r, bench_model_parameter::options_table(), args);
        if (r.options) check(r.options->parameter != nullptr && !r.options->values.empty() && r.options->jobs >= 1);
    }
}

constexpr const char* other_programs[] = {"@fault_sweep",  "@evolve_self_assembly", "@sbot_firmware",        "@sbot_board_emulator",
                                          "@sbot_monitor", "@bench_controller",     "@bench_model_parameter", "@bench_mock",
                                          "@bench_can",    "@bench_hsm"};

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
    for (const char* program : other_programs) {
        if (words.empty() || words.front() != program) continue;
        fuzz_other(program, std::vector<std::string>(words.begin() + 1, words.end()));  // an exception escaping is a finding
        if (::fchdir(home_fd) != 0) std::abort();
        return 0;
    }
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
