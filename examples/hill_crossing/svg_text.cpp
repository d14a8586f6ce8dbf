// SPDX-License-Identifier: MIT
#include "svg_text.hpp"

namespace swarmbot::hill_crossing {

std::size_t code_points(std::string_view utf8) {
    std::size_t n = 0;
    for (char c : utf8)
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
    return n;
}

double text_width(std::string_view text, double font_size, bool bold) {
    return static_cast<double>(code_points(text)) * font_size * (bold ? bold_em_per_char : text_em_per_char);
}

TextBox text_box(double x, double y, std::string_view text, double font_size, Anchor anchor, bool bold, bool vertical) {
    const double w = text_width(text, font_size, bold);
    // Along the text's direction: where it starts relative to the anchor point.
    const double start = anchor == Anchor::start ? 0.0 : anchor == Anchor::middle ? -w / 2 : -w;
    const double up = text_ascent_em * font_size, down = text_descent_em * font_size;
    if (!vertical) return {x + start, y - up, x + start + w, y + down};
    // Rotated by -90 degrees: the text runs upwards from (x, y) and its top faces left.
    return {x - up, y - start - w, x + down, y - start};
}

}  // namespace swarmbot::hill_crossing
