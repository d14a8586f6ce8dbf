#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace swarmbot::hill_crossing {

std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    fs::path dir = target.parent_path();
    if (dir.empty()) dir = ".";
    // Built by appending: GCC 12 warns falsely (-Wrestrict) about "." + std::string.
    std::string name(1, '.');
    name += target.filename().string();
    name += ".tmp-XXXXXX";
    std::string tmp = (dir / name).string();
    const int fd = ::mkstemp(tmp.data());
    if (fd < 0) return "cannot create a file in '" + dir.string() + "': " + std::strerror(errno);
    auto failed = [&](const char* what) {
        const std::string why = std::string(what) + " '" + path + "': " + std::strerror(errno);
        ::close(fd);
        ::unlink(tmp.c_str());
        return why;
    };
    // mkstemp creates the file 0600; outputs are ordinary files (0666 less the umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd, 0666 & ~mask) != 0) return failed("cannot set the mode of");
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            return failed("cannot write");
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) return failed("cannot flush");
    if (::close(fd) != 0) {
        const std::string why = "cannot close '" + path + "': " + std::strerror(errno);
        ::unlink(tmp.c_str());
        return why;
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = "cannot rename onto '" + path + "': " + std::strerror(errno);
        ::unlink(tmp.c_str());
        return why;
    }
    return std::nullopt;
}

}  // namespace swarmbot::hill_crossing
