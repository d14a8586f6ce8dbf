// SPDX-License-Identifier: MIT
// The run budget, end to end: a run beyond it does not start without --yes (exit 2, one line,
// nothing written), asks when stdin is a terminal and starts only on "y"; stopped by SIGTERM,
// it leaves its output's old file and no temporary.
#include <catch2/catch.hpp>

#include <stdlib.h>

#include "file_cases.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_budget {

using hc_test::read_text;
using hc_test::ScratchDir;
using programs_test::write_text;

namespace {

struct Over {
    const char* name;
    std::string exe;
    std::vector<std::string> args;  // a run far beyond the budget
};

const std::vector<Over>& over_budget() {
    static const std::vector<Over> all = {
        // The issue's: 15 s-bots x 4 x 10^6 trials x 86,400 s.
        {"hill_crossing", HILL_CROSSING_EXE, {"--robots", "15", "--trials", "1000000", "--time-limit", "86400"}},
        {"fault_sweep", FAULT_SWEEP_EXE, {"--soak", "10000000"}},
    };
    return all;
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// A pseudo-terminal: the master end for the test, the slave's descriptor for the child's stdin.
struct Terminal {
    int master = -1, slave = -1;
    Terminal() {
        master = ::posix_openpt(O_RDWR | O_NOCTTY);
        if (master >= 0 && ::grantpt(master) == 0 && ::unlockpt(master) == 0) slave = ::open(::ptsname(master), O_RDWR);
    }
    ~Terminal() {
        if (slave >= 0) ::close(slave);
        if (master >= 0) ::close(master);
    }
    bool ok() const { return slave >= 0; }
    void type(const std::string& line) const { CHECK(::write(master, line.data(), line.size()) == static_cast<ssize_t>(line.size())); }
};

}  // namespace

TEST_CASE("budget: a run beyond it without --yes and without a terminal exits 2 naming --yes, and writes nothing") {
    for (const Over& o : over_budget()) {
        ScratchDir d;
        const hc_test::Run r = hc_test::run(o.exe, plus(o.args, {"--json", d.file("out.json")}));
        INFO(o.name << ": " << r.err);
        CHECK(r.status == 2);
        CHECK(hc_test::count_lines(r.err) == 1);
        CHECK(r.err.rfind(std::string(o.name) + ": --yes: this run may take up to ", 0) == 0);
        CHECK(r.err.find("of CPU time") != std::string::npos);
        CHECK(r.err.find("of memory") != std::string::npos);
        CHECK(r.out.empty());
        CHECK(d.entries().empty());
    }
}

TEST_CASE("budget: on a terminal it asks, anything but y refuses, y starts the run, and SIGTERM then leaves the old file") {
    for (const Over& o : over_budget()) {
        INFO(o.name);
        ScratchDir d, io;
        Terminal no;
        if (!no.ok()) {
            WARN("no pseudo-terminal: the question cannot be observed");
            return;
        }
        no.type("n\n");
        const programs_test::Ended refused =
            programs_test::finish(programs_test::start(o.exe, plus(o.args, {"--json", d.file("out.json")}), io, "no", no.slave));
        INFO(refused.err);
        CHECK(refused.status == 2);
        CHECK(refused.err.find("Run it? [y/N] ") != std::string::npos);
        CHECK(refused.err.find("--yes: not confirmed; nothing was run") != std::string::npos);
        CHECK(d.entries().empty());

        write_text(d.file("out.json"), "old");
        Terminal yes;
        REQUIRE(yes.ok());
        yes.type("y\n");
        const programs_test::Child run = programs_test::start(o.exe, plus(o.args, {"--json", d.file("out.json")}), io, "yes", yes.slave);
        CHECK(programs_test::still_running_after(run, 1000));  // the run started
        ::kill(run.pid, SIGTERM);
        const programs_test::Ended stopped = programs_test::finish(run);
        CHECK(stopped.signal == SIGTERM);
        CHECK(read_text(d.file("out.json")) == "old");
        CHECK(d.entries() == std::vector<std::string>{"out.json"});  // its temporary removed
    }
}

TEST_CASE("budget: --yes starts a run beyond it at once") {
    for (const Over& o : over_budget()) {
        INFO(o.name);
        ScratchDir d, io;
        const programs_test::Child run = programs_test::start(o.exe, plus(o.args, {"--yes", "--json", d.file("out.json")}), io, "y");
        CHECK(programs_test::still_running_after(run, 500));
        ::kill(run.pid, SIGTERM);
        CHECK(programs_test::finish(run).signal == SIGTERM);
        CHECK(d.entries().empty());
    }
}

}  // namespace programs_test_budget
