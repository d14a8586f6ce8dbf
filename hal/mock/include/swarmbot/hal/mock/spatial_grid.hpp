// SPDX-License-Identifier: MIT
#pragma once
// Uniform spatial grid over the arena for neighbour queries (camera, proximity, collisions).
//
// Cells are at least as large as the largest query radius, so a query only visits the 3 x 3
// cells around the query point: at constant robot density the cost per query is constant, and
// so is the cost per robot as the swarm grows. rebuild() sorts the items by cell, stably (items
// in a cell are in index order, so every query visits neighbours in a deterministic order). All
// storage is sized in configure(); rebuild() and queries never allocate.
//
// Rebuild cost is kept low for a fine grid over a sparse swarm (the contact grid has ~10 cells per
// robot at 4 robots per m^2), where a counting sort spends most of its time clearing and summing
// empty cells: with many cells per item the items are sorted by an LSD radix sort on the cell
// index instead, and each cell's start is then written in runs (plain stores, no dependency
// chain). Both sorts are stable, so the order is the same. When no item changed cell since the
// last rebuild (the collision passes within one substep move robots by millimetres), the order
// is kept and only the entries are refreshed; when a few did (a large swarm: some robot always
// crosses a cell edge), the previous order is finished by an insertion sort (nearly sorted
// already), which yields the same order as the full sorts: (cell, index) is a total order.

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

// The entries of a grid within some range of a point, gathered once so that several queries
// around the same point (one robot's sensors in MockHAL::read) each walk this short list instead
// of the 3 x 3 cells. In grid order, like for_each_near(). Not complete when more entries were in
// range than it holds: queries then walk the cells themselves (for_each_nearby()).
struct NearbyEntries {
    static constexpr std::size_t capacity = 256;  // about 110 bodies fit within the sensor range
    // Filled up to count (no initialisation needed). One slot more than capacity: gather_near()
    // writes every entry it visits at the next free slot, and once capacity are taken the rest
    // land in the spare one.
    const GridEntry* entry[capacity + 1];
    std::size_t count = 0;
    bool complete = false;
};

class SpatialGrid {
public:
    void configure(double length, double width, double cell_size, std::size_t capacity) {
        cell_ = cell_size;
        inv_cell_ = 1.0 / cell_size;
        nx_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(length / cell_size)));
        ny_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(width / cell_size)));
        nx_d_ = static_cast<double>(nx_);
        ny_d_ = static_cast<double>(ny_);
        const std::size_t cells = nx_ * ny_;
        start_.assign(cells + 1, 0);
        items_.assign(capacity, GridEntry{});
        cell_of_.assign(capacity, 0);
        slot_.assign(capacity, 0);
        order_.assign(capacity, 0);
        order_tmp_.assign(capacity, 0);
        radix_passes_ = 0;
        for (std::size_t span = 1; span < cells; span <<= radix_bits) ++radix_passes_;
        // Counting sort over cells while it costs no more than the radix passes.
        counting_ = cells <= radix_passes_ * (radix_buckets + capacity) || capacity == 0;
        counts_.assign(counting_ ? cells + 1 : radix_buckets, 0);
        count_ = 0;
        built_ = false;
    }

    std::size_t cell_index(Vec2 p) const {
        return cy(p.y) * nx_ + cx(p.x);
    }

    // Runs f(begin, end) over [0, n) in one piece (rebuild()'s default split).
    struct InOnePiece {
        template <class F>
        void operator()(std::size_t n, F&& f) const { f(std::size_t{0}, n); }
    };

    // `entry(i)` gives item i's entry, for i in [0, n), n <= capacity. `split(m, f)` runs
    // f(begin, end) over ranges that cover [0, m), possibly on several threads: the copies of
    // the entries go through it (each writes its own items; entry() must be safe to call so).
    template <class EntryOf, class Split = InOnePiece>
    void rebuild(std::size_t n, EntryOf&& entry, Split&& split = Split{}) {
        bool starts_current = false;
        if (built_ && n == count_) {
            // Every item's new cell. start_[c] counts the items in cells below c, so an item
            // moving from cell a to cell b changes it by one on (a, b] (or (b, a]): it is kept
            // current that way while the cells crossed are few (robots move little between
            // rebuilds), rather than rewritten over every cell of the grid.
            bool moved = false;
            std::size_t budget = start_.size();
            for (std::size_t i = 0; i < n; ++i) {
                const auto c = static_cast<std::uint32_t>(cell_index(entry(i).position));
                const std::uint32_t old = cell_of_[i];
                if (c == old) continue;
                moved = true;
                cell_of_[i] = c;
                const std::uint32_t lo = c < old ? c : old, hi = c < old ? old : c;
                if (hi - lo > budget) {
                    budget = 0;
                    continue;
                }
                budget -= hi - lo;
                const std::uint32_t step = c < old ? 1u : ~0u;  // + 1 or - 1 (modulo 2^32)
                for (std::uint32_t q = lo + 1; q <= hi; ++q) start_[q] += step;
            }
            if (!moved) {
                // Same cells, same order: only the entries are fresh.
                split(n, [&](std::size_t b, std::size_t e) {
                    for (std::size_t i = b; i < e; ++i) items_[slot_[i]] = entry(i);
                });
                return;
            }
            starts_current = budget > 0;
            // The previous order is sorted by the old cells; robots move little between
            // rebuilds, so it is nearly sorted by the new ones and an insertion sort finishes
            // it in about n steps. Past a budget of moves (items moved far) it gives up and
            // the full sort below starts from scratch.
            if (!sort_insertion(n, 4 * n + 64)) sort_full(n);
        } else {
            count_ = n;
            built_ = true;
            for (std::size_t i = 0; i < n; ++i) cell_of_[i] = static_cast<std::uint32_t>(cell_index(entry(i).position));
            sort_full(n);
        }
        // order_[k] is the item in position k; start_[c] the first position of cell c or after.
        split(n, [&](std::size_t b, std::size_t e) {
            for (std::size_t k = b; k < e; ++k) {
                const std::uint32_t i = order_[k];
                items_[k] = entry(i);
                slot_[i] = static_cast<std::uint32_t>(k);
            }
        });
        if (starts_current) return;
        std::size_t next_cell = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t c = cell_of_[order_[k]];
            if (c >= next_cell) {
                std::fill(start_.begin() + static_cast<std::ptrdiff_t>(next_cell),
                          start_.begin() + static_cast<std::ptrdiff_t>(c + 1), static_cast<std::uint32_t>(k));
                next_cell = c + 1;
            }
        }
        std::fill(start_.begin() + static_cast<std::ptrdiff_t>(next_cell), start_.end(), static_cast<std::uint32_t>(n));
    }

    // What rebuild(n, entry) does when only the `count` items listed in `items` changed since the
    // last rebuild and none of them changed cell: it keeps the order and refreshes every entry,
    // the others' to what they were. Returns false, changing nothing, when one did change cell
    // (or the grid was not built for n items): then call rebuild().
    template <class EntryOf>
    bool refresh(std::size_t n, const std::uint32_t* items, std::size_t count, EntryOf&& entry) {
        if (!built_ || n != count_) return false;
        for (std::size_t m = 0; m < count; ++m)
            if (cell_index(entry(items[m]).position) != cell_of_[items[m]]) return false;
        for (std::size_t m = 0; m < count; ++m) items_[slot_[items[m]]] = entry(items[m]);
        return true;
    }

    // Calls f(entry) for every item in the 3 x 3 cells around p: a superset of the items within
    // cell_size() of p. Entries are as of the last rebuild. Order: rows upwards, cells left to
    // right, each cell's items in index order.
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

    // Gathers into `out` the entries within `range` of p (squared distance <= range^2, computed
    // as (q - p).norm2()), other than item `exclude`; range <= cell_size().
    // Branch-free: whether an entry is in range is unpredictable (about half of those visited
    // are), and a mispredicted branch costs more than the store: every visited entry is written
    // at the next free slot (the spare one once capacity are taken) and `taken` advances past
    // those in range. The first `capacity` taken are kept, as a test-and-append would keep them.
    void gather_near(Vec2 p, double range, std::size_t exclude, NearbyEntries& out) const {
        const double range2 = range * range;
        constexpr std::size_t capacity = NearbyEntries::capacity;
        std::size_t taken = 0;
        for_each_near(p, [&](const GridEntry& e) {
            const double dx = e.position.x - p.x, dy = e.position.y - p.y;
            const bool in_range = (e.index != exclude) & (dx * dx + dy * dy <= range2);
            out.entry[taken < capacity ? taken : capacity] = &e;
            taken += in_range ? 1 : 0;
        });
        out.complete = taken <= capacity;
        out.count = taken < capacity ? taken : capacity;
    }

    // Calls f(entry) for the entries of `near` when it is given and complete (a query around its
    // point within its range), else for every entry for_each_near(p) visits: either way every
    // entry within that range of p is visited, in grid order.
    template <class F>
    void for_each_nearby(const NearbyEntries* near, Vec2 p, F&& f) const {
        if (near != nullptr && near->complete) {
            for (std::size_t k = 0; k < near->count; ++k) f(*near->entry[k]);
        } else {
            for_each_near(p, f);
        }
    }

    // Position in entries() of item i's entry.
    std::size_t slot_of(std::size_t i) const { return slot_[i]; }
    // Position in entries() of an entry passed to a for_each_near callback.
    std::size_t position_of(const GridEntry& e) const { return static_cast<std::size_t>(&e - items_.data()); }
    // All entries in cell order (each cell's items in index order).
    const std::vector<GridEntry>& entries() const { return items_; }
    std::size_t size() const { return count_; }
    double cell_size() const { return cell_; }
    std::size_t cells_x() const { return nx_; }
    std::size_t cells_y() const { return ny_; }

private:
    static constexpr unsigned radix_bits = 11;
    static constexpr std::size_t radix_buckets = std::size_t{1} << radix_bits;

    // Each of these sorts [0, n) into order_ by (cell_of_, index): a total order, so they
    // give the same result.
    void sort_full(std::size_t n) {
        if (counting_) sort_counting(n); else sort_radix(n);
    }

    // Insertion sort of order_ (a permutation of [0, n)) in place; false, leaving order_
    // some permutation, once more than `budget` items have been shifted.
    bool sort_insertion(std::size_t n, std::size_t budget) {
        auto key = [this](std::uint32_t i) { return (static_cast<std::uint64_t>(cell_of_[i]) << 32) | i; };
        std::size_t moves = 0;
        for (std::size_t k = 1; k < n; ++k) {
            const std::uint32_t item = order_[k];
            const std::uint64_t kk = key(item);
            std::size_t p = k;
            while (p > 0 && key(order_[p - 1]) > kk) {
                order_[p] = order_[p - 1];
                --p;
                if (++moves > budget) return false;
            }
            order_[p] = item;
        }
        return true;
    }

    // Stable counting sort of [0, n) by cell_of_ into order_.
    void sort_counting(std::size_t n) {
        std::fill(counts_.begin(), counts_.end(), 0u);
        for (std::size_t i = 0; i < n; ++i) ++counts_[cell_of_[i] + 1];
        for (std::size_t c = 1; c < counts_.size(); ++c) counts_[c] += counts_[c - 1];
        for (std::size_t i = 0; i < n; ++i) order_[counts_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }

    // Stable LSD radix sort of [0, n) by cell_of_ into order_.
    void sort_radix(std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) order_[i] = static_cast<std::uint32_t>(i);
        for (unsigned pass = 0; pass < radix_passes_; ++pass) {
            const unsigned shift = pass * radix_bits;
            std::fill(counts_.begin(), counts_.end(), 0u);
            for (std::size_t k = 0; k < n; ++k) ++counts_[(cell_of_[order_[k]] >> shift) & (radix_buckets - 1)];
            std::uint32_t sum = 0;
            for (std::uint32_t& c : counts_) {
                const std::uint32_t v = c;
                c = sum;
                sum += v;
            }
            for (std::size_t k = 0; k < n; ++k) {
                const std::uint32_t i = order_[k];
                order_tmp_[counts_[(cell_of_[i] >> shift) & (radix_buckets - 1)]++] = i;
            }
            order_.swap(order_tmp_);
        }
    }

    // Positions beyond the walls clamp to the edge cells. Found by fuzz_world: a body moved far
    // outside within a substep (a huge max_track_speed, pushed back by the walls afterwards) gave
    // a cell coordinate beyond size_t's range, and converting it is undefined: compare first.
    // v >= nx (an integer, exact as a double) exactly when its truncation is, so clamping before
    // the conversion gives the same cell; converting through int64 (v < nx here) is a single
    // instruction where the unsigned conversion is not.
    std::size_t cx(double x) const {
        const double v = x * inv_cell_;
        if (!(v > 0.0)) return 0;  // also NaN
        if (v >= nx_d_) return nx_ - 1;
        return static_cast<std::size_t>(static_cast<std::int64_t>(v));
    }
    std::size_t cy(double y) const {
        const double v = y * inv_cell_;
        if (!(v > 0.0)) return 0;
        if (v >= ny_d_) return ny_ - 1;
        return static_cast<std::size_t>(static_cast<std::int64_t>(v));
    }

    double cell_ = 1.0;
    double inv_cell_ = 1.0;
    std::size_t nx_ = 1, ny_ = 1;
    double nx_d_ = 1.0, ny_d_ = 1.0;  // nx_, ny_ as doubles
    std::size_t count_ = 0;
    bool built_ = false;
    bool counting_ = true;
    unsigned radix_passes_ = 0;
    std::vector<std::uint32_t> start_;     // cells + 1: first position of each cell
    std::vector<GridEntry> items_;         // entries sorted by cell, then index
    std::vector<std::uint32_t> cell_of_;   // each item's cell
    std::vector<std::uint32_t> slot_;      // each item's position in items_
    std::vector<std::uint32_t> order_;     // item at each position (scratch of the sort)
    std::vector<std::uint32_t> order_tmp_;
    std::vector<std::uint32_t> counts_;    // counting-sort or radix buckets (scratch)
};

}  // namespace swarmbot::mock
