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

#include <concepts>
#include <cstddef>

namespace aobest {

class Rng;  // sampling/random.hpp

template <class M, class Point>
concept CellMap = requires(M& map, const M& const_map, const Point& point, double cost, std::size_t node, Rng& rng) {
    { map.insert(node, point, cost) } -> std::same_as<void>;
    { const_map.sample(rng) } -> std::same_as<std::size_t>;
    { map.clear() } -> std::same_as<void>;
    { map.set_cost_cell_size(cost) } -> std::same_as<void>;
};

/// Refinement `SpreadCellMap`: the map can also key a node by the spread of
/// its belief (`insert(node, point, cost, spread)`, spread >= 0), an axis that
/// `set_spread_cell_size(size)` turns on (> 0) or off (0), like the cost
/// axis. Two beliefs with the same mean but one localised by contact and one
/// not then fall into different cells, so EST's preference for sparse cells
/// also rewards localisation.
template <class M, class Point>
concept SpreadCellMap = CellMap<M, Point> && requires(M& map, const Point& point, double value, std::size_t node) {
    { map.insert(node, point, value, value) } -> std::same_as<void>;
    { map.set_spread_cell_size(value) } -> std::same_as<void>;
};

}  // namespace aobest
