#pragma once
// Uniform spatial grid over the arena for neighbour queries (camera, proximity, collisions).
//
// Cells are at least as large as the largest query radius, so a query only visits the 3 x 3
// cells around the query point: at constant robot density the cost per query is constant, and
// so is the cost per robot as the swarm grows. rebuild() is a counting sort (stable, so items in
// a cell are in index order and every query visits neighbours in a deterministic order). All
// storage is sized in configure(); rebuild() and queries never allocate.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarmbot/hal/mock/geometry.hpp"

namespace swarmbot::mock {

// What the grid keeps of each item, copied in cell order at rebuild so that a query walks
// contiguous memory (robot indices carry no spatial order; reading the robots themselves from a
// query would miss the cache for every neighbour in a large swarm).
struct GridEntry {
    Vec2 position{};
    Vec2 heading_dir{};
    std::uint32_t index = 0;
    std::uint32_t body = 0;
};

class SpatialGrid {
public:
    void configure(double length, double width, double cell_size, std::size_t capacity) {
        cell_ = cell_size;
        inv_cell_ = 1.0 / cell_size;
        nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / cell_size)));
        ny_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(width / cell_size)));
        start_.assign(nx_ * ny_ + 1, 0);
        cursor_.assign(nx_ * ny_, 0);
        items_.assign(capacity, GridEntry{});
        cell_of_.assign(capacity, 0);
        count_ = 0;
    }

    std::size_t cell_index(Vec2 p) const {
        return cy(p.y) * nx_ + cx(p.x);
    }

    // `entry(i)` gives item i's entry, for i in [0, n), n <= capacity.
    template <class EntryOf>
    void rebuild(std::size_t n, EntryOf&& entry) {
        count_ = n;
        std::fill(start_.begin(), start_.end(), 0u);
        for (std::size_t i = 0; i < n; ++i) {
            auto c = static_cast<std::uint32_t>(cell_index(entry(i).position));
            cell_of_[i] = c;
            ++start_[c + 1];
        }
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        // start_[c] is now where cell c begins; fill forwards so each cell is in index order.
        std::copy(start_.begin(), start_.end() - 1, cursor_.begin());
        for (std::size_t i = 0; i < n; ++i) items_[cursor_[cell_of_[i]]++] = entry(i);
    }

    // Calls f(entry) for every item in the 3 x 3 cells around p: a superset of the items within
    // cell_size() of p. Entries are as of the last rebuild.
    template <class F>
    void for_each_near(Vec2 p, F&& f) const {
        const std::size_t x0 = cx(p.x), y0 = cy(p.y);
        const std::size_t xa = x0 > 0 ? x0 - 1 : 0, xb = std::min(x0 + 1, nx_ - 1);
        const std::size_t ya = y0 > 0 ? y0 - 1 : 0, yb = std::min(y0 + 1, ny_ - 1);
        for (std::size_t y = ya; y <= yb; ++y) {
            const std::size_t row = y * nx_;
            const std::uint32_t b = start_[row + xa], e = start_[row + xb + 1];
            for (std::uint32_t k = b; k < e; ++k) f(items_[k]);
        }
    }

    // All entries in cell order (each cell's items in index order).
    const std::vector<GridEntry>& entries() const { return items_; }
    std::size_t size() const { return count_; }
    double cell_size() const { return cell_; }
    std::size_t cells_x() const { return nx_; }
    std::size_t cells_y() const { return ny_; }

private:
    std::size_t cx(double x) const {
        double v = x * inv_cell_;
        if (!(v > 0.0)) return 0;  // also NaN
        auto i = static_cast<std::size_t>(v);
        return i >= nx_ ? nx_ - 1 : i;
    }
    std::size_t cy(double y) const {
        double v = y * inv_cell_;
        if (!(v > 0.0)) return 0;
        auto i = static_cast<std::size_t>(v);
        return i >= ny_ ? ny_ - 1 : i;
    }

    double cell_ = 1.0;
    double inv_cell_ = 1.0;
    std::size_t nx_ = 1, ny_ = 1;
    std::size_t count_ = 0;
    std::vector<std::uint32_t> start_;    // cells + 1 prefix sums
    std::vector<GridEntry> items_;        // entries sorted by cell, then index
    std::vector<std::uint32_t> cell_of_;  // each item's cell
    std::vector<std::uint32_t> cursor_;   // fill cursor per cell (scratch)
};

}  // namespace swarmbot::mock
