// SPDX-License-Identifier: MIT
#pragma once
// Standard output checked before a program exits: a table printed to a full disk, a closed
// pipe's reader or /dev/full is an error, not a success.

namespace swarmbot::programs {

// Flushes stdout. If that or any earlier write to it failed, prints one line on stderr
// ("<program>: cannot write standard output: <reason>") and returns `failure_status` (or
// `status`, if that already says the program failed); otherwise returns `status`. Call it
// once, last, with the status the program would return.
int checked_stdout_status(const char* program, int status, int failure_status);

}  // namespace swarmbot::programs
