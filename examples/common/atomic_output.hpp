// SPDX-License-Identifier: MIT
#pragma once
// One way for every program to write an output file so that it is either the complete new
// content or untouched: the content goes to a fresh temporary in the target's directory
// (temporary_file.hpp), is flushed to disk and its size checked, and only then is renamed over
// the target (atomic within a file system) and the directory flushed too. Two programs writing
// one path each use their own temporary: the last rename wins, and each result is whole. A
// target that is not a regular file is refused, at open and again just before the rename.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "temporary_file.hpp"

namespace swarmbot::programs {

class AtomicOutput {
public:
    // Nothing is created until open(). `nonce` picks the temporaries' names (tests fix it).
    explicit AtomicOutput(std::string path, NonceSource nonce = {});
    // Without a successful commit() the temporary is removed and the target left as it was.
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    // Creates the temporary. nullopt on success, else why not (one line, naming the path).
    std::optional<std::string> open();
    // Appends to the content (buffered). After the first failure nothing more is written and
    // commit() reports it; failed() tells at once, so a long run can stop early.
    void write(std::string_view data);
    bool failed() const { return !error_.empty(); }
    // Flushes, fsyncs and checks the temporary, renames it over the target and fsyncs the
    // directory. nullopt on success, else why not; on failure the target is untouched (unless
    // only the directory's fsync failed, which the message says).
    std::optional<std::string> commit();
    // Removes the temporary now; the target stays as it was.
    void abandon();

    const std::string& path() const { return path_; }

private:
    void write_all(const char* data, std::size_t size);
    void flush_buffer();
    std::optional<std::string> fail_and_remove(std::string why);
    void set_error(const char* what, int err);

    std::string path_;
    NonceSource nonce_;
    std::string directory_, name_, temporary_;
    int dirfd_ = -1, fd_ = -1;
    std::string buffer_;
    unsigned long long written_ = 0;
    std::string error_;
};

// The whole of `content` through an AtomicOutput: nullopt on success, else why not.
std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content);

}  // namespace swarmbot::programs
