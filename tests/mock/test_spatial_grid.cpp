// SPDX-License-Identifier: MIT
// SpatialGrid: queries visit exactly the items of the 3 x 3 cells, in (cell, index) order, whichever
// sort the rebuild uses (counting sort for few cells, radix sort for many) and after rebuilds
// that keep every item in its cell.
#include <cstdint>
#include <vector>

#include "support.hpp"

// One namespace per test file: helpers stay distinct in a unity build.
namespace mock_test_spatial_grid {

using namespace mock_test;

namespace {
struct Reference {
    double cell;
    std::size_t nx, ny;
    std::size_t cx(double x) const {
        const double v = x / cell;
        if (!(v > 0.0)) return 0;
        const auto i = static_cast<std::size_t>(v);
        return i >= nx ? nx - 1 : i;
    }
    std::size_t cy(double y) const {
        const double v = y / cell;
        if (!(v > 0.0)) return 0;
        const auto i = static_cast<std::size_t>(v);
        return i >= ny ? ny - 1 : i;
    }
};

// Indices the grid visits around p, and what a brute force over the items says it should visit.
void check_queries(const SpatialGrid& g, const std::vector<Vec2>& pts, Random& rng, double side) {
    const Reference ref{g.cell_size(), g.cells_x(), g.cells_y()};
    for (int q = 0; q < 200; ++q) {
        const Vec2 p{static_cast<double>(rng.uniform(-0.1f, 1.1f)) * side,
                     static_cast<double>(rng.uniform(-0.1f, 1.1f)) * side};
        std::vector<std::uint32_t> got;
        g.for_each_near(p, [&](const GridEntry& e) {
            got.push_back(e.index);
            CHECK(e.position.x == pts[e.index].x);
            CHECK(e.position.y == pts[e.index].y);
        });
        const std::size_t x0 = ref.cx(p.x), y0 = ref.cy(p.y);
        std::vector<std::uint32_t> want;
        for (std::size_t y = y0 > 0 ? y0 - 1 : 0; y <= std::min(y0 + 1, ref.ny - 1); ++y)
            for (std::size_t x = x0 > 0 ? x0 - 1 : 0; x <= std::min(x0 + 1, ref.nx - 1); ++x)
                for (std::size_t i = 0; i < pts.size(); ++i)
                    if (ref.cx(pts[i].x) == x && ref.cy(pts[i].y) == y) want.push_back(static_cast<std::uint32_t>(i));
        REQUIRE(got == want);
    }
}

void run(double side, double cell, std::size_t n) {
    Random rng(n * 7 + 3);
    SpatialGrid g;
    g.configure(side, side, cell, n);
    std::vector<Vec2> pts(n);
    auto entry = [&pts](std::size_t i) { return GridEntry{pts[i], {1.0, 0.0}, static_cast<std::uint32_t>(i), 0}; };
    for (int round = 0; round < 6; ++round) {
        if (round % 2 == 0) {
            // Anywhere (also outside the arena: clamped to the border cells).
            for (Vec2& p : pts)
                p = {static_cast<double>(rng.uniform(-0.05f, 1.05f)) * side, static_cast<double>(rng.uniform(-0.05f, 1.05f)) * side};
        } else {
            // Tiny moves that keep (almost) every item in its cell: the rebuild may keep the order.
            for (Vec2& p : pts) p = {p.x + 1e-9, p.y - 1e-9};
        }
        g.rebuild(n, entry);
        REQUIRE(g.size() == n);
        check_queries(g, pts, rng, side);
    }
}
}  // namespace

TEST_CASE("grid queries visit the 3 x 3 cells' items in cell then index order", "[mock][grid]") {
    SECTION("few cells per item (counting sort)") { run(3.0, 0.6, 200); }
    SECTION("many cells per item (radix sort)") { run(30.0, 0.15, 300); }
    SECTION("three radix digits") { run(250.0, 0.1, 50); }
    SECTION("one cell") { run(1.0, 5.0, 20); }
}

}  // namespace mock_test_spatial_grid
