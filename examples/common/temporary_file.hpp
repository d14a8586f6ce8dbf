// SPDX-License-Identifier: MIT
#pragma once
// The temporary files an output is written to before it is renamed into place: a fresh name in
// the target's directory, created exclusively (O_EXCL: never an existing file, never through a
// symbolic link), and removed again if the program is stopped by a signal before the rename.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace swarmbot::programs {

// Where a temporary's random part comes from; tests give a fixed sequence.
using NonceSource = std::function<std::uint64_t()>;

// 64 random bits from the kernel (getrandom), or, should that fail, from the clock and the pid.
std::uint64_t random_nonce();

// "." + target name + "." + 16 hex digits of `nonce` + ".tmp", the target name shortened (at a
// UTF-8 character boundary) so that the whole is at most `max_bytes`: a target whose own name
// is near the file system's limit still gets a temporary in its directory.
std::string temporary_name(std::string_view target_name, std::uint64_t nonce, std::size_t max_bytes);

// Creates a new, empty temporary for `target_name` in the directory `dirfd` (mode 0666 less
// the umask, as any output file), trying fresh names while one exists. Returns its descriptor
// and sets `created` to its name, or returns -1 with errno set. The file is registered for
// removal on SIGINT, SIGTERM and SIGHUP (see remove_temporaries_on_signals) until
// forget_temporary() is called for it.
int create_temporary(int dirfd, std::string_view target_name, std::size_t max_name_bytes, const NonceSource& nonce,
                     std::string& created);

// The temporary was renamed or removed: no longer remove it on a signal.
void forget_temporary(int dirfd, const std::string& name);

// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the registered temporaries and
// then end the process by the same signal, as it would have ended without them. For programs
// without signal handlers of their own (hill_crossing, fault_sweep, evolve_self_assembly).
void remove_temporaries_on_signals();

}  // namespace swarmbot::programs
