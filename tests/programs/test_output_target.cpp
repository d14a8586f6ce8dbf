// SPDX-License-Identifier: MIT
// output_target_problem: what is refused before a program does any work, and that the check
// itself leaves nothing behind.
#include <catch2/catch.hpp>

#include <limits.h>

#include <vector>

#include "file_cases.hpp"
#include "output_target.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace programs_test_output_target {

using swarmbot::programs::output_target_problem;
using hc_test::ScratchDir;

namespace {
std::string problem(const std::string& path) {
    const auto p = output_target_problem(path);
    return p ? *p : std::string();
}
}  // namespace

TEST_CASE("output target: a new or regular file in an existing directory is accepted and nothing is left behind") {
    ScratchDir d;
    CHECK(problem(d.file("new.json")).empty());
    programs_test::write_text(d.file("old.json"), "old");
    CHECK(problem(d.file("old.json")).empty());
    CHECK(hc_test::read_text(d.file("old.json")) == "old");
    CHECK(d.entries() == std::vector<std::string>{"old.json"});
}

TEST_CASE("output target: paths that name no file, or no existing directory, are refused with the reason") {
    ScratchDir d;
    programs_test::write_text(d.file("file"), "x");
    CHECK(problem("") == "empty path");
    CHECK(problem(d.file("dir/")).find("names a directory") != std::string::npos);
    CHECK(problem(d.file(".")).find("names a directory") != std::string::npos);
    CHECK(problem(d.file("..")).find("names a directory") != std::string::npos);
    CHECK(problem(d.file("missing/out.json")).find("is not an existing directory") != std::string::npos);
    CHECK(problem(d.file("file/out.json")).find("is not an existing directory") != std::string::npos);
    CHECK(problem(std::string(PATH_MAX, 'p')).find("longer than the system's") != std::string::npos);
    // Control characters in a name are shown as \xNN: the error stays one line.
    CHECK(problem(d.file("no\ndir/x")).find("no\\x0adir") != std::string::npos);
}

TEST_CASE("output target: special files and symbolic links are refused, naming what they are") {
    ScratchDir d;
    programs_test::write_text(d.file("victim"), "victim");
    REQUIRE(::mkfifo(d.file("fifo").c_str(), 0600) == 0);  // opening it would block: never opened
    REQUIRE(::symlink(d.file("victim").c_str(), d.file("link").c_str()) == 0);
    REQUIRE(::symlink(d.path.c_str(), d.file("dirlink").c_str()) == 0);
    CHECK(problem(d.file("fifo")).find("is a FIFO, not a regular file") != std::string::npos);
    CHECK(problem(d.file("link")).find("is a symbolic link, not a regular file") != std::string::npos);
    CHECK(problem(d.file("dirlink")).find("is a symbolic link, not a regular file") != std::string::npos);
    CHECK(problem(d.path.string()).find("is a directory") != std::string::npos);
    if (programs_test::make_null_device(d.file("null")))
        CHECK(problem(d.file("null")).find("is a character device, not a regular file") != std::string::npos);
    // The system's own /dev/null, which renaming over would remove for everyone.
    CHECK(problem("/dev/null").find("is a character device, not a regular file") != std::string::npos);
    CHECK(programs_test::is_kind("/dev/null", S_IFCHR));
}

TEST_CASE("output target: a name longer than the directory takes is refused up front, up to it accepted") {
    ScratchDir d;
    CHECK(problem(d.file(std::string(255, 'n'))).empty());
    CHECK(problem(d.file(std::string(244, 'n'))).empty());
    CHECK(problem(d.file(std::string(256, 'n'))).find("file name of 256 bytes is longer than the 255") !=
          std::string::npos);
    CHECK(d.entries().empty());
}

TEST_CASE("output target: a read-only file or directory is refused (not for root, whom permissions do not stop)") {
    if (::geteuid() == 0) {
        WARN("running as root: permission refusals cannot be observed");
        return;
    }
    ScratchDir d;
    programs_test::write_text(d.file("ro"), "x");
    REQUIRE(::chmod(d.file("ro").c_str(), 0444) == 0);
    CHECK(problem(d.file("ro")).find("is not writable") != std::string::npos);
    REQUIRE(::mkdir(d.file("rodir").c_str(), 0555) == 0);
    CHECK(problem(d.file("rodir/x")).find("cannot create files in") != std::string::npos);
}

}  // namespace programs_test_output_target
