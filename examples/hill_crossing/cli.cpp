// SPDX-License-Identifier: MIT
// hill_crossing's command line: its flag table (programs::Table, which checks each value and
// words every error) and the rules between its flags and forms (merge, ablate, sweep, --print-fsm,
// the lists).
#include "cli.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>
#include <system_error>

#include "comma_list.hpp"
#include "flag_table.hpp"
#include "output_target.hpp"
#include "json_io.hpp"
#include "ordered_runs.hpp"
#include "printable.hpp"
#include "scenario_rows.hpp"
#include "swarmbot/experiment/parameter_json.hpp"

namespace swarmbot::hill_crossing {

namespace {

namespace fs = std::filesystem;
using programs::Flag;
namespace rows = programs::scenario_rows;

constexpr std::size_t max_trials = 1000000;
constexpr std::size_t max_jobs = 1024;
constexpr std::size_t max_shards = 1000000;

bool shard_accepted(std::string_view s) {
    const auto slash = s.find('/');
    if (slash == std::string_view::npos) return false;
    const auto k = ex::parse_flag_integer(s.substr(0, slash), max_shards);
    const auto n = ex::parse_flag_integer(s.substr(slash + 1), max_shards);
    return k && n && *k >= 1 && *k <= *n;
}

bool any_text(std::string_view) { return true; }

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

Flag refinement_row(const char* name, const char* help) {
    return {name, "NAMES", help,
            programs::matching("refinement names, comma-separated, or all (hill_crossing --list-refinements)", any_text)};
}

programs::Table make_table() {
    programs::Table t;
    t.program = "hill_crossing";
    t.summary = "hill_crossing: the study's comparison of four self-assembly strategies crossing a hill,\n"
                "on the kinematic mock, for the study's controller and the refined one.";
    t.usage = "[merge|ablate|sweep] [OPTIONS]";
    t.footer = footer();
    t.commands = {{"merge", "combine --json files of the shards of one run into one file"},
                  {"ablate", "measure each refinement: paired trials with and without it"},
                  {"sweep", "run once per value of a parameter (the calibration command)"}};
    const programs::Accepts output = programs::path_to_write();
    t.flags = {
        rows::strategy("strategy to run; default all", {"all"}),
        rows::hill_slope("hill slope, 0 = flat; default 0"),
        rows::hill_angle("ridge orientation, 0 = met straight on; default 0"),
        rows::robots("s-bots per trial; default 3"),
        {"--robots-sweep", "N,N,...", "run the scenarios once per group size",
         programs::comma_list("group sizes, comma-separated, each an integer in [1, 1000]",
                              [](std::string_view s) { return ex::parse_flag_integer(s, ex::max_robots).value_or(0) >= 1; })},
        {"--trials", "N", "trials per strategy and scenario; default 20", programs::integer_in(1, max_trials)},
        rows::seed("base seed: trial i uses S + i; default 1"),
        rows::time_limit("simulated time limit per trial; default 600"),
        {"--jobs", "N", "trials run in parallel; default the number of cores", programs::integer_in(1, max_jobs)},
        {"--shard", "K/N", "run only the K-th of N disjoint slices of the trial list",
         programs::matching("K/N with integers 1 <= K <= N <= 1000000", shard_accepted)},
        {"--json", "FILE", "write config, trials and summary as JSON (merge: the merged output)", output},
        {"--csv", "FILE", "write one row per trial as CSV", output},
        {"--svg", "FILE", "write success-rate bars and completion-time box plots as SVG", output},
        {"--replay", "FILE.html", "write an animated replay of the first trial", output},
        rows::noise("sensor noise level; default 0"),
        {"--print-fsm", "STRATEGY", "print the strategy's state machine and exit", rows::strategy("").accepts},
        {"--format", "FORMAT", "output format of --print-fsm (default dot) and the lists (default text)",
         programs::one_of({"dot", "mermaid", "text", "markdown"},
                          "dot or mermaid (--print-fsm); text or markdown (--list-parameters, --list-refinements)")},
        {"--controller", "NAME", "which controller family runs; default both",
         programs::one_of({"study", "refined", "both"}, "one of study, refined, both (--print-fsm: study or refined)")},
        refinement_row("--without", "the refined controller without these refinements"),
        refinement_row("--only", "the study's controller plus just these refinements (ablate: measure just these)"),
        {"--set", "NAME=VALUE", "set a parameter; repeatable, after --params",
         programs::matching("NAME=VALUE with a NAME of hill_crossing --list-parameters, VALUE in its range (its unit may follow)",
                            any_text),
         true},
        {"--params", "FILE.json", "set parameters from a file, before --set",
         programs::matching("a JSON file of {\"NAME\": number, ...} or a --json file of a run", any_text)},
        {"--list-refinements", "", "list every refinement and exit", programs::no_value("no value")},
        {"--list-parameters", "", "list every parameter and exit", programs::no_value("no value")},
        {"--yes", "", "run even if the run may take beyond the budget (see below)",
         programs::no_value("no value: run even beyond the budget of 1e8 robot-seconds (see docs/outputs.md)")},
        {"FILE", "", "shard files written by --json",
         programs::Accepts{"one or more --json files of one run (merge FILE... --json OUT)",
                           [](std::string_view f) -> std::optional<std::string> {
                               std::error_code ec;
                               if (fs::is_regular_file(std::string(f), ec)) return std::nullopt;
                               return programs::quoted(f) + " is not a readable file";
                           }},
         true, true, "merge"},
        {"NAME=VALUES", "", "a parameter and comma-separated values",
         programs::matching("a parameter of --list-parameters and comma-separated values (sweep NAME=V1,V2,...)", any_text), false,
         true, "sweep"},
    };
    return t;
}

}  // namespace

const programs::Table& cli_table() {
    static const programs::Table t = make_table();
    return t;
}

namespace {

const programs::Table& table() { return cli_table(); }

CliResult error_result(const std::string& message) {
    CliResult r;
    r.error.message = message;
    return r;
}
CliResult fail(std::string_view flag, std::string_view problem) { return error_result(table().error(flag, problem)); }
CliResult bad_value(std::string_view flag, std::string_view value) { return error_result(table().invalid(flag, value)); }

// The options that print something and exit, with the two that choose what they print; every
// other option of the table is a run's (what merge, --print-fsm and the lists do not accept).
constexpr std::initializer_list<const char*> print_flags = {"--print-fsm", "--format", "--controller", "--list-refinements",
                                                            "--list-parameters"};

// The first of `flags` given, or nullptr.
const char* first_given(const programs::Values& v, std::initializer_list<const char*> flags) {
    for (const char* f : flags)
        if (v.given(f)) return f;
    return nullptr;
}
// The first run option given (in table order), or nullptr; `except` is not counted.
const char* first_run_flag(const programs::Values& v, std::string_view except = {}) {
    for (const programs::Flag& f : table().flags) {
        const bool print_flag = std::find(print_flags.begin(), print_flags.end(), f.name) != print_flags.end();
        if (f.name.starts_with("--") && !print_flag && f.name != except && v.given(f.name)) return f.name.c_str();
    }
    return nullptr;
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
            error = table().error(flag, programs::quoted(name) + " is not a refinement");
            return std::nullopt;
        }
    }
    return set;
}

// --controller, --without, --only of a run.
std::optional<std::string> parse_controllers(const programs::Values& v, RunConfig& cfg) {
    if (v.given("--without") && v.given("--only")) return table().error("--only", "not accepted with --without");
    const std::string& family = v.text("--controller");
    const bool study = family != "refined", refined = family != "study";
    Refinements on = Refinements::all();
    std::string error;
    for (const char* flag : {"--without", "--only"}) {
        if (!v.given(flag)) continue;
        if (!refined) return table().error(flag, "not accepted with --controller study (it changes the refined controller)");
        const auto set = parse_refinement_names(flag, v.text(flag), error);
        if (!set) return error;
        on = std::string_view(flag) == "--without" ? Refinements::from_bits(Refinements::all().bits() & ~set->bits()) : *set;
    }
    cfg.controllers.clear();
    if (study) cfg.controllers.push_back(ex::ControllerSpec::study());
    if (refined) cfg.controllers.push_back(ex::ControllerSpec::refined(on));
    return std::nullopt;
}

// --params FILE, then every --set NAME=VALUE, then the mock's checks on every scenario's world.
std::optional<std::string> parse_settings(const programs::Values& v, RunConfig& cfg) {
    if (v.given("--params")) {
        const std::string& path = v.text("--params");
        std::ifstream in(path, std::ios::binary);
        if (!in) return table().error("--params", programs::quoted(path) + " cannot be read");
        std::ostringstream text;
        text << in.rdbuf();
        const json doc = json::parse(text.str(), nullptr, false);
        if (doc.is_discarded()) return table().error("--params", programs::quoted(path) + " is not valid JSON");
        if (auto e = ex::parameters_from_json(doc, cfg.settings)) return "--params: " + programs::printable(*e);
    }
    for (const std::string& assignment : v.all("--set")) {
        if (auto e = ex::apply_setting(cfg.settings, assignment)) return "--set: " + programs::printable(*e);
    }
    for (const ex::Scenario& sc : cfg.scenarios) {
        if (auto e = ex::check_world_settings(cfg.settings, sc, cfg.seed)) return "--set: " + *e + "; expected a consistent model";
    }
    return std::nullopt;
}

// Each scenario once per group size of --robots-sweep (checked by its row), size-major (the
// findings table's column order).
std::vector<ex::Scenario> sized_scenarios(const std::vector<ex::Scenario>& scenarios, const std::string& sizes) {
    std::vector<ex::Scenario> out;
    for (const std::string& n : programs::comma_items(sizes)) {
        for (ex::Scenario sc : scenarios) {
            sc.robots = static_cast<std::size_t>(ex::parse_flag_integer(n, ex::max_robots).value_or(1));
            out.push_back(sc);
        }
    }
    return out;
}

// The scenario flags, --trials, --seed, --jobs and --shard of a run (each value checked by its row).
std::optional<std::string> parse_trials(const programs::Values& v, Cli& c, const std::vector<ex::Scenario>& default_scenarios) {
    RunConfig& cfg = c.config;
    if (v.given("--strategy") && v.text("--strategy") != "all") {
        cfg.strategies = {*ex::parse_strategy(v.text("--strategy"))};
    } else {
        cfg.strategies.assign(std::begin(ex::all_strategies), std::end(ex::all_strategies));
    }
    ex::Scenario one{};  // defaults: flat, angle 0, 3 s-bots
    programs::apply_scenario_rows(v, one);
    const bool single = v.given("--hill-slope") || v.given("--hill-angle") || v.given("--robots");
    cfg.scenarios = single ? std::vector<ex::Scenario>{one} : default_scenarios;
    if (v.given("--robots-sweep")) {
        if (v.given("--robots")) return table().error("--robots-sweep", "not accepted with --robots");
        cfg.scenarios = sized_scenarios(cfg.scenarios, v.text("--robots-sweep"));
    }
    for (ex::Scenario& sc : cfg.scenarios) {
        sc.time_limit_s = v.number("--time-limit", sc.time_limit_s);
        sc.noise = v.number("--noise", sc.noise);
    }
    cfg.trials_per_cell = static_cast<std::size_t>(v.integer("--trials", ex::default_trials_per_cell));
    cfg.seed = v.integer("--seed", cfg.seed);
    c.jobs = static_cast<std::size_t>(v.integer("--jobs", programs::default_jobs()));
    if (v.given("--shard")) {
        const std::string& shard = v.text("--shard");
        const auto slash = shard.find('/');
        cfg.shard_k = static_cast<std::size_t>(*ex::parse_flag_integer(std::string_view(shard).substr(0, slash), max_shards));
        cfg.shard_n = static_cast<std::size_t>(*ex::parse_flag_integer(std::string_view(shard).substr(slash + 1), max_shards));
    }
    // Every scenario must make a valid mock world (e.g. the s-bots must fit in the start zone).
    const char* robots_flag = v.given("--robots-sweep") ? "--robots-sweep" : "--robots";
    for (const ex::Scenario& sc : cfg.scenarios) {
        if (auto e = ex::check_scenario_world(sc, cfg.seed, {}, robots_flag)) return *e;
    }
    return std::nullopt;
}

// Output files (each checked writable by its row): no two the same file.
std::optional<std::string> parse_outputs(const programs::Values& v, Cli& c) {
    const std::pair<const char*, std::optional<std::string>*> outs[] = {
        {"--json", &c.outputs.json}, {"--csv", &c.outputs.csv}, {"--svg", &c.outputs.svg}, {"--replay", &c.outputs.replay}};
    std::vector<std::pair<const char*, fs::path>> seen;
    for (const auto& [flag, target] : outs) {
        if (!v.given(flag)) continue;
        const std::string& path = v.text(flag);
        std::error_code ec;
        // Absolute first: weakly_canonical leaves a path none of whose prefixes exists as it is,
        // so "--json out.json --csv ./out.json" would pass as two files.
        const fs::path canon = fs::weakly_canonical(fs::absolute(path, ec), ec);
        for (const auto& [other_flag, other] : seen)
            if (canon == other) return table().error(flag, "same file as " + std::string(other_flag));
        seen.emplace_back(flag, canon);
        *target = path;
    }
    return std::nullopt;
}

CliResult parse_merge(const programs::Values& v) {
    if (const char* flag = first_run_flag(v, "--json")) return fail(flag, "not accepted with merge (merge takes FILE... --json OUT)");
    if (const char* flag = first_given(v, print_flags))
        return fail(flag, "not accepted with merge");
    if (!v.given("--json")) return fail("--json", "required with merge (the merged output)");
    Cli c;
    c.mode = Mode::merge;
    c.merge_inputs = v.all("FILE");
    c.merge_output = v.text("--json");
    return CliResult{c, {}};
}

CliResult parse_print_fsm(const programs::Values& v) {
    if (const char* flag = first_run_flag(v))
        return fail(flag, "not accepted with --print-fsm (it prints a diagram and runs nothing)");
    if (const char* flag = first_given(v, {"--list-refinements", "--list-parameters"}))
        return fail(flag, "not accepted with --print-fsm");
    Cli c;
    c.mode = Mode::print_fsm;
    c.fsm_strategy = *ex::parse_strategy(v.text("--print-fsm"));
    if (v.given("--controller")) {
        auto f = ex::parse_family(v.text("--controller"));
        if (!f) return fail("--controller", programs::quoted(v.text("--controller")) + " is not valid with --print-fsm (study or refined)");
        c.fsm_family = *f;
    }
    const std::string& format = v.text("--format");
    if (format == "text" || format == "markdown") return bad_value("--format", format);
    c.fsm_format = format == "mermaid" ? FsmFormat::mermaid : FsmFormat::dot;
    return CliResult{c, {}};
}

CliResult parse_list(const programs::Values& v) {
    if (v.given("--list-refinements") && v.given("--list-parameters"))
        return fail("--list-parameters", "not accepted with --list-refinements");
    const char* which = v.given("--list-refinements") ? "--list-refinements" : "--list-parameters";
    if (const char* flag = first_run_flag(v))
        return fail(flag, std::string("not accepted with ") + which + " (it lists and runs nothing)");
    if (const char* flag = first_given(v, {"--controller"})) return fail(flag, std::string("not accepted with ") + which);
    Cli c;
    c.mode = v.given("--list-refinements") ? Mode::list_refinements : Mode::list_parameters;
    const std::string& format = v.text("--format");
    if (format == "dot" || format == "mermaid") return bad_value("--format", format);
    c.list_format = format == "markdown" ? ListFormat::markdown : ListFormat::text;
    return CliResult{c, {}};
}

// sweep's NAME=V1,V2,...: the parameter must exist; each value is checked by --set's rules.
std::optional<std::string> parse_sweep(const programs::Values& v, Cli& c) {
    const std::string& arg = v.text("NAME=VALUES");
    const auto eq = arg.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
        return table().error("NAME=VALUES", programs::quoted(arg) + " is not NAME=V1,V2,...");
    c.sweep_parameter = arg.substr(0, eq);
    const ex::SettingRef ref = ex::find_setting(c.sweep_parameter);
    if (!ref.found()) return table().error("NAME=VALUES", programs::quoted(c.sweep_parameter) + " is not a parameter");
    for (const std::string& value : programs::comma_items(std::string_view(arg).substr(eq + 1))) {
        c.sweep_values.push_back(value);
        ex::Settings probe = c.config.settings;
        if (auto e = ex::set_parameter(probe, ref, c.sweep_values.back())) return "sweep: " + programs::printable(*e);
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

// The flags a form refuses: ablate runs its own pairs of controllers; sweep writes its own table.
std::optional<std::string> refused_by_form(const programs::Values& v, Mode mode) {
    if (mode == Mode::ablate) {
        if (const char* flag = first_given(v, {"--controller", "--without", "--shard", "--csv", "--svg", "--replay"}))
            return table().error(flag, "not accepted with ablate (it runs its own pairs of controllers)");
    }
    if (mode == Mode::sweep) {
        if (const char* flag = first_given(v, {"--shard", "--csv", "--svg", "--replay"}))
            return table().error(flag, "not accepted with sweep");
    }
    return std::nullopt;
}

// A run, ablate or sweep.
CliResult parse_run(const programs::Values& v, Mode mode) {
    Cli c;
    c.mode = mode;
    c.yes = v.given("--yes");
    if (auto e = refused_by_form(v, mode)) return error_result(*e);
    const bool ablating = mode == Mode::ablate;
    const std::vector<ex::Scenario> defaults =
        ablating ? steep_cells() : std::vector<ex::Scenario>(std::begin(ex::default_scenarios), std::end(ex::default_scenarios));
    if (auto e = parse_trials(v, c, defaults)) return error_result(*e);
    if (ablating) {
        c.ablated = Refinements::all();
        std::string error;
        if (v.given("--only")) {
            const auto set = parse_refinement_names("--only", v.text("--only"), error);
            if (!set) return error_result(error);
            c.ablated = *set;
        }
    } else if (auto e = parse_controllers(v, c.config)) {
        return error_result(*e);
    }
    if (auto e = parse_settings(v, c.config)) return error_result(*e);
    if (mode == Mode::sweep) {
        if (auto e = parse_sweep(v, c)) return error_result(*e);
    }
    if (auto e = parse_outputs(v, c)) return error_result(*e);
    return CliResult{c, {}};
}

}  // namespace

CliResult parse_cli(const std::vector<std::string>& args) {
    const programs::Parsed parsed = programs::parse(table(), args);
    if (!parsed.ok()) return error_result(parsed.error);
    const programs::Values& v = *parsed.values;
    if (v.help) {
        Cli c;
        c.mode = Mode::help;
        c.help = table().help();
        return CliResult{c, {}};
    }
    if (v.command == "merge") return parse_merge(v);
    if (v.given("--print-fsm")) return parse_print_fsm(v);
    if (v.given("--list-refinements") || v.given("--list-parameters")) return parse_list(v);
    if (v.given("--format")) return fail("--format", "only with --print-fsm, --list-parameters or --list-refinements");
    return parse_run(v, v.command == "ablate" ? Mode::ablate : v.command == "sweep" ? Mode::sweep : Mode::run);
}

CliResult parse_cli(int argc, const char* const* argv) { return parse_cli(programs::arguments(argc, argv)); }

}  // namespace swarmbot::hill_crossing
