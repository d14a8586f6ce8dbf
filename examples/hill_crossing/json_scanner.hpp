// SPDX-License-Identifier: MIT
#pragma once
// A JSON document read piece by piece from a stream, for files too big to hold (merge's
// shards): the members of its top-level object one at a time, and of an array member its
// elements one at a time. Each piece's text is cut out by scanning only strings, escapes and
// brackets, and is then parsed by nlohmann on its own, so that the grammar is nlohmann's and at
// most one piece is held. Nesting deeper than a fixed depth anywhere in the document is refused
// while scanning, before any value is built: nlohmann copies and prints values recursively, and
// one field nesting 70,000 arrays overflowed the stack.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

#include "json_io.hpp"

namespace swarmbot::hill_crossing {

// A document that cannot be read: one line naming the piece ("trials[3].ticks: ...").
struct JsonScanError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class JsonScanner {
public:
    // max_depth: arrays and objects nested in the whole document (the top-level object is 1).
    // max_piece_bytes: the longest text of one value read with value().
    JsonScanner(std::streambuf& in, std::size_t max_depth, std::size_t max_piece_bytes);

    // The document's opening '{'.
    void begin_object();
    // The next member's key in the current object, or nullopt at its end ('}').
    std::optional<std::string> next_key();
    // The current member's (or element's) value, parsed; `where` names it in errors.
    json value(const std::string& where);
    // The current member's value must be an array: enters it.
    void begin_array(const std::string& where);
    // True when another element follows in the current array, false at its end (']').
    bool next_element();
    // Nothing but whitespace may follow the document.
    void end_document();

private:
    struct Frame {
        bool object;
        bool first = true;
    };
    int peek() const { return in_.sgetc(); }
    int get();
    void skip_whitespace();
    void expect(char c, const std::string& where);
    [[noreturn]] void fail(const std::string& where, const std::string& what) const;
    void enter(bool object, const std::string& where);
    // The text of the next value, cut out as described above.
    const std::string& scan_value(const std::string& where);

    std::streambuf& in_;
    std::size_t max_depth_, max_piece_bytes_;
    std::vector<Frame> frames_;
    std::uint64_t offset_ = 0;  // bytes read, for messages
    std::string text_;
};

}  // namespace swarmbot::hill_crossing
