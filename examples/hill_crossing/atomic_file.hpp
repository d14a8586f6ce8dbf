#pragma once
// Whole-file output that never leaves a partial file: the content goes to a temporary file in
// the target's directory, which is flushed to disk and renamed over the target (rename is
// atomic within a file system). On any error the temporary file is removed.

#include <optional>
#include <string>
#include <string_view>

namespace swarmbot::hill_crossing {

// nullopt on success, else why it failed (one line).
std::optional<std::string> write_file_atomically(const std::string& path, std::string_view content);

}  // namespace swarmbot::hill_crossing
