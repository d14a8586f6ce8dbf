// SPDX-License-Identifier: MIT
#pragma once
// Every program's command line as one table: a row per flag (name, metavar, help, what it
// accepts and the check of its value), one parser that gives the values or a one-line error
// naming the bad argument, and --help generated from the same rows. A program's own code is
// then its table plus the rules between flags (table.error() words those errors alike).
//
// Errors: "--flag: 'value' is not valid; expected <accepts>", "--flag: missing value; expected
// ...", "--flag: given more than once; expected ...", "--x: unknown option; see P --help",
// "'x': unexpected argument; ...". Every argument is shown through printable(), so an error is
// always one line.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmbot::programs {

// What a flag's value must be: the phrase errors print after "expected", and the check.
struct Accepts {
    std::string text;
    // nullopt when the value is accepted; else the problem, e.g. "'x' is not valid".
    std::function<std::optional<std::string>(std::string_view)> check;
    bool takes_value = true;  // false: a switch, given without a value
};

enum class Interval { closed, right_open, left_open };  // [lo, hi], [lo, hi), (lo, hi]

// A decimal integer in [lo, hi], the whole text ('+' allowed, no other sign): "an integer in [lo, hi]".
Accepts integer_in(std::uint64_t lo, std::uint64_t hi);
// A finite decimal number in the interval: "a number[ of <unit>] in [lo, hi)".
Accepts number_in(double lo, double hi, Interval interval, std::string_view unit = "");
// One of the names: "one of a, b, c" (or `text` when given).
Accepts one_of(std::vector<std::string> names, std::string text = "");
// A path an output can be written to: path_to_write() in output_target.hpp.
// Comma-separated items, each accepted by `item`, none repeated unless `repeats`; `text` says what.
Accepts comma_list(std::string text, std::function<bool(std::string_view)> item, bool repeats = false);
// Any value `valid` accepts (a rule the other kinds do not express), described by `text`.
Accepts matching(std::string text, std::function<bool(std::string_view)> valid);
// A switch: no value. `text` says what giving it does.
Accepts no_value(std::string text);

// The value readers behind integer_in and number_in, for the values a table has checked.
std::optional<std::uint64_t> whole_integer(std::string_view text, std::uint64_t max);
std::optional<double> finite_number(std::string_view text);

// One row. A name without a leading '-' is a positional argument (FILE), of `command` only.
struct Flag {
    Flag(std::string name_, std::string metavar_, std::string help_, Accepts accepts_, bool repeatable_ = false,
         bool required_ = false, std::string command_ = "")
        : name(std::move(name_)), metavar(std::move(metavar_)), help(std::move(help_)), accepts(std::move(accepts_)),
          repeatable(repeatable_), required(required_), command(std::move(command_)) {}

    std::string name;
    std::string metavar;  // "N", "FILE", ...; "" for a switch
    std::string help;
    Accepts accepts;
    bool repeatable = false;  // may be given more than once (a positional: one or more)
    bool required = false;    // must be given (a positional: when its command is)
    std::string command;      // positionals: the command they follow ("": no command)
};

struct Command {
    std::string name, help;
};

struct Table {
    std::string program;   // "hill_crossing"
    std::string summary;   // first lines of --help
    std::string usage;     // after "Usage: <program> "; default "[OPTIONS]"
    std::string footer;    // last lines of --help
    std::vector<Command> commands;  // a first positional argument naming one selects it
    std::vector<Flag> flags;

    const Flag* find(std::string_view name) const;
    // "<name>: <problem>; expected <accepts>": a program's rule between flags, worded as the parser's errors.
    std::string error(std::string_view name, std::string_view problem) const;
    // "<name>: '<value>' is not valid; expected <accepts>".
    std::string invalid(std::string_view name, std::string_view value) const;
    // The --help text: summary, usage, one line per flag (metavar, help, accepts), commands, footer.
    std::string help() const;
};

// The parsed command line: each given flag's values, as given (each checked by its row).
class Values {
public:
    std::string command;  // the command given, or ""
    bool help = false;    // -h or --help was given: print table.help(), exit 0

    bool given(std::string_view name) const { return count(name) > 0; }
    std::size_t count(std::string_view name) const;
    // The value of a flag given once (the last, for a repeatable flag); "" when not given.
    const std::string& text(std::string_view name) const;
    // Every value of a flag, in order (a positional's arguments).
    const std::vector<std::string>& all(std::string_view name) const;
    // The value of an integer_in / number_in flag, or `otherwise` when not given.
    std::uint64_t integer(std::string_view name, std::uint64_t otherwise) const;
    double number(std::string_view name, double otherwise) const;

    std::map<std::string, std::vector<std::string>, std::less<>> by_name;
};

struct Parsed {
    std::optional<Values> values;
    std::string error;  // one line, no newline, when !values
    bool ok() const { return values.has_value(); }
};

// Parses the arguments after the program name; never throws on any input.
Parsed parse(const Table& table, const std::vector<std::string>& args);
Parsed parse(const Table& table, int argc, const char* const* argv);  // argv[0]: the program

// The arguments after argv[0] as strings.
std::vector<std::string> arguments(int argc, const char* const* argv);

// A program's command line read into its Options: the options, or the help to print (exit 0),
// or the one-line error (exit 2).
template <class Options>
struct ParseResult {
    std::optional<Options> options;
    std::string help;
    std::string error;
};

// parse(), then --help, then `read(values, options)`: the program's rules between flags, which
// return nullopt or the one-line error.
template <class Options, class Read>
ParseResult<Options> parse_into(const Table& table, int argc, const char* const* argv, Read read) {
    ParseResult<Options> r;
    Parsed parsed = parse(table, argc, argv);
    if (!parsed.ok()) {
        r.error = std::move(parsed.error);
    } else if (parsed.values->help) {
        r.help = table.help();
    } else {
        Options o;
        if (std::optional<std::string> e = read(*parsed.values, o)) {
            r.error = std::move(*e);
        } else {
            r.options = std::move(o);
        }
    }
    return r;
}

// main's first step: prints the help (returns 0) or "<program>: <error>" (returns 2) when there
// are no options, else nullopt.
std::optional<int> exit_before_work(const char* program, const std::string& help, const std::string& error, bool have_options);
template <class Options>
std::optional<int> exit_before_work(const char* program, const ParseResult<Options>& r) {
    return exit_before_work(program, r.help, r.error, r.options.has_value());
}

}  // namespace swarmbot::programs
