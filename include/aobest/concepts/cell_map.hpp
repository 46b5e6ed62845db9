#pragma once
// Concept `CellMap<M, Point>`: the data structure behind sampleWeighted
// (paper, Sec. V): tree nodes grouped into the cells of a coarse grid over a
// projection of the belief; sampling picks an occupied cell uniformly, then a
// node in it uniformly, which favours sparsely covered regions.
//
// Semantic contract:
//  - `insert(node, point, cost)` files node index `node` under the cell of
//    `point` (and of `cost` when the cost axis is on); amortised O(1).
//  - `sample(rng)` returns an inserted node index, amortised O(1); it must not
//    be called on an empty map. Same insertions and same rng: same result.
//  - `set_cost_cell_size(size)`: 0 turns the cost axis off, > 0 turns it on
//    with that cell size; takes effect for nodes inserted afterwards, so
//    callers clear and re-insert (AO-x does after each solution).

#include "aobest/sampling/random.hpp"

#include <concepts>
#include <cstddef>

namespace aobest {

template <class M, class Point>
concept CellMap = requires(M& map, const M& const_map, const Point& point, double cost, std::size_t node, Rng& rng) {
    { map.insert(node, point, cost) } -> std::same_as<void>;
    { const_map.sample(rng) } -> std::same_as<std::size_t>;
    { map.clear() } -> std::same_as<void>;
    { map.set_cost_cell_size(cost) } -> std::same_as<void>;
    { const_map.node_count() } -> std::convertible_to<std::size_t>;
    { const_map.cell_count() } -> std::convertible_to<std::size_t>;
};

}  // namespace aobest
