// SPDX-License-Identifier: MIT
// AtomicOutput: the target is either the whole new content or untouched; temporaries are fresh,
// exclusive and never followed through a symbolic link; special files are refused.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <memory>
#include <vector>

#include "atomic_output.hpp"
#include "file_cases.hpp"
#include "temporary_file.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_atomic_output {

using namespace swarmbot::programs;
using hc_test::read_text;
using hc_test::ScratchDir;
using programs_test::is_kind;
using programs_test::write_text;

namespace {

// Nonces handed out in order: the temporaries' names are known in advance.
NonceSource fixed_nonces(std::vector<std::uint64_t> values) {
    auto next = std::make_shared<std::size_t>(0);
    return [values, next] { return values[std::min((*next)++, values.size() - 1)]; };
}

}  // namespace

TEST_CASE("atomic output: a new file gets the whole content and nothing else is left in the directory") {
    ScratchDir d;
    const std::string big(3 * 65536 + 17, 'x');  // beyond the buffer, not a multiple of it
    AtomicOutput out(d.file("out.txt"));
    REQUIRE_FALSE(out.open());
    out.write("head ");
    out.write(big);
    out.write(" tail");
    CHECK(d.entries().size() == 1);  // the temporary only, not yet the target
    REQUIRE_FALSE(out.commit());
    CHECK(read_text(d.file("out.txt")) == "head " + big + " tail");
    CHECK(d.entries() == std::vector<std::string>{"out.txt"});
    struct stat st {};
    REQUIRE(::stat(d.file("out.txt").c_str(), &st) == 0);
    const mode_t mask = ::umask(0);
    ::umask(mask);
    CHECK((st.st_mode & 0777) == (0666 & ~mask));
}

TEST_CASE("atomic output: without a commit the old file is untouched and the temporary removed") {
    ScratchDir d;
    write_text(d.file("out.txt"), "old");
    {
        AtomicOutput out(d.file("out.txt"));
        REQUIRE_FALSE(out.open());
        out.write("new content that is never committed");
    }
    CHECK(read_text(d.file("out.txt")) == "old");
    CHECK(d.entries() == std::vector<std::string>{"out.txt"});
    AtomicOutput again(d.file("out.txt"));
    REQUIRE_FALSE(again.open());
    again.write("x");
    again.abandon();
    CHECK(again.commit().has_value());
    CHECK(read_text(d.file("out.txt")) == "old");
    CHECK(d.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("atomic output: a FIFO, a symbolic link, a directory or a device node at the target is refused, not replaced") {
    ScratchDir d;
    write_text(d.file("victim"), "victim");
    REQUIRE(::mkfifo(d.file("fifo").c_str(), 0600) == 0);
    REQUIRE(::symlink(d.file("victim").c_str(), d.file("link").c_str()) == 0);
    REQUIRE(::mkdir(d.file("dir").c_str(), 0700) == 0);
    const bool device = programs_test::make_null_device(d.file("null"));
    struct Case {
        const char* name;
        mode_t kind;
        const char* said;
    };
    std::vector<Case> cases = {{"fifo", S_IFIFO, "a FIFO"}, {"link", S_IFLNK, "a symbolic link"}, {"dir", S_IFDIR, "a directory"}};
    if (device) cases.push_back({"null", S_IFCHR, "a character device"});
    for (const Case& c : cases) {
        INFO(c.name);
        AtomicOutput out(d.file(c.name));
        const auto e = out.open();
        REQUIRE(e);
        CHECK(e->find(c.said) != std::string::npos);
        CHECK(write_file_atomically(d.file(c.name), "data").has_value());
        CHECK(is_kind(d.file(c.name), c.kind));
    }
    CHECK(read_text(d.file("victim")) == "victim");
    CHECK(programs_test::link_target(d.file("link")) == d.file("victim"));
    std::vector<std::string> left = d.entries();
    std::sort(left.begin(), left.end());
    std::vector<std::string> expected = {"dir", "fifo", "link", "victim"};
    if (device) expected.insert(expected.begin() + 3, "null");
    CHECK(left == expected);
}

TEST_CASE("atomic output: a symbolic link or a file planted at a temporary's name is neither followed nor overwritten") {
    ScratchDir d;
    write_text(d.file("victim"), "victim");
    write_text(d.file("out.json"), "old");
    const std::string first = temporary_name("out.json", 1, 255);
    const std::string second = temporary_name("out.json", 2, 255);
    const std::string third = temporary_name("out.json", 3, 255);
    REQUIRE(::symlink(d.file("victim").c_str(), d.file(first).c_str()) == 0);
    write_text(d.file(second), "someone else's");
    // The board emulator's old fixed temporary, too.
    REQUIRE(::symlink(d.file("victim").c_str(), d.file("out.json.tmp").c_str()) == 0);

    AtomicOutput out(d.file("out.json"), fixed_nonces({1, 2, 3}));
    REQUIRE_FALSE(out.open());
    out.write("new");
    REQUIRE_FALSE(out.commit());
    CHECK(read_text(d.file("out.json")) == "new");
    CHECK(read_text(d.file("victim")) == "victim");
    CHECK(programs_test::link_target(d.file(first)) == d.file("victim"));
    CHECK(read_text(d.file(second)) == "someone else's");
    CHECK_FALSE(std::filesystem::exists(d.file(third)));
}

TEST_CASE("atomic output: two writers of one path each write a whole file and the last rename wins") {
    ScratchDir d;
    write_text(d.file("out"), "old");
    const std::string a_text(200000, 'a'), b_text(100000, 'b');
    {
        AtomicOutput a(d.file("out")), b(d.file("out"));
        REQUIRE_FALSE(a.open());
        REQUIRE_FALSE(b.open());
        a.write(a_text);
        b.write(b_text);
        REQUIRE_FALSE(a.commit());
        CHECK(read_text(d.file("out")) == a_text);
        REQUIRE_FALSE(b.commit());
    }
    CHECK(read_text(d.file("out")) == b_text);
    {
        AtomicOutput a(d.file("out")), b(d.file("out"));
        REQUIRE_FALSE(a.open());
        REQUIRE_FALSE(b.open());
        a.write("lost");
        b.write("kept");
        REQUIRE_FALSE(b.commit());
        // a ends without committing (a failed run): b's file stays.
    }
    CHECK(read_text(d.file("out")) == "kept");
    CHECK(d.entries() == std::vector<std::string>{"out"});
}

TEST_CASE("atomic output: a target replaced by a FIFO while the output is written is not replaced") {
    ScratchDir d;
    write_text(d.file("out"), "old");
    AtomicOutput out(d.file("out"));
    REQUIRE_FALSE(out.open());
    out.write("new");
    REQUIRE(::unlink(d.file("out").c_str()) == 0);
    REQUIRE(::mkfifo(d.file("out").c_str(), 0600) == 0);
    const auto e = out.commit();
    REQUIRE(e);
    CHECK(e->find("became a FIFO") != std::string::npos);
    CHECK(is_kind(d.file("out"), S_IFIFO));
    CHECK(d.entries() == std::vector<std::string>{"out"});
}

TEST_CASE("atomic output: names up to the file system's limit are written, the temporary's name shortened to fit") {
    ScratchDir d;
    for (std::size_t length : {244u, 250u, 255u}) {
        const std::string name(length, 'n');
        INFO(length);
        REQUIRE_FALSE(write_file_atomically(d.file(name), "long"));
        CHECK(read_text(d.file(name)) == "long");
        REQUIRE(std::filesystem::remove(d.file(name)));
    }
    const std::string too_long(256, 'n');
    AtomicOutput out(d.file(too_long));
    CHECK(out.open().has_value());
    CHECK(d.entries().empty());
}

TEST_CASE("temporary names: a dot, the target's name cut to fit at a character boundary, 16 hex digits, .tmp") {
    CHECK(temporary_name("out.json", 0x0123456789abcdefull, 255) == ".out.json.0123456789abcdef.tmp");
    const std::string t = temporary_name(std::string(255, 'x'), 7, 255);
    CHECK(t.size() == 255);
    CHECK(t.substr(t.size() - 22) == "x.0000000000000007.tmp");
    // "é" is two bytes (C3 A9): a cut between them backs up to before the C3.
    const std::string accents = std::string(232, 'a') + "\xc3\xa9" + "zz";
    const std::string cut = temporary_name(accents, 0, 255);
    CHECK(cut.size() == 1 + 232 + 21);
    CHECK(cut.find('\xc3') == std::string::npos);
}

TEST_CASE("atomic output: a program stopped by SIGTERM while writing leaves no temporary and the old file intact") {
    ScratchDir d;
    write_text(d.file("out"), "old");
    const pid_t pid = ::fork();
    if (pid == 0) {
        remove_temporaries_on_signals();
        AtomicOutput out(d.file("out"));
        if (out.open()) ::_exit(3);
        out.write(std::string(100000, 'z'));
        ::raise(SIGTERM);
        ::_exit(4);  // not reached: the signal ends the process
    }
    int ws = 0;
    REQUIRE(::waitpid(pid, &ws, 0) == pid);
    CHECK(WIFSIGNALED(ws));
    if (WIFSIGNALED(ws)) CHECK(WTERMSIG(ws) == SIGTERM);
    CHECK(read_text(d.file("out")) == "old");
    CHECK(d.entries() == std::vector<std::string>{"out"});
}

}  // namespace programs_test_atomic_output
