#include "aobest/sampling/grid_cell_map.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <map>

using namespace aobest;

using Map = GridCellMap<2>;

TEST_CASE("sampling picks an occupied cell uniformly, then a node in it uniformly") {
    Map map(Map::point_type(1.0, 1.0));
    // Cell A holds 1 node, cell B 9 nodes: each cell is drawn half the time.
    map.insert(0, {0.5, 0.5}, 0.0);
    for (std::size_t i = 1; i < 10; ++i) map.insert(i, {2.5, 0.5}, 0.0);
    CHECK(map.cell_count() == 2);
    CHECK(map.node_count() == 10);
    Rng rng(3);
    std::map<std::size_t, int> hits;
    constexpr int draws = 90000;
    for (int i = 0; i < draws; ++i) ++hits[map.sample(rng)];
    CHECK(hits[0] == doctest::Approx(draws / 2.0).epsilon(0.03));
    for (std::size_t i = 1; i < 10; ++i) CHECK(hits[i] == doctest::Approx(draws / 18.0).epsilon(0.08));
}

TEST_CASE("cells are half-open boxes of the given size; infinite sizes ignore an axis") {
    Map map(Map::point_type(0.5, std::numeric_limits<double>::infinity()));
    map.insert(0, {0.0, -100.0}, 0.0);
    map.insert(1, {0.49, 100.0}, 0.0);  // same cell: the second axis is ignored
    map.insert(2, {0.5, 0.0}, 0.0);     // next cell
    map.insert(3, {-0.01, 0.0}, 0.0);   // previous cell (floor, not truncation)
    CHECK(map.cell_count() == 3);
}

TEST_CASE("the cost axis splits cells once switched on") {
    Map map(Map::point_type(1.0, 1.0));
    map.insert(0, {0.5, 0.5}, 0.1);
    map.insert(1, {0.5, 0.5}, 0.9);
    CHECK(map.cell_count() == 1);
    map.clear();
    CHECK(map.node_count() == 0);
    map.set_cost_cell_size(0.5);
    map.insert(0, {0.5, 0.5}, 0.1);
    map.insert(1, {0.5, 0.5}, 0.9);
    CHECK(map.cell_count() == 2);
}

TEST_CASE("same insertions and seed give the same draws") {
    auto draws = [] {
        Map map(Map::point_type(0.1, 0.1));
        Rng fill(11);
        for (std::size_t i = 0; i < 500; ++i) map.insert(i, {fill.uniform(), fill.uniform()}, 0.0);
        Rng rng(5);
        std::vector<std::size_t> out;
        for (int i = 0; i < 100; ++i) out.push_back(map.sample(rng));
        return out;
    };
    CHECK(draws() == draws());
}

TEST_CASE("bad cell sizes are refused with the axis named") {
    CHECK_THROWS_WITH_AS(Map(Map::point_type(1.0, 0.0)), doctest::Contains("cell_size[1]"), InvalidInput);
    CHECK_THROWS_WITH_AS(Map(Map::point_type(std::nan(""), 1.0)), doctest::Contains("cell_size[0]"), InvalidInput);
}

TEST_CASE("the spread axis, when on, separates beliefs of the same mean that differ in spread") {
    Map map(Map::point_type(0.1, 0.1));
    map.insert(0, {0.5, 0.5}, 0.0, 0.0004);
    map.insert(1, {0.5, 0.5}, 0.0, 0.0042);
    CHECK(map.cell_count() == 1);  // off by default: the paper's cells
    map.clear();
    map.set_spread_cell_size(0.001);
    map.insert(0, {0.5, 0.5}, 0.0, 0.0004);
    map.insert(1, {0.5, 0.5}, 0.0, 0.0042);
    map.insert(2, {0.5, 0.5}, 0.0, 0.0046);
    CHECK(map.cell_count() == 2);
    CHECK_THROWS_WITH_AS(map.set_spread_cell_size(-1.0), doctest::Contains("spread_cell_size"), InvalidInput);
}
