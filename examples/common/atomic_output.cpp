// SPDX-License-Identifier: MIT
#include "atomic_output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "output_target.hpp"
#include "printable.hpp"

namespace swarmbot::programs {

namespace {
constexpr std::size_t buffer_bytes = 1 << 16;

std::string because(std::string what, int err) {
    what += ": ";
    what += std::strerror(err);
    return what;
}
}  // namespace

AtomicOutput::AtomicOutput(std::string path, NonceSource nonce) : path_(std::move(path)), nonce_(std::move(nonce)) {}

AtomicOutput::~AtomicOutput() { abandon(); }

std::optional<std::string> AtomicOutput::open() {
    OutputTarget t;
    if (auto e = split_output_target(path_, t)) return e;
    directory_ = t.directory;
    name_ = t.name;
    dirfd_ = ::open(directory_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirfd_ < 0) return because("cannot open the directory " + quoted(directory_), errno);
    const std::size_t limit = max_name_bytes(dirfd_);
    if (name_.size() > limit) {
        abandon();
        return "cannot create " + quoted(path_) + ": its name is longer than the " + std::to_string(limit) +
               " bytes the directory takes";
    }
    struct stat st {};
    if (::fstatat(dirfd_, name_.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode)) {
        abandon();
        return quoted(path_) + " is " + file_kind(st.st_mode) + ", not a regular file";
    }
    fd_ = create_temporary(dirfd_, name_, limit, nonce_, temporary_);
    if (fd_ < 0) {
        const int err = errno;
        abandon();
        return because("cannot create a file in " + quoted(directory_), err);
    }
    buffer_.reserve(buffer_bytes);
    return std::nullopt;
}

void AtomicOutput::set_error(const char* what, int err) {
    if (error_.empty()) error_ = because(std::string(what) + " " + quoted(path_), err);
}

void AtomicOutput::write_all(const char* p, std::size_t left) {
    while (left > 0 && error_.empty()) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            set_error("cannot write", errno);
        } else {
            p += n;
            left -= static_cast<std::size_t>(n);
            written_ += static_cast<unsigned long long>(n);
        }
    }
}

void AtomicOutput::flush_buffer() {
    write_all(buffer_.data(), buffer_.size());
    buffer_.clear();
}

void AtomicOutput::write(std::string_view data) {
    if (fd_ < 0 && error_.empty()) error_ = "cannot write " + quoted(path_) + ": not open";
    if (!error_.empty()) return;
    if (buffer_.size() + data.size() > buffer_bytes) flush_buffer();
    if (data.size() >= buffer_bytes) {
        write_all(data.data(), data.size());
    } else {
        buffer_.append(data);
    }
}

std::optional<std::string> AtomicOutput::fail_and_remove(std::string why) {
    abandon();
    return why;
}

std::optional<std::string> AtomicOutput::commit() {
    if (fd_ < 0) return fail_and_remove(error_.empty() ? "cannot write " + quoted(path_) + ": not open" : error_);
    flush_buffer();
    if (!error_.empty()) return fail_and_remove(error_);
    if (::fsync(fd_) != 0) return fail_and_remove(because("cannot flush " + quoted(path_) + " to disk", errno));
    struct stat st {};
    if (::fstat(fd_, &st) != 0) return fail_and_remove(because("cannot check " + quoted(path_), errno));
    if (static_cast<unsigned long long>(st.st_size) != written_)
        return fail_and_remove("cannot write " + quoted(path_) + ": " + std::to_string(written_) +
                               " bytes written but the file holds " + std::to_string(st.st_size));
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0) return fail_and_remove(because("cannot close " + quoted(path_), errno));
    // Checked again: the target may have been replaced by something else since open().
    if (::fstatat(dirfd_, name_.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode))
        return fail_and_remove(quoted(path_) + " became " + file_kind(st.st_mode) + ", not a regular file; not replaced");
    if (::renameat(dirfd_, temporary_.c_str(), dirfd_, name_.c_str()) != 0)
        return fail_and_remove(because("cannot rename onto " + quoted(path_), errno));
    forget_temporary(dirfd_, temporary_);
    temporary_.clear();
    std::optional<std::string> result;
    if (::fsync(dirfd_) != 0)
        result = because("wrote " + quoted(path_) + " but cannot flush its directory " + quoted(directory_), errno);
    abandon();  // closes the directory; nothing left to remove
    return result;
}

void AtomicOutput::abandon() {
    if (fd_ >= 0) ::close(std::exchange(fd_, -1));
    if (!temporary_.empty()) {
        ::unlinkat(dirfd_, temporary_.c_str(), 0);
        forget_temporary(dirfd_, temporary_);
        temporary_.clear();
    }
    if (dirfd_ >= 0) ::close(std::exchange(dirfd_, -1));
    buffer_.clear();
}

std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content) {
    AtomicOutput out(path);
    if (auto e = out.open()) return e;
    out.write(content);
    return out.commit();
}

}  // namespace swarmbot::programs
