#include "output_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "cli.hpp"

namespace swarmbot::hill_crossing {

namespace {
// Built by appending: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string chains here.
std::string with_reason(std::string what, const char* reason) {
    what += " (";
    what += reason;
    what += ')';
    return what;
}
}  // namespace

std::optional<std::string> output_path_problem(const std::string& path, const std::string& probe_prefix) {
    namespace fs = std::filesystem;
    if (path.empty()) return "empty path";
    std::error_code ec;
    const fs::path p(path);
    if (fs::is_directory(p, ec)) return in_quotes(path).append(" is a directory");
    fs::path dir = p.parent_path();
    if (dir.empty()) dir = ".";
    if (!fs::is_directory(dir, ec)) return in_quotes(dir.string()).append(" is not an existing directory");
    if (fs::exists(p, ec) && ::access(path.c_str(), W_OK) != 0)
        return with_reason(in_quotes(path).append(" is not writable"), std::strerror(errno));
    std::string probe = (dir / (probe_prefix + "XXXXXX")).string();
    const int fd = ::mkstemp(probe.data());
    if (fd < 0) return with_reason(std::string("cannot create files in ").append(in_quotes(dir.string())), std::strerror(errno));
    ::close(fd);
    ::unlink(probe.c_str());
    return std::nullopt;
}

}  // namespace swarmbot::hill_crossing
