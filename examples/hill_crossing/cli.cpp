// SPDX-License-Identifier: MIT
// hill_crossing's command line. CLI11 splits the arguments into flags and values; every value
// is taken as text and checked here, so that each error names its flag and the accepted range
// in one line (CLI11's own messages do neither consistently).
#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <limits>
#include <string_view>
#include <system_error>
#include <thread>

#include "comma_list.hpp"
#include "json_io.hpp"
#include "output_target.hpp"
#include "printable.hpp"
#include "swarmbot/experiment/parameter_json.hpp"
#include "swarmbot/experiment/scenario_flags.hpp"

namespace swarmbot::hill_crossing {

namespace {

namespace fs = std::filesystem;

// What each flag accepts, as printed in errors and --help.
struct Accepts {
    const char* flag;
    const char* what;
};
constexpr Accepts accepted[] = {
    {"--strategy", "one of independent, basic, preemptive, coordination, all"},
    {"--hill-slope", "a number of degrees in [0, 60)"},
    {"--hill-angle", "a number of degrees in [-360, 360], the ridge not within 5 deg of parallel to the start->light axis"},
    {"--robots", "an integer in [1, 1000]"},
    {"--robots-sweep", "group sizes, comma-separated, each an integer in [1, 1000]"},
    {"--trials", "an integer in [1, 1000000]"},
    {"--seed", "an integer in [0, 18446744073709551615]"},
    {"--time-limit", "a number of seconds in (0, 86400]"},
    {"--jobs", "an integer in [1, 1024]"},
    {"--shard", "K/N with integers 1 <= K <= N <= 1000000"},
    {"--json", "a writable path of a new or regular file"},
    {"--csv", "a writable path of a new or regular file"},
    {"--svg", "a writable path of a new or regular file"},
    {"--replay", "a writable path of a new or regular file"},
    {"--noise", "a number in [0, 1]"},
    {"--print-fsm", "one of independent, basic, preemptive, coordination"},
    {"--format", "dot or mermaid (--print-fsm); text or markdown (--list-parameters, --list-refinements)"},
    {"--controller", "one of study, refined, both (--print-fsm: study or refined)"},
    {"--without", "refinement names, comma-separated, or all (hill_crossing --list-refinements)"},
    {"--only", "refinement names, comma-separated, or all (hill_crossing --list-refinements)"},
    {"--set", "NAME=VALUE with a NAME of hill_crossing --list-parameters, VALUE in its range (its unit may follow)"},
    {"--params", "a JSON file of {\"NAME\": number, ...} or a --json file of a run"},
    {"FILE", "one or more --json files of one run (merge FILE... --json OUT)"},
    {"NAME=VALUES", "a parameter of --list-parameters and comma-separated values (sweep NAME=V1,V2,...)"},
    {"--yes", "no value: run even beyond the budget of 1e8 robot-seconds (see docs/outputs.md)"},
};
constexpr std::size_t max_trials = 1000000;
constexpr std::size_t max_jobs = 1024;
constexpr std::size_t max_shards = 1000000;

const char* accepts(std::string_view flag) {
    for (const Accepts& a : accepted)
        if (flag == a.flag) return a.what;
    return "see hill_crossing --help";
}

}  // namespace

// Found by fuzz_cli: an argument holding a newline or a carriage return, echoed as it is, made
// a two-line error (or one that overwrites itself on a terminal). Control bytes are shown as
// \xNN (programs::printable) so that every error stays the one line the interface promises.
std::string printable_argument(std::string_view text) { return programs::printable(text); }

std::string in_quotes(std::string_view text) { return programs::quoted(text); }

namespace {

CliResult fail(std::string_view flag, const std::string& problem) {
    CliResult r;
    r.error.message = std::string(flag) + ": " + problem + "; expected " + accepts(flag);
    return r;
}
CliResult bad_value(std::string_view flag, const std::string& value) {
    return fail(flag, in_quotes(value) + " is not valid");
}

std::optional<std::string> check_output_path(const std::string& flag, const std::string& path) {
    if (auto problem = programs::output_target_problem(path))
        return flag + ": " + *problem + "; expected " + accepts(flag);
    return std::nullopt;
}

// The flag a CLI11 parse error is about: the longest known flag named in its message.
std::string flag_in(const std::string& message) {
    std::string best;
    for (const Accepts& a : accepted) {
        const std::string f = a.flag;
        const auto at = message.find(f);
        if (at == std::string::npos) continue;
        const auto after = at + f.size();
        const bool whole = after == message.size() || !(std::isalnum(static_cast<unsigned char>(message[after])) ||
                                                        message[after] == '-');
        if (whole && f.size() > best.size()) best = f;
    }
    return best;
}

// `extras`: the arguments CLI11 left over (App::remaining), in order.
CliResult from_parse_error(const CLI::ParseError& e, const std::vector<std::string>& extras) {
    const std::string what = e.what();
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
        // Found by fuzz_cli: the first extra was cut out of CLI11's message ("The following
        // argument was not expected: X Y") up to a space, so an argument holding a space was
        // named by its first word only. CLI11 keeps the extras as they were given: use them.
        std::string first;
        if (!extras.empty()) {
            first = extras.front();
        } else {
            first = what.substr(what.find(": ") == std::string::npos ? 0 : what.find(": ") + 2);
            first = first.substr(0, first.find(' '));
        }
        CliResult r;
        if (!first.empty() && first[0] == '-') {
            r.error.message =
                printable_argument(first) + ": unknown option; see hill_crossing --help for the accepted options";
        } else {
            r.error.message = in_quotes(first) + ": unexpected argument; hill_crossing takes no positional arguments "
                              "(except after merge); see hill_crossing --help";
        }
        return r;
    }
    const std::string flag = flag_in(what);
    if (flag.empty()) {
        CliResult r;
        r.error.message = printable_argument(what) + "; see hill_crossing --help";
        return r;
    }
    if (dynamic_cast<const CLI::RequiredError*>(&e) != nullptr) return fail(flag, "required");
    if (what.find("At Most") != std::string::npos) return fail(flag, "given more than once");
    return fail(flag, "missing value");
}

struct Values {
    std::string strategy, hill_slope, hill_angle, robots, robots_sweep, trials, seed, time_limit, jobs, shard, json, csv, svg,
        replay, noise, print_fsm, format, merge_json, controller, without, only, params;
    std::vector<std::string> merge_files, sets, sweep_args;
    bool list_refinements = false, list_parameters = false, yes = false;
};

const char* footer() {
    return "Without --hill-slope, --hill-angle or --robots it runs the default matrix: the strategies chosen\n"
           "(default all four) x {flat; 10 deg hill; 30 deg hill met straight on (angle 0); 30 deg hill met\n"
           "obliquely (angle 60)} x --trials (default 20) trials x 3 s-bots, for both controllers: the study's\n"
           "(its controller text, literally) and the refined one (the study's plus our refinements, see\n"
           "--list-refinements). With any scenario flag it runs that one scenario (defaults: slope 0, angle 0,\n"
           "3 s-bots); --robots-sweep N,N,... runs them once per group size instead. Trial i of each cell uses\n"
           "seed S + i, so results do not depend on --jobs or --shard, and both controllers meet the same\n"
           "starting positions. A trial succeeds when every s-bot is inside the target zone (a disc around the\n"
           "light that holds a line of the whole group: 0.3 m for up to 3 s-bots, 0.12 m more per s-bot beyond)\n"
           "before the time limit (default 600 s of simulated time); it fails when an s-bot topples\n"
           "(\"toppled\") or at the limit (\"timeout\").\n"
           "\n"
           "--json and --csv are written to a temporary file as the trials end, --svg and --replay at the end;\n"
           "each is renamed into place only when complete, so no partial file is ever left. An output that\n"
           "exists and is not a regular file (a device, a FIFO, a symbolic link) is refused. A run that may take\n"
           "more than 1e8 robot-seconds of simulated time (trials x s-bots x time limit) needs --yes, or an\n"
           "answer on the terminal.\n"
           "Exit status: 0 success, 1 an output could not be written, 2 bad command line or input file.\n"
           "\n"
           "Other forms:\n"
           "  hill_crossing merge FILE... --json OUT      combine --json files of the shards of one run\n"
           "  hill_crossing ablate [run flags]             each refinement's effect: the refined controller\n"
           "                                              without it, the study's with only it (paired trials;\n"
           "                                              default: the steep cells, 20 trials)\n"
           "  hill_crossing sweep NAME=V1,V2,... [run flags]   the run once per value of a parameter\n"
           "  hill_crossing --print-fsm STRATEGY [--controller study|refined] [--format dot|mermaid]\n"
           "  hill_crossing --list-refinements [--format text|markdown]\n"
           "  hill_crossing --list-parameters [--format text|markdown]   every parameter, unit, value, source";
}

}  // namespace

std::size_t default_jobs() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : n;
}

namespace {

// The options of the main form; subcommands fall through to them (ablate, sweep).
struct Options {
    CLI::Option *strategy, *slope, *angle, *robots, *robots_sweep, *trials, *seed, *time, *jobs, *shard, *json, *csv, *svg, *replay, *noise,
        *fsm, *format, *controller, *without, *only, *set, *params, *list_refinements, *list_parameters, *yes;
};

void add_options(CLI::App& app, Values& v, Options& o) {
    auto text = [&](const char* flag, std::string& target, const char* type, const char* help) {
        return app.add_option(flag, target, std::string(help) + " (" + accepts(flag) + ")")->type_name(type);
    };
    o.strategy = text("--strategy", v.strategy, "NAME", "strategy to run; default all");
    o.slope = text("--hill-slope", v.hill_slope, "DEG", "hill slope, 0 = flat; default 0");
    o.angle = text("--hill-angle", v.hill_angle, "DEG", "ridge orientation, 0 = met straight on; default 0");
    o.robots = text("--robots", v.robots, "N", "s-bots per trial; default 3");
    o.robots_sweep = text("--robots-sweep", v.robots_sweep, "N,N,...", "run the scenarios once per group size");
    o.trials = text("--trials", v.trials, "N", "trials per strategy and scenario; default 20");
    o.seed = text("--seed", v.seed, "S", "base seed: trial i uses S + i; default 1");
    o.time = text("--time-limit", v.time_limit, "SECONDS", "simulated time limit per trial; default 600");
    o.jobs = text("--jobs", v.jobs, "N", "trials run in parallel; default the number of cores");
    o.shard = text("--shard", v.shard, "K/N", "run only the K-th of N disjoint slices of the trial list");
    o.json = text("--json", v.json, "FILE", "write config, trials and summary as JSON");
    o.csv = text("--csv", v.csv, "FILE", "write one row per trial as CSV");
    o.svg = text("--svg", v.svg, "FILE", "write success-rate bars and completion-time box plots as SVG");
    o.replay = text("--replay", v.replay, "FILE.html", "write an animated replay of the first trial");
    o.noise = text("--noise", v.noise, "LEVEL", "sensor noise level; default 0");
    o.fsm = text("--print-fsm", v.print_fsm, "STRATEGY", "print the strategy's state machine and exit");
    o.format = text("--format", v.format, "FORMAT", "output format of --print-fsm (default dot) and the lists (default text)");
    o.controller = text("--controller", v.controller, "NAME", "which controller family runs; default both");
    o.without = text("--without", v.without, "NAMES", "the refined controller without these refinements");
    o.only = text("--only", v.only, "NAMES", "the study's controller plus just these refinements (ablate: measure just these)");
    o.set = app.add_option("--set", v.sets, std::string("set a parameter; repeatable, after --params (") + accepts("--set") + ")")
                ->type_name("NAME=VALUE")
                ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    o.params = text("--params", v.params, "FILE.json", "set parameters from a file, before --set");
    o.list_refinements = app.add_flag("--list-refinements", v.list_refinements, "list every refinement and exit");
    o.list_parameters = app.add_flag("--list-parameters", v.list_parameters, "list every parameter and exit");
    o.yes = app.add_flag("--yes", v.yes, "run even if the run may take beyond the budget (see below)");
}

// Every option of a run (what merge, --print-fsm and the lists do not accept).
std::vector<std::pair<CLI::Option*, const char*>> run_flags(const Options& o) {
    return {{o.strategy, "--strategy"}, {o.slope, "--hill-slope"}, {o.angle, "--hill-angle"}, {o.robots, "--robots"},
            {o.robots_sweep, "--robots-sweep"}, {o.trials, "--trials"},     {o.seed, "--seed"},        {o.time, "--time-limit"},  {o.jobs, "--jobs"},
            {o.shard, "--shard"},       {o.json, "--json"},        {o.csv, "--csv"},          {o.svg, "--svg"},
            {o.replay, "--replay"},     {o.noise, "--noise"},      {o.without, "--without"},  {o.only, "--only"},
            {o.set, "--set"},           {o.params, "--params"},    {o.yes, "--yes"}};
}

CliResult error_result(const std::string& message) {
    CliResult r;
    r.error.message = message;
    return r;
}

// Refinement names, comma-separated; nullopt names the first unknown one in `error`.
std::optional<Refinements> parse_refinement_names(std::string_view flag, const std::string& list, std::string& error) {
    Refinements set;
    for (const std::string& name : programs::comma_items(list)) {
        Refinement r{};
        if (name == "all") {
            set = Refinements::all();
        } else if (parse_refinement(name, r)) {
            set = set.with(r);
        } else {
            error = fail(flag, in_quotes(name) + " is not a refinement").error.message;
            return std::nullopt;
        }
    }
    return set;
}

// --controller, --without, --only of a run.
std::optional<std::string> parse_controllers(const Values& v, const Options& o, RunConfig& cfg) {
    if (o.without->count() > 0 && o.only->count() > 0) return fail("--only", "not accepted with --without").error.message;
    bool study = true, refined = true;
    if (o.controller->count() > 0) {
        if (v.controller == "study") {
            refined = false;
        } else if (v.controller == "refined") {
            study = false;
        } else if (v.controller != "both") {
            return bad_value("--controller", v.controller).error.message;
        }
    }
    Refinements on = Refinements::all();
    std::string error;
    for (auto [opt, flag, list] : {std::tuple{o.without, "--without", &v.without}, std::tuple{o.only, "--only", &v.only}}) {
        if (opt->count() == 0) continue;
        if (!refined) return fail(flag, "not accepted with --controller study (it changes the refined controller)").error.message;
        const auto set = parse_refinement_names(flag, *list, error);
        if (!set) return error;
        on = std::string_view(flag) == "--without" ? Refinements::from_bits(Refinements::all().bits() & ~set->bits()) : *set;
    }
    cfg.controllers.clear();
    if (study) cfg.controllers.push_back(ex::ControllerSpec::study());
    if (refined) cfg.controllers.push_back(ex::ControllerSpec::refined(on));
    return std::nullopt;
}

// --params FILE, then every --set NAME=VALUE, then the mock's checks on every scenario's world.
std::optional<std::string> parse_settings(const Values& v, const Options& o, RunConfig& cfg) {
    if (o.params->count() > 0) {
        std::ifstream in(v.params, std::ios::binary);
        if (!in) return fail("--params", in_quotes(v.params) + " cannot be read").error.message;
        std::ostringstream text;
        text << in.rdbuf();
        const json doc = json::parse(text.str(), nullptr, false);
        if (doc.is_discarded()) return fail("--params", in_quotes(v.params) + " is not valid JSON").error.message;
        if (auto e = ex::parameters_from_json(doc, cfg.settings)) return "--params: " + printable_argument(*e);
    }
    for (const std::string& assignment : v.sets) {
        if (auto e = ex::apply_setting(cfg.settings, assignment)) return "--set: " + printable_argument(*e);
    }
    for (const ex::Scenario& sc : cfg.scenarios) {
        if (auto e = ex::check_world_settings(cfg.settings, sc, cfg.seed)) return "--set: " + *e + "; expected a consistent model";
    }
    return std::nullopt;
}

// --robots-sweep's list: group sizes in [1, max_robots], comma-separated, none repeated.
std::optional<std::vector<std::size_t>> parse_group_sizes(const std::string& text) {
    std::vector<std::size_t> sizes;
    for (const std::string& item : programs::comma_items(text)) {
        const auto n = ex::parse_flag_integer(item, ex::max_robots);
        if (!n || *n < 1 || std::find(sizes.begin(), sizes.end(), *n) != sizes.end()) return std::nullopt;
        sizes.push_back(static_cast<std::size_t>(*n));
    }
    return sizes;
}

// Each scenario once per group size, size-major (the findings table's column order).
std::vector<ex::Scenario> sized_scenarios(const std::vector<ex::Scenario>& scenarios, const std::vector<std::size_t>& sizes) {
    std::vector<ex::Scenario> out;
    for (std::size_t n : sizes) {
        for (ex::Scenario sc : scenarios) {
            sc.robots = n;
            out.push_back(sc);
        }
    }
    return out;
}

// The scenario flags, --trials, --seed, --jobs and --shard of a run.
std::optional<std::string> parse_trials(const Values& v, const Options& o, Cli& c,
                                        const std::vector<ex::Scenario>& default_scenarios, std::size_t default_trials) {
    RunConfig& cfg = c.config;
    if (o.strategy->count() > 0 && v.strategy != "all") {
        auto s = ex::parse_strategy(v.strategy);
        if (!s) return bad_value("--strategy", v.strategy).error.message;
        cfg.strategies = {*s};
    } else {
        cfg.strategies.assign(std::begin(ex::all_strategies), std::end(ex::all_strategies));
    }
    ex::Scenario one{};  // defaults: flat, angle 0, 3 s-bots
    if (o.slope->count() > 0) {
        auto x = ex::parse_flag_number(v.hill_slope);
        if (!x || *x < 0.0 || *x >= ex::max_hill_slope_deg) return bad_value("--hill-slope", v.hill_slope).error.message;
        one.hill_slope_deg = *x;
    }
    if (o.angle->count() > 0) {
        auto x = ex::parse_flag_number(v.hill_angle);
        if (!x || !ex::hill_angle_accepted(*x)) return bad_value("--hill-angle", v.hill_angle).error.message;
        one.hill_angle_deg = *x;
    }
    if (o.robots->count() > 0) {
        auto n = ex::parse_flag_integer(v.robots, ex::max_robots);
        if (!n || *n < 1) return bad_value("--robots", v.robots).error.message;
        one.robots = static_cast<std::size_t>(*n);
    }
    cfg.scenarios = o.slope->count() + o.angle->count() + o.robots->count() > 0 ? std::vector<ex::Scenario>{one} : default_scenarios;
    if (o.robots_sweep->count() > 0) {
        if (o.robots->count() > 0) return fail("--robots-sweep", "not accepted with --robots").error.message;
        const auto sizes = parse_group_sizes(v.robots_sweep);
        if (!sizes) return bad_value("--robots-sweep", v.robots_sweep).error.message;
        cfg.scenarios = sized_scenarios(cfg.scenarios, *sizes);
    }
    if (o.time->count() > 0) {
        auto x = ex::parse_flag_number(v.time_limit);
        if (!x || !(*x > 0.0) || *x > ex::max_time_limit_s) return bad_value("--time-limit", v.time_limit).error.message;
        for (ex::Scenario& sc : cfg.scenarios) sc.time_limit_s = *x;
    }
    if (o.noise->count() > 0) {
        auto x = ex::parse_flag_number(v.noise);
        if (!x || *x < 0.0 || *x > 1.0) return bad_value("--noise", v.noise).error.message;
        for (ex::Scenario& sc : cfg.scenarios) sc.noise = *x;
    }
    cfg.trials_per_cell = default_trials;
    if (o.trials->count() > 0) {
        auto n = ex::parse_flag_integer(v.trials, max_trials);
        if (!n || *n < 1) return bad_value("--trials", v.trials).error.message;
        cfg.trials_per_cell = static_cast<std::size_t>(*n);
    }
    if (o.seed->count() > 0) {
        auto n = ex::parse_flag_integer(v.seed, std::numeric_limits<std::uint64_t>::max());
        if (!n) return bad_value("--seed", v.seed).error.message;
        cfg.seed = *n;
    }
    c.jobs = default_jobs();
    if (o.jobs->count() > 0) {
        auto n = ex::parse_flag_integer(v.jobs, max_jobs);
        if (!n || *n < 1) return bad_value("--jobs", v.jobs).error.message;
        c.jobs = static_cast<std::size_t>(*n);
    }
    if (o.shard->count() > 0) {
        const auto slash = v.shard.find('/');
        if (slash == std::string::npos) return bad_value("--shard", v.shard).error.message;
        auto k = ex::parse_flag_integer(std::string_view(v.shard).substr(0, slash), max_shards);
        auto n = ex::parse_flag_integer(std::string_view(v.shard).substr(slash + 1), max_shards);
        if (!k || !n || *k < 1 || *n < 1 || *k > *n) return bad_value("--shard", v.shard).error.message;
        cfg.shard_k = static_cast<std::size_t>(*k);
        cfg.shard_n = static_cast<std::size_t>(*n);
    }
    // Every scenario must make a valid mock world (e.g. the s-bots must fit in the start zone).
    const char* robots_flag = o.robots_sweep->count() > 0 ? "--robots-sweep" : "--robots";
    for (const ex::Scenario& sc : cfg.scenarios) {
        if (auto e = ex::check_scenario_world(sc, cfg.seed, {}, robots_flag)) return *e;
    }
    return std::nullopt;
}

// Output files: each writable, no two the same file.
std::optional<std::string> parse_outputs(Values& v, const Options& o, Cli& c) {
    const std::vector<std::tuple<const char*, std::string*, CLI::Option*, std::optional<std::string>*>> outs = {
        {"--json", &v.json, o.json, &c.outputs.json},
        {"--csv", &v.csv, o.csv, &c.outputs.csv},
        {"--svg", &v.svg, o.svg, &c.outputs.svg},
        {"--replay", &v.replay, o.replay, &c.outputs.replay}};
    std::vector<std::pair<const char*, fs::path>> seen;
    for (const auto& [flag, path, opt, target] : outs) {
        if (opt->count() == 0) continue;
        if (auto e = check_output_path(flag, *path)) return *e;
        std::error_code ec;
        // Absolute first: weakly_canonical leaves a path none of whose prefixes exists as it is,
        // so "--json out.json --csv ./out.json" would pass as two files.
        const fs::path canon = fs::weakly_canonical(fs::absolute(*path, ec), ec);
        for (const auto& [other_flag, other] : seen)
            if (canon == other) return fail(flag, "same file as " + std::string(other_flag)).error.message;
        seen.emplace_back(flag, canon);
        *target = *path;
    }
    return std::nullopt;
}

CliResult parse_merge(const Values& v, const Options& o) {
    for (auto [opt, flag] : run_flags(o))
        if (opt->count() > 0) return fail(flag, "not accepted before merge (merge takes FILE... --json OUT)");
    for (auto [opt, flag] : {std::pair{o.fsm, "--print-fsm"}, std::pair{o.format, "--format"}, std::pair{o.controller, "--controller"}})
        if (opt->count() > 0) return fail(flag, "not accepted with merge");
    if (auto e = check_output_path("--json", v.merge_json)) return error_result(*e);
    for (const std::string& f : v.merge_files) {
        std::error_code ec;
        if (!fs::is_regular_file(f, ec))
            return error_result("merge: " + in_quotes(f) + " is not a readable file; expected --json files of one run");
    }
    Cli c;
    c.mode = Mode::merge;
    c.merge_inputs = v.merge_files;
    c.merge_output = v.merge_json;
    return CliResult{c, {}};
}

CliResult parse_print_fsm(const Values& v, const Options& o) {
    for (auto [opt, flag] : run_flags(o))
        if (opt->count() > 0) return fail(flag, "not accepted with --print-fsm (it prints a diagram and runs nothing)");
    Cli c;
    c.mode = Mode::print_fsm;
    auto s = ex::parse_strategy(v.print_fsm);
    if (!s) return bad_value("--print-fsm", v.print_fsm);
    c.fsm_strategy = *s;
    if (o.controller->count() > 0) {
        auto f = ex::parse_family(v.controller);
        if (!f) return fail("--controller", in_quotes(v.controller) + " is not valid with --print-fsm (study or refined)");
        c.fsm_family = *f;
    }
    if (o.format->count() > 0) {
        if (v.format == "dot") {
            c.fsm_format = FsmFormat::dot;
        } else if (v.format == "mermaid") {
            c.fsm_format = FsmFormat::mermaid;
        } else {
            return bad_value("--format", v.format);
        }
    }
    return CliResult{c, {}};
}

CliResult parse_list(const Values& v, const Options& o) {
    if (o.list_refinements->count() > 0 && o.list_parameters->count() > 0)
        return fail("--list-parameters", "not accepted with --list-refinements");
    const char* which = o.list_refinements->count() > 0 ? "--list-refinements" : "--list-parameters";
    for (auto [opt, flag] : run_flags(o))
        if (opt->count() > 0) return fail(flag, std::string("not accepted with ") + which + " (it lists and runs nothing)");
    for (auto [opt, flag] : {std::pair{o.fsm, "--print-fsm"}, std::pair{o.controller, "--controller"}})
        if (opt->count() > 0) return fail(flag, std::string("not accepted with ") + which);
    Cli c;
    c.mode = o.list_refinements->count() > 0 ? Mode::list_refinements : Mode::list_parameters;
    if (o.format->count() > 0) {
        if (v.format == "text") {
            c.list_format = ListFormat::text;
        } else if (v.format == "markdown") {
            c.list_format = ListFormat::markdown;
        } else {
            return bad_value("--format", v.format);
        }
    }
    return CliResult{c, {}};
}

// sweep's NAME=V1,V2,...: the parameter must exist; each value is checked by --set's rules.
std::optional<std::string> parse_sweep(const Values& v, Cli& c) {
    if (v.sweep_args.size() != 1) return fail("NAME=VALUES", "sweep takes one NAME=V1,V2,...").error.message;
    const std::string& arg = v.sweep_args.front();
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
        return fail("NAME=VALUES", in_quotes(arg) + " is not NAME=V1,V2,...").error.message;
    c.sweep_parameter = arg.substr(0, eq);
    const ex::SettingRef ref = ex::find_setting(c.sweep_parameter);
    if (!ref.found()) return fail("NAME=VALUES", in_quotes(c.sweep_parameter) + " is not a parameter").error.message;
    for (const std::string& value : programs::comma_items(std::string_view(arg).substr(eq + 1))) {
        c.sweep_values.push_back(value);
        ex::Settings probe = c.config.settings;
        if (auto e = ex::set_parameter(probe, ref, c.sweep_values.back())) return "sweep: " + printable_argument(*e);
        for (const ex::Scenario& sc : c.config.scenarios) {
            if (auto e = ex::check_world_settings(probe, sc, c.config.seed)) return "sweep: " + *e + "; expected a consistent model";
        }
    }
    return std::nullopt;
}

// The steep cells of the default matrix: what ablate measures unless scenario flags say otherwise.
std::vector<ex::Scenario> steep_cells() {
    std::vector<ex::Scenario> out;
    for (const ex::Scenario& sc : ex::default_scenarios)
        if (sc.hill_slope_deg >= 30.0) out.push_back(sc);
    return out;
}

}  // namespace

CliResult parse_cli(const std::vector<std::string>& args) {
    Values v;
    CLI::App app{"hill_crossing: the study's comparison of four self-assembly strategies crossing a hill,\n"
                 "on the kinematic mock, for the study's controller and the refined one.",
                 "hill_crossing"};
    app.footer(footer());
    app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::Throw);
    Options o{};
    add_options(app, v, o);

    CLI::App* merge = app.add_subcommand("merge", "Combine --json files of the shards of one run into one file");
    merge->add_option("FILE", v.merge_files, "shard files written by --json")->required()->expected(1, -1);
    merge->add_option("--json", v.merge_json, "merged output (a writable file path)")->type_name("OUT")->required();
    CLI::App* ablate = app.add_subcommand("ablate", "Measure each refinement: paired trials with and without it")->fallthrough();
    CLI::App* sweep = app.add_subcommand("sweep", "Run once per value of a parameter (the calibration command)")->fallthrough();
    sweep->add_option("NAME=VALUES", v.sweep_args, "a parameter and comma-separated values")->required()->expected(1, -1);
    app.require_subcommand(0, 1);

    // A flag whose value is missing ("--trials --seed 3", or "--trials" last): CLI11 would take
    // the next flag as the value and then complain about the wrong argument, so catch it here.
    for (std::size_t i = 0; i < args.size(); ++i) {
        const auto is_flag = [](const std::string& a) {
            if (a == "-h" || a == "--help" || a == "--list-refinements" || a == "--list-parameters" || a == "--yes") return true;
            for (const Accepts& x : accepted)
                if (a == x.flag || a.rfind(std::string(x.flag) + "=", 0) == 0) return true;
            return false;
        };
        for (const Accepts& x : accepted) {
            if (x.flag[0] != '-' || args[i] != x.flag || std::string_view(x.flag) == "--yes") continue;
            if (i + 1 == args.size() || is_flag(args[i + 1])) return fail(x.flag, "missing value");
        }
    }

    std::vector<std::string> storage{"hill_crossing"};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());

    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::CallForHelp&) {
        Cli c;
        c.mode = Mode::help;
        c.help = merge->parsed() ? merge->help() : ablate->parsed() ? ablate->help() : sweep->parsed() ? sweep->help() : app.help();
        return CliResult{c, {}};
    } catch (const CLI::CallForAllHelp&) {
        Cli c;
        c.mode = Mode::help;
        c.help = app.help("", CLI::AppFormatMode::All);
        return CliResult{c, {}};
    } catch (const CLI::ParseError& e) {
        return from_parse_error(e, app.remaining(true));
    }

    if (merge->parsed()) return parse_merge(v, o);
    if (o.fsm->count() > 0) return parse_print_fsm(v, o);
    if (o.list_refinements->count() > 0 || o.list_parameters->count() > 0) return parse_list(v, o);
    if (o.format->count() > 0) return fail("--format", "only with --print-fsm, --list-parameters or --list-refinements");

    Cli c;
    c.mode = ablate->parsed() ? Mode::ablate : sweep->parsed() ? Mode::sweep : Mode::run;
    c.yes = v.yes;
    if (c.mode == Mode::ablate) {
        for (auto [opt, flag] : {std::pair{o.controller, "--controller"}, std::pair{o.without, "--without"},
                                 std::pair{o.shard, "--shard"}, std::pair{o.csv, "--csv"}, std::pair{o.svg, "--svg"},
                                 std::pair{o.replay, "--replay"}})
            if (opt->count() > 0) return fail(flag, "not accepted with ablate (it runs its own pairs of controllers)");
    }
    if (c.mode == Mode::sweep) {
        for (auto [opt, flag] : {std::pair{o.shard, "--shard"}, std::pair{o.csv, "--csv"}, std::pair{o.svg, "--svg"},
                                 std::pair{o.replay, "--replay"}})
            if (opt->count() > 0) return fail(flag, "not accepted with sweep");
    }
    const bool ablating = c.mode == Mode::ablate;
    const std::vector<ex::Scenario> defaults =
        ablating ? steep_cells() : std::vector<ex::Scenario>(std::begin(ex::default_scenarios), std::end(ex::default_scenarios));
    if (auto e = parse_trials(v, o, c, defaults, ex::default_trials_per_cell)) return error_result(*e);
    if (ablating) {
        c.ablated = Refinements::all();
        std::string error;
        if (o.only->count() > 0) {
            const auto set = parse_refinement_names("--only", v.only, error);
            if (!set) return error_result(error);
            c.ablated = *set;
        }
    } else if (auto e = parse_controllers(v, o, c.config)) {
        return error_result(*e);
    }
    if (auto e = parse_settings(v, o, c.config)) return error_result(*e);
    if (c.mode == Mode::sweep) {
        if (auto e = parse_sweep(v, c)) return error_result(*e);
    }
    if (auto e = parse_outputs(v, o, c)) return error_result(*e);
    return CliResult{c, {}};
}

}  // namespace swarmbot::hill_crossing
