// SPDX-License-Identifier: MIT
// The programs' output files under hostile conditions, end to end: hill_crossing --json,
// fault_sweep --json and evolve_self_assembly --output each given a device node, a FIFO, a
// symbolic link, a directory, an over-long name; a symbolic link planted at the fixed
// temporary name the board emulator used; two writers on one path; stdout on /dev/full. Each
// asserts the exit status and that the old file (or the planted one) is intact. (The full disk
// is full_filesystem.sh; the unpredictable temporary names are in test_atomic_output.cpp.)
#include <catch2/catch.hpp>

#include <limits.h>

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "file_cases.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_file_cases {

using hc_test::read_text;
using hc_test::ScratchDir;
using programs_test::is_kind;
using programs_test::write_text;

namespace {

struct Program {
    const char* name;
    std::string exe;
    std::vector<std::string> quick;  // a short run
    const char* flag;                // the output flag
    int output_failed;               // exit status when an output cannot be written
    // Whether `text` is a complete output of the program.
    bool (*complete)(const std::string& text);
};

bool complete_json(const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    return !j.is_discarded() && j.contains("config") && j.contains("trials");
}
bool complete_header(const std::string& text) {
    return text.rfind("// SPDX-License-Identifier: MIT\n#pragma once", 0) == 0 && text.find("PerceptronWeights") != std::string::npos &&
           text.size() > 100 && text.back() == '\n';
}

const std::vector<Program>& programs() {
    static const std::vector<Program> all = {
        {"hill_crossing", HILL_CROSSING_EXE, {"--strategy", "basic", "--trials", "1", "--time-limit", "5", "--jobs", "1"},
         "--json", 1, complete_json},
        {"fault_sweep", FAULT_SWEEP_EXE, {"--strategy", "basic", "--trials", "1", "--jobs", "2"}, "--json", 3, complete_json},
        {"evolve_self_assembly", EVOLVE_EXE,
         {"--generations", "1", "--population", "4", "--configurations", "1", "--validation", "1", "--jobs", "2"},
         "--output", 1, complete_header},
    };
    return all;
}

std::vector<std::string> with_output(const Program& p, const std::string& path, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = p.quick;
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back(p.flag);
    args.push_back(path);
    return args;
}

std::vector<std::string> sorted_entries(const ScratchDir& d) {
    std::vector<std::string> e = d.entries();
    std::sort(e.begin(), e.end());
    return e;
}

// A refusal before any work: exit 2, one line naming the flag, nothing on stdout.
void check_refused(const Program& p, const hc_test::Run& r, const std::string& why) {
    INFO(p.name << " stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(hc_test::count_lines(r.err) == 1);
    CHECK(r.err.rfind(std::string(p.name) + ": " + p.flag + ": ", 0) == 0);
    CHECK(r.err.find(why) != std::string::npos);
    CHECK(r.out.empty());
}

}  // namespace

TEST_CASE("file cases: a FIFO, a symbolic link, a directory or a device node as the output is refused up front") {
    for (const Program& p : programs()) {
        ScratchDir d;
        write_text(d.file("victim"), "victim");
        REQUIRE(::mkfifo(d.file("fifo").c_str(), 0600) == 0);
        REQUIRE(::symlink(d.file("victim").c_str(), d.file("link").c_str()) == 0);
        REQUIRE(::mkdir(d.file("dir").c_str(), 0700) == 0);
        check_refused(p, hc_test::run(p.exe, with_output(p, d.file("fifo"))), "is a FIFO, not a regular file");
        check_refused(p, hc_test::run(p.exe, with_output(p, d.file("link"))), "is a symbolic link, not a regular file");
        check_refused(p, hc_test::run(p.exe, with_output(p, d.file("dir"))), "is a directory");
        std::vector<std::string> expected = {"dir", "fifo", "link", "victim"};
        if (programs_test::make_null_device(d.file("null"))) {
            check_refused(p, hc_test::run(p.exe, with_output(p, d.file("null"))), "is a character device, not a regular file");
            CHECK(is_kind(d.file("null"), S_IFCHR));
            expected.insert(expected.begin() + 3, "null");
        }
        CHECK(is_kind(d.file("fifo"), S_IFIFO));
        CHECK(programs_test::link_target(d.file("link")) == d.file("victim"));
        CHECK(read_text(d.file("victim")) == "victim");
        CHECK(sorted_entries(d) == expected);
    }
    // The system's /dev/null, only where a program that regressed could not harm it: as root,
    // --json /dev/null used to replace it with a regular file for the whole machine (the
    // device node made above stands for it then).
    if (::geteuid() != 0) {
        for (const Program& p : programs())
            check_refused(p, hc_test::run(p.exe, with_output(p, "/dev/null")), "is a character device, not a regular file");
        CHECK(is_kind("/dev/null", S_IFCHR));
    }
}

TEST_CASE("file cases: names up to the directory's limit are written, longer ones and over-long paths are refused up front") {
    for (const Program& p : programs()) {
        ScratchDir d;
        for (std::size_t length : {256u, 300u}) check_refused(p, hc_test::run(p.exe, with_output(p, d.file(std::string(length, 'n')))),
                                                              "bytes is longer than the 255");
        check_refused(p, hc_test::run(p.exe, with_output(p, std::string(PATH_MAX + 10, 'p'))), "longer than the system's");
        CHECK(d.entries().empty());
    }
    // 244-255 characters passed the old check and failed after all the trials (the temporary's
    // name was longer): now written.
    const Program& hc = programs().front();
    ScratchDir d;
    for (std::size_t length : {244u, 255u}) {
        const std::string name(length, 'n');
        const hc_test::Run r = hc_test::run(hc.exe, with_output(hc, d.file(name)));
        INFO(length << ": " << r.err);
        CHECK(r.status == 0);
        CHECK(complete_json(read_text(d.file(name))));
    }
    CHECK(d.entries().size() == 2);
}

TEST_CASE("file cases: a symbolic link planted at the old fixed temporary name is neither followed nor removed") {
    for (const Program& p : programs()) {
        ScratchDir d;
        write_text(d.file("victim"), "victim");
        write_text(d.file("out"), "old");
        REQUIRE(::symlink(d.file("victim").c_str(), d.file("out.tmp").c_str()) == 0);
        const hc_test::Run r = hc_test::run(p.exe, with_output(p, d.file("out")));
        INFO(p.name << ": " << r.err);
        CHECK(r.status == 0);
        CHECK(p.complete(read_text(d.file("out"))));
        CHECK(read_text(d.file("victim")) == "victim");
        CHECK(programs_test::link_target(d.file("out.tmp")) == d.file("victim"));
        CHECK(sorted_entries(d) == std::vector<std::string>{"out", "out.tmp", "victim"});
    }
}

TEST_CASE("file cases: two writers on one path both succeed and leave one of their whole outputs, nothing else") {
    for (const Program& p : programs()) {
        ScratchDir d, io;
        write_text(d.file("out"), "old");
        const programs_test::Child a = programs_test::start(p.exe, with_output(p, d.file("out"), {"--seed", "1"}), io, "a");
        const programs_test::Child b = programs_test::start(p.exe, with_output(p, d.file("out"), {"--seed", "2"}), io, "b");
        const programs_test::Ended ea = programs_test::finish(a), eb = programs_test::finish(b);
        INFO(p.name << ": " << ea.err << eb.err);
        CHECK(ea.status == 0);
        CHECK(eb.status == 0);
        const std::string text = read_text(d.file("out"));
        CHECK(p.complete(text));
        CHECK(d.entries() == std::vector<std::string>{"out"});
    }
}

TEST_CASE("file cases: standard output on /dev/full is a failure named in one line, and the output file is still whole") {
    for (const Program& p : programs()) {
        ScratchDir d, io;
        write_text(d.file("out"), "old");
        const int full = ::open("/dev/full", O_WRONLY);
        REQUIRE(full >= 0);
        // stdout on /dev/full: start() takes stdin only, so run through a shell-free dup.
        const pid_t pid = ::fork();
        if (pid == 0) {
            ::dup2(full, 1);
            const int e = ::open(io.file("err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
            ::dup2(e, 2);
            std::vector<std::string> storage{p.exe};
            for (const std::string& a : with_output(p, d.file("out"))) storage.push_back(a);
            std::vector<char*> argv;
            for (std::string& s : storage) argv.push_back(s.data());
            argv.push_back(nullptr);
            ::execv(p.exe.c_str(), argv.data());
            ::_exit(127);
        }
        ::close(full);
        int ws = 0;
        REQUIRE(::waitpid(pid, &ws, 0) == pid);
        const std::string err = read_text(io.file("err"));
        INFO(p.name << ": " << err);
        REQUIRE(WIFEXITED(ws));
        CHECK(WEXITSTATUS(ws) == p.output_failed);
        CHECK(err == std::string(p.name) + ": cannot write standard output: No space left on device\n");
        CHECK(p.complete(read_text(d.file("out"))));
        CHECK(d.entries() == std::vector<std::string>{"out"});
    }
}

TEST_CASE("file cases: evolve_self_assembly refuses an empty --output instead of silently writing nothing") {
    const Program& evolve = programs().back();
    check_refused(evolve, hc_test::run(evolve.exe, with_output(evolve, "")), "empty path");
}

}  // namespace programs_test_file_cases
