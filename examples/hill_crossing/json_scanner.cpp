// SPDX-License-Identifier: MIT
#include "json_scanner.hpp"

#include "printable.hpp"

namespace swarmbot::hill_crossing {

namespace {
constexpr int end_of_file = std::char_traits<char>::eof();
constexpr std::size_t max_key_shown = 64;

bool is_space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
}  // namespace

JsonScanner::JsonScanner(std::streambuf& in, std::size_t max_depth, std::size_t max_piece_bytes)
    : in_(in), max_depth_(max_depth), max_piece_bytes_(max_piece_bytes) {}

int JsonScanner::get() {
    const int c = in_.sbumpc();
    if (c != end_of_file) ++offset_;
    return c;
}

void JsonScanner::skip_whitespace() {
    while (is_space(peek())) get();
}

void JsonScanner::fail(const std::string& where, const std::string& what) const {
    throw JsonScanError(where + ": " + what + " (at byte " + std::to_string(offset_) + ")");
}

void JsonScanner::expect(char c, const std::string& where) {
    skip_whitespace();
    if (peek() != static_cast<unsigned char>(c)) {
        const int got = peek();
        fail(where, std::string("expected '") + c + "', found " +
                        (got == end_of_file ? std::string("the end of the file")
                                            : programs::quoted(std::string(1, static_cast<char>(got)))));
    }
    get();
}

void JsonScanner::enter(bool object, const std::string& where) {
    if (frames_.size() + 1 > max_depth_) fail(where, "nested deeper than " + std::to_string(max_depth_) + " levels");
    frames_.push_back(Frame{object});
}

void JsonScanner::begin_object() {
    expect('{', "the document");
    enter(true, "the document");
}

std::optional<std::string> JsonScanner::next_key() {
    if (frames_.empty() || !frames_.back().object) fail("the document", "no object being read");
    Frame& f = frames_.back();
    skip_whitespace();
    if (peek() == '}') {
        get();
        frames_.pop_back();
        return std::nullopt;
    }
    if (!f.first) expect(',', "the document");
    f.first = false;
    skip_whitespace();
    if (peek() != '"') fail("the document", "expected a field name");
    const json key = value("a field name");
    expect(':', "field " + ex::quoted_for_message(key.get<std::string>()));
    return key.get<std::string>();
}

void JsonScanner::begin_array(const std::string& where) {
    skip_whitespace();
    if (peek() != '[') fail(where, "not an array");
    get();
    enter(false, where);
}

bool JsonScanner::next_element() {
    if (frames_.empty() || frames_.back().object) fail("the document", "no array being read");
    Frame& f = frames_.back();
    skip_whitespace();
    if (peek() == ']') {
        get();
        frames_.pop_back();
        return false;
    }
    if (!f.first) expect(',', "an array");
    f.first = false;
    return true;
}

void JsonScanner::end_document() {
    skip_whitespace();
    if (peek() != end_of_file) fail("the document", "more text after its end");
}

json JsonScanner::value(const std::string& where) {
    const std::string& text = scan_value(where);
    json v = json::parse(text, nullptr, false);
    if (v.is_discarded()) fail(where, "not valid JSON");
    return v;
}

const std::string& JsonScanner::scan_value(const std::string& where) {
    skip_whitespace();
    text_.clear();
    const bool object = peek() == '{';
    std::size_t depth = 0;  // brackets open within this value
    bool in_string = false, escaped = false;
    // The field of an object value being read, named when its nesting is too deep.
    bool key_next = false, in_key = false;
    std::string key;
    auto field = [&] { return key.empty() ? where : where + "." + programs::printable(key); };
    for (;;) {
        const int c = peek();
        if (c == end_of_file) fail(where, "the file ends inside it");
        const char ch = static_cast<char>(c);
        if (text_.size() >= max_piece_bytes_) fail(where, "longer than " + std::to_string(max_piece_bytes_) + " bytes");
        if (in_string) {
            text_ += ch;
            get();
            if (escaped) {
                escaped = false;
            } else if (ch == '\\') {
                escaped = true;
            } else if (ch == '"') {
                in_string = false;
                if (in_key) in_key = key_next = false;
                if (depth == 0) return text_;
            }
            if (in_key && key.size() < max_key_shown) key += ch;
            continue;
        }
        if (ch == '{' || ch == '[') {
            if (frames_.size() + depth + 1 > max_depth_)
                fail(field(), "nested deeper than " + std::to_string(max_depth_) + " levels");
            ++depth;
            key_next = depth == 1 && object;
        } else if (ch == '}' || ch == ']') {
            if (depth == 0) break;  // the enclosing container's: a number or literal ended
            --depth;
            if (depth == 0) {
                text_ += ch;
                get();
                return text_;
            }
        } else if (depth == 0 && (ch == ',' || is_space(c))) {
            break;
        } else if (ch == '"') {
            in_string = true;
            if (depth == 1 && key_next) {
                in_key = true;
                key.clear();
            }
        } else if (ch == ',' && depth == 1 && object) {
            key_next = true;
        }
        text_ += ch;
        get();
    }
    if (text_.empty()) fail(where, "expected a value");
    return text_;
}

}  // namespace swarmbot::hill_crossing
