// SPDX-License-Identifier: MIT
#pragma once
// The estimated extent of one line of SVG text, without a font at hand: --svg sizes its layout
// from it and the tests check that layout with it. An estimate, not a measurement: each code
// point counts as `text_em_per_char` (bold: `bold_em_per_char`) of the font size, above the
// average advance of text lines in DejaVu and Liberation Sans (measured: docs/experiment.md).

#include <cstddef>
#include <string_view>

namespace swarmbot::hill_crossing {

inline constexpr double text_em_per_char = 0.62;
inline constexpr double bold_em_per_char = 0.70;
// Above and below the baseline, in font sizes (DejaVu's ascender and descender, rounded up).
inline constexpr double text_ascent_em = 0.93;
inline constexpr double text_descent_em = 0.24;

enum class Anchor { start, middle, end };

// A box in SVG user units, y growing downwards.
struct TextBox {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool intersects(const TextBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// Code points of UTF-8 text (continuation bytes are not counted).
std::size_t code_points(std::string_view utf8);

// Estimated advance width of `text` at `font_size` px.
double text_width(std::string_view text, double font_size, bool bold = false);

// The box of `text` drawn at (x, y) (y the baseline) with `anchor`; `vertical`: rotated by -90
// degrees about (x, y), reading upwards, as the y-axis labels are.
TextBox text_box(double x, double y, std::string_view text, double font_size, Anchor anchor, bool bold = false,
                 bool vertical = false);

}  // namespace swarmbot::hill_crossing
