// SPDX-License-Identifier: MIT
#pragma once
// The arena's ground: a height field built from primitives (hills), flat where none rises.
//
// A Hill is a ridge of infinite length: along its normal n its cross-section is a plateau of
// height H and width w, flanked by two slopes of angle a that reach the ground H / tan(a) further
// out. Several primitives combine by taking the highest one at each point. Gradients are
// analytic at a point; footprint_gradient() averages over a body's support (central differences
// over +-half_span), which is what a rigid s-bot standing on the ground actually tilts by, so
// that its pitch changes smoothly as it drives onto a slope.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "swarmbot/hal/mock/geometry.hpp"
#include "swarmbot/hal/mock/parameters.hpp"

namespace swarmbot::mock {

class Hill {
public:
    Hill() = default;
    // `centre` is on the start->light axis, `axis_angle` the axis's direction (rad).
    Hill(const HillParams& p, Vec2 centre, double axis_angle)
        : centre_(centre),
          normal_(unit(axis_angle + deg_to_rad(p.angle_deg))),
          height_(p.height),
          half_plateau_(0.5 * p.plateau_width),
          tan_slope_(std::tan(deg_to_rad(p.slope_deg))),
          run_(p.height / std::tan(deg_to_rad(p.slope_deg))) {}

    double height(Vec2 p) const {
        double u = std::abs((p - centre_).dot(normal_));
        if (u <= half_plateau_) return height_;
        double d = u - half_plateau_;
        return d >= run_ ? 0.0 : height_ - d * tan_slope_;
    }

    // Analytic gradient (on a kink, the outer side's value).
    Vec2 gradient(Vec2 p) const {
        double u = (p - centre_).dot(normal_);
        double d = std::abs(u) - half_plateau_;
        if (d <= 0.0 || d >= run_) return {};
        double g = u > 0.0 ? -tan_slope_ : tan_slope_;
        return normal_ * g;
    }

    Vec2 centre() const { return centre_; }
    Vec2 normal() const { return normal_; }

private:
    Vec2 centre_{};
    Vec2 normal_{1.0, 0.0};
    double height_ = 0.0;
    double half_plateau_ = 0.0;
    double tan_slope_ = 0.0;
    double run_ = 0.0;
};

class Terrain {
public:
    static constexpr std::size_t max_hills = 4;

    // Returns false (and adds nothing) when full. A hill of slope 0 is flat ground: not added.
    bool add(const Hill& h) {
        if (count_ == max_hills) return false;
        hills_[count_++] = h;
        return true;
    }
    std::size_t hill_count() const { return count_; }
    const Hill& hill(std::size_t i) const { return hills_[i]; }

    double height(Vec2 p) const {
        double z = 0.0;
        for (std::size_t i = 0; i < count_; ++i) z = std::max(z, hills_[i].height(p));
        return z;
    }

    Vec2 gradient(Vec2 p) const {
        double z = 0.0;
        Vec2 g{};
        for (std::size_t i = 0; i < count_; ++i) {
            double zi = hills_[i].height(p);
            if (zi > z) {
                z = zi;
                g = hills_[i].gradient(p);
            }
        }
        return g;
    }

    // Mean gradient over a square support of half-side half_span centred on p.
    Vec2 footprint_gradient(Vec2 p, double half_span) const {
        if (count_ == 0) return {};
        const double inv = 0.5 / half_span;
        return {(height({p.x + half_span, p.y}) - height({p.x - half_span, p.y})) * inv,
                (height({p.x, p.y + half_span}) - height({p.x, p.y - half_span})) * inv};
    }

    // Inclination (rad) of a surface with gradient g, and its uphill direction (rad, CCW from +x;
    // 0 on flat ground). The downhill direction is uphill + pi.
    static double inclination_of(Vec2 g) { return std::atan(g.norm()); }
    static double uphill_direction_of(Vec2 g) { return g.norm2() > 0.0 ? std::atan2(g.y, g.x) : 0.0; }

    double inclination(Vec2 p) const { return inclination_of(gradient(p)); }
    double uphill_direction(Vec2 p) const { return uphill_direction_of(gradient(p)); }

private:
    std::array<Hill, max_hills> hills_{};
    std::size_t count_ = 0;
};

}  // namespace swarmbot::mock
