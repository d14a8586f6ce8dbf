// SPDX-License-Identifier: MIT
#include "output_target.hpp"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "printable.hpp"
#include "temporary_file.hpp"

namespace swarmbot::programs {

namespace {

std::string with_reason(std::string what, int err) {
    what += " (";
    what += std::strerror(err);
    what += ')';
    return what;
}

// Closes a directory descriptor on every return path.
struct Directory {
    int fd = -1;
    ~Directory() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::optional<std::string> split_output_target(const std::string& path, OutputTarget& out) {
    if (path.empty()) return std::string("empty path");
    if (path.size() >= PATH_MAX) return "path of " + std::to_string(path.size()) + " bytes is longer than the system's " +
                                        std::to_string(PATH_MAX - 1);
    const auto slash = path.rfind('/');
    OutputTarget t;
    t.name = slash == std::string::npos ? path : path.substr(slash + 1);
    t.directory = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    if (t.name.empty() || t.name == "." || t.name == "..") return quoted(path) + " names a directory, not a file";
    out = std::move(t);
    return std::nullopt;
}

const char* file_kind(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISLNK(mode)) return "a symbolic link";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISREG(mode)) return "a regular file";
    return "a special file";
}

std::size_t max_name_bytes(int dirfd) {
    const long n = ::fpathconf(dirfd, _PC_NAME_MAX);
    return n > 0 ? static_cast<std::size_t>(n) : NAME_MAX;
}

std::optional<std::string> output_target_problem(const std::string& path) {
    OutputTarget t;
    if (auto e = split_output_target(path, t)) return e;
    Directory dir;
    dir.fd = ::open(t.directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir.fd < 0) {
        if (errno == ENOENT || errno == ENOTDIR) return quoted(t.directory) + " is not an existing directory";
        return with_reason("cannot open the directory " + quoted(t.directory), errno);
    }
    const std::size_t limit = max_name_bytes(dir.fd);
    if (t.name.size() > limit)
        return "file name of " + std::to_string(t.name.size()) + " bytes is longer than the " + std::to_string(limit) +
               " that " + quoted(t.directory) + " takes";
    struct stat st {};
    if (::fstatat(dir.fd, t.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
        if (!S_ISREG(st.st_mode)) return quoted(path) + " is " + file_kind(st.st_mode) + ", not a regular file";
        if (::faccessat(dir.fd, t.name.c_str(), W_OK, AT_EACCESS) != 0)
            return with_reason(quoted(path) + " is not writable", errno);
    } else if (errno != ENOENT) {
        return with_reason("cannot inspect " + quoted(path), errno);
    }
    std::string probe;
    const int fd = create_temporary(dir.fd, t.name, limit, {}, probe);
    if (fd < 0) return with_reason("cannot create files in " + quoted(t.directory), errno);
    ::close(fd);
    ::unlinkat(dir.fd, probe.c_str(), 0);
    forget_temporary(dir.fd, probe);
    return std::nullopt;
}

Accepts path_to_write() {
    return {"a writable path of a new or regular file",
            [](std::string_view v) { return output_target_problem(std::string(v)); }};
}

}  // namespace swarmbot::programs
