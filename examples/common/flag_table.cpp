// SPDX-License-Identifier: MIT
// CLI11 splits the arguments (--flag value, --flag=value, --, positionals); every value is taken
// as text and checked by its row here, so that each error names its flag and what it accepts.
#include "flag_table.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <system_error>

#include "comma_list.hpp"
#include "printable.hpp"
#include "swarmbot/experiment/flag_numbers.hpp"

namespace swarmbot::programs {

namespace {

// The shortest text that reads back as x: 60, 86400, 0.1.
std::string shown_number(double x) {
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    return ec == std::errc{} ? std::string(buf, end) : std::to_string(x);
}

std::optional<std::string> not_valid(std::string_view value) { return programs::quoted(value) + " is not valid"; }

bool is_positional(const Flag& f) { return !f.name.empty() && f.name[0] != '-'; }

}  // namespace

std::optional<std::uint64_t> whole_integer(std::string_view s, std::uint64_t max) { return experiment::parse_flag_integer(s, max); }

std::optional<double> finite_number(std::string_view s) { return experiment::parse_flag_number(s); }

Accepts integer_in(std::uint64_t lo, std::uint64_t hi) {
    return {"an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
            [lo, hi](std::string_view v) -> std::optional<std::string> {
                const auto n = whole_integer(v, hi);
                if (!n || *n < lo) return not_valid(v);
                return std::nullopt;
            }};
}

Accepts number_in(double lo, double hi, Interval interval, std::string_view unit) {
    const bool open_lo = interval == Interval::left_open, open_hi = interval == Interval::right_open;
    std::string text = "a number";
    if (!unit.empty()) text += " of " + std::string(unit);
    text += std::string(" in ") + (open_lo ? "(" : "[") + shown_number(lo) + ", " + shown_number(hi) + (open_hi ? ")" : "]");
    return {text, [=](std::string_view v) -> std::optional<std::string> {
                const auto x = finite_number(v);
                if (!x || *x < lo || *x > hi || (open_lo && *x == lo) || (open_hi && *x == hi)) return not_valid(v);
                return std::nullopt;
            }};
}

Accepts one_of(std::vector<std::string> names, std::string text) {
    if (text.empty()) {
        text = "one of ";
        for (std::size_t i = 0; i < names.size(); ++i) text += (i > 0 ? ", " : "") + names[i];
    }
    return {text, [names = std::move(names)](std::string_view v) -> std::optional<std::string> {
                if (std::find(names.begin(), names.end(), v) == names.end()) return not_valid(v);
                return std::nullopt;
            }};
}

Accepts comma_list(std::string text, std::function<bool(std::string_view)> item, bool repeats) {
    return {std::move(text), [item = std::move(item), repeats](std::string_view v) -> std::optional<std::string> {
                const std::vector<std::string> items = comma_items(v);
                for (std::size_t i = 0; i < items.size(); ++i) {
                    if (!item(items[i])) return not_valid(v);
                    if (!repeats && std::find(items.begin(), items.begin() + static_cast<std::ptrdiff_t>(i), items[i]) !=
                                        items.begin() + static_cast<std::ptrdiff_t>(i))
                        return programs::quoted(v) + " is not valid (" + programs::quoted(items[i]) + " twice)";
                }
                return std::nullopt;
            }};
}

Accepts matching(std::string text, std::function<bool(std::string_view)> valid) {
    return {std::move(text), [valid = std::move(valid)](std::string_view v) -> std::optional<std::string> {
                if (!valid(v)) return not_valid(v);
                return std::nullopt;
            }};
}

Accepts no_value(std::string text) { return {std::move(text), nullptr, false}; }

const Flag* Table::find(std::string_view name) const {
    for (const Flag& f : flags)
        if (f.name == name) return &f;
    return nullptr;
}

std::string Table::error(std::string_view name, std::string_view problem) const {
    const Flag* f = find(name);
    std::string line = printable(name) + ": " + printable(problem);
    return line + "; expected " + (f != nullptr ? f->accepts.text : "see " + program + " --help");
}

std::string Table::invalid(std::string_view name, std::string_view value) const {
    return error(name, programs::quoted(value) + " is not valid");
}

std::string Table::help() const {
    std::string out = summary + "\n\nUsage: " + program + " " + (usage.empty() ? "[OPTIONS]" : usage) + "\n\nOptions:\n";
    const auto row = [&out](const std::string& left, const std::string& right) {
        out += "  " + left;
        out += left.size() < 28 ? std::string(28 - left.size(), ' ') : std::string("\n") + std::string(30, ' ');
        out += right + "\n";
    };
    row("-h, --help", "print this help and exit");
    for (const Flag& f : flags) {
        if (is_positional(f)) continue;
        row(f.name + (f.metavar.empty() ? "" : " " + f.metavar), f.help + (f.required ? "; required" : "") + " (" + f.accepts.text + ")");
    }
    if (!commands.empty()) {
        out += "\nCommands:\n";
        for (const Command& c : commands) row(c.name, c.help);
    }
    bool any = false;
    for (const Flag& f : flags) {
        if (!is_positional(f)) continue;
        if (!any) out += "\nPositional arguments:\n";
        any = true;
        row(f.name + (f.repeatable ? "..." : ""), (f.command.empty() ? "" : "(" + f.command + ") ") + f.help + " (" + f.accepts.text + ")");
    }
    if (!footer.empty()) out += "\n" + footer + "\n";
    return out;
}

std::size_t Values::count(std::string_view name) const {
    const auto it = by_name.find(name);
    return it == by_name.end() ? 0 : it->second.size();
}

const std::string& Values::text(std::string_view name) const {
    static const std::string none;
    const auto it = by_name.find(name);
    return it == by_name.end() || it->second.empty() ? none : it->second.back();
}

const std::vector<std::string>& Values::all(std::string_view name) const {
    static const std::vector<std::string> none;
    const auto it = by_name.find(name);
    return it == by_name.end() ? none : it->second;
}

std::uint64_t Values::integer(std::string_view name, std::uint64_t otherwise) const {
    return given(name) ? whole_integer(text(name), UINT64_MAX).value_or(otherwise) : otherwise;
}

double Values::number(std::string_view name, double otherwise) const {
    return given(name) ? finite_number(text(name)).value_or(otherwise) : otherwise;
}

std::vector<std::string> arguments(int argc, const char* const* argv) {
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i] != nullptr ? argv[i] : "");
    return args;
}

namespace {

Parsed failed(std::string message) {
    Parsed p;
    p.error = printable(message);  // already printable: this only guarantees it
    return p;
}

bool is_help(std::string_view a) { return a == "-h" || a == "--help"; }

// The row `arg` names, as "--flag" or "--flag=value".
const Flag* named_flag(const Table& t, std::string_view arg) {
    if (arg.size() < 2 || arg[0] != '-') return nullptr;
    const std::string_view name = arg.substr(0, arg.find('='));
    const Flag* f = t.find(name);
    return f != nullptr && !is_positional(*f) ? f : nullptr;
}

// Before CLI11: a flag whose value is missing ("--trials --seed 3", "--trials" last, "--trials=")
// would take the next flag as its value; a switch given a value ("--yes=1") would be read as a count.
std::optional<std::string> missing_values(const Table& t, const std::vector<std::string>& args) {
    for (std::size_t i = 0; i < args.size() && args[i] != "--"; ++i) {
        const Flag* f = named_flag(t, args[i]);
        if (f == nullptr) continue;
        const bool inline_value = args[i].size() > f->name.size();
        if (!f->accepts.takes_value) {
            if (inline_value) return t.error(f->name, "takes no value");
            continue;
        }
        if (inline_value) {
            if (args[i].size() == f->name.size() + 1) return t.error(f->name, "missing value");
            continue;
        }
        if (i + 1 == args.size() || named_flag(t, args[i + 1]) != nullptr || is_help(args[i + 1]))
            return t.error(f->name, "missing value");
        ++i;
    }
    return std::nullopt;
}

std::string unexpected(const Table& t, const std::string& arg, std::string_view command) {
    if (!arg.empty() && arg[0] == '-') return printable(arg) + ": unknown option; see " + t.program + " --help for the accepted options";
    return programs::quoted(arg) + ": unexpected argument; " + t.program + " takes no" + (t.commands.empty() ? "" : " more") +
           " positional arguments" + (command.empty() ? "" : " after " + std::string(command)) + "; see " + t.program + " --help";
}

// The command and the positional arguments, each checked by the command's positional row.
std::optional<std::string> take_positionals(const Table& t, std::vector<std::string> pos, Values& v) {
    if (!t.commands.empty() && !pos.empty()) {
        for (const Command& c : t.commands)
            if (pos.front() == c.name) v.command = c.name;
        if (!v.command.empty()) pos.erase(pos.begin());
    }
    const Flag* row = nullptr;
    for (const Flag& f : t.flags)
        if (is_positional(f) && f.command == v.command) row = &f;
    if (row == nullptr) {
        if (!pos.empty()) return unexpected(t, pos.front(), v.command);
        return std::nullopt;
    }
    if (pos.size() > 1 && !row->repeatable) return unexpected(t, pos[1], v.command);
    if (pos.empty() && row->required) return t.error(row->name, "required");
    for (const std::string& p : pos)
        if (row->accepts.check)
            if (auto problem = row->accepts.check(p)) return t.error(row->name, *problem);
    if (!pos.empty()) v.by_name[row->name] = std::move(pos);
    return std::nullopt;
}

// Each row's values: given at most once unless repeatable, each accepted, the required given.
std::optional<std::string> check_rows(const Table& t, const Values& v) {
    for (const Flag& f : t.flags) {
        if (is_positional(f)) continue;
        if (v.count(f.name) > 1 && !f.repeatable) return t.error(f.name, "given more than once");
        if (f.required && !v.given(f.name)) return t.error(f.name, "required");
        if (!f.accepts.check) continue;
        for (const std::string& value : v.all(f.name))
            if (auto problem = f.accepts.check(value)) return t.error(f.name, *problem);
    }
    return std::nullopt;
}

}  // namespace

Parsed parse(const Table& t, const std::vector<std::string>& args) {
    for (const std::string& a : args) {
        if (a == "--") break;
        if (is_help(a)) {
            Parsed p;
            p.values.emplace().help = true;
            return p;
        }
    }
    if (auto e = missing_values(t, args)) return failed(*e);

    CLI::App app{t.summary, t.program};
    app.set_help_flag();
    std::map<std::string, std::vector<std::string>> values;
    std::map<std::string, CLI::Option*> switches;
    for (const Flag& f : t.flags) {
        if (is_positional(f)) continue;
        if (f.accepts.takes_value) {
            app.add_option(f.name, values[f.name])
                ->expected(1)
                ->allow_extra_args(false)  // one value per occurrence: what follows is the next argument
                ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
        } else {
            switches[f.name] = app.add_flag(f.name);
        }
    }
    std::vector<std::string> positionals;
    app.add_option("positionals", positionals)->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);

    std::vector<std::string> storage{t.program};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        const std::vector<std::string> extras = app.remaining(true);
        if (!extras.empty()) return failed(unexpected(t, extras.front(), ""));
        return failed(printable(e.what()) + "; see " + t.program + " --help");
    } catch (const std::exception& e) {
        return failed(printable(e.what()) + "; see " + t.program + " --help");
    }

    Values v;
    for (auto& [name, list] : values)
        if (!list.empty()) v.by_name[name] = std::move(list);
    for (const auto& [name, opt] : switches)
        if (opt->count() > 0) v.by_name[name] = std::vector<std::string>(opt->count(), "");
    if (auto e = take_positionals(t, std::move(positionals), v)) return failed(*e);
    if (auto e = check_rows(t, v)) return failed(*e);
    Parsed p;
    p.values = std::move(v);
    return p;
}

Parsed parse(const Table& t, int argc, const char* const* argv) { return parse(t, arguments(argc, argv)); }

std::optional<int> exit_before_work(const char* program, const std::string& help, const std::string& error, bool have_options) {
    if (!help.empty()) {
        std::fputs(help.c_str(), stdout);
        return 0;
    }
    if (!have_options) {
        std::fprintf(stderr, "%s: %s\n", program, error.c_str());
        return 2;
    }
    return std::nullopt;
}

}  // namespace swarmbot::programs
