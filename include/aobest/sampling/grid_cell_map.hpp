#pragma once
// GridCellMap: the coarse grid of sampleWeighted (paper, Sec. V). Models
// `CellMap<GridCellMap<Dim>, Eigen::Matrix<double, Dim, 1>>`.
//
// Only occupied cells are stored, in the order they were first occupied, so
// drawing a uniform occupied cell and then a uniform node in it is O(1), and
// the sequence of draws depends only on the insertions and the rng (the hash
// table serves look-ups only, never iteration).

#include "aobest/errors.hpp"
#include "aobest/sampling/random.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

namespace aobest {

template <int Dim>
class GridCellMap {
public:
    using point_type = Eigen::Matrix<double, Dim, 1>;

    /// `cell_size[i]` > 0 is the edge of a cell along axis i; +inf ignores
    /// that axis (e.g. the locked axes of a DoF projection).
    explicit GridCellMap(const point_type& cell_size) : cell_size_(cell_size) {
        for (int i = 0; i < Dim; ++i) {
            const double s = cell_size[i];
            if (!(s > 0.0))  // refuses NaN too
                detail::refuse("cell_size[" + std::to_string(i) + "]", detail::describe(s), "must be > 0 (or +inf)");
        }
    }

    void insert(std::size_t node, const point_type& point, double cost) { insert(node, point, cost, 0.0); }

    /// Also keyed by the belief's spread when the spread axis is on (models
    /// `SpreadCellMap`).
    void insert(std::size_t node, const point_type& point, double cost, double spread) {
        const Key key = key_of(point, cost, spread);
        const auto [it, inserted] = index_.try_emplace(key, cells_.size());
        if (inserted) cells_.emplace_back();
        cells_[it->second].push_back(node);
        ++nodes_;
    }

    /// A uniformly drawn occupied cell, then a uniformly drawn node in it.
    [[nodiscard]] std::size_t sample(Rng& rng) const {
        const auto& cell = cells_[static_cast<std::size_t>(rng.below(cells_.size()))];
        return cell[static_cast<std::size_t>(rng.below(cell.size()))];
    }

    void clear() {
        index_.clear();
        cells_.clear();
        nodes_ = 0;
    }

    /// 0 switches the cost axis off; > 0 switches it on with that cell size.
    void set_cost_cell_size(double size) {
        require_non_negative("cost_cell_size", size);
        cost_cell_size_ = size;
    }

    /// 0 switches the spread axis off; > 0 switches it on with that cell size.
    void set_spread_cell_size(double size) {
        require_non_negative("spread_cell_size", size);
        spread_cell_size_ = size;
    }

    [[nodiscard]] std::size_t node_count() const noexcept { return nodes_; }
    [[nodiscard]] std::size_t cell_count() const noexcept { return cells_.size(); }
    [[nodiscard]] const point_type& cell_size() const noexcept { return cell_size_; }

private:
    using Key = std::array<std::int64_t, Dim + 2>;  // the point's axes, cost, spread

    struct KeyHash {
        std::size_t operator()(const Key& key) const noexcept {
            std::uint64_t h = 0x243F6A8885A308D3ULL;
            for (const std::int64_t k : key) {
                h ^= static_cast<std::uint64_t>(k) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
            }
            return static_cast<std::size_t>(h);
        }
    };

    static std::int64_t bucket(double value, double size) {
        if (!std::isfinite(size) || !std::isfinite(value)) return 0;
        constexpr double limit = 1e15;  // keeps the cast defined for any input
        return static_cast<std::int64_t>(std::floor(std::clamp(value / size, -limit, limit)));
    }

    [[nodiscard]] Key key_of(const point_type& point, double cost, double spread) const {
        Key key{};
        for (int i = 0; i < Dim; ++i) key[static_cast<std::size_t>(i)] = bucket(point[i], cell_size_[i]);
        key[Dim] = cost_cell_size_ > 0.0 ? bucket(cost, cost_cell_size_) : 0;
        key[Dim + 1] = spread_cell_size_ > 0.0 ? bucket(spread, spread_cell_size_) : 0;
        return key;
    }

    point_type cell_size_;
    double cost_cell_size_ = 0.0;
    double spread_cell_size_ = 0.0;
    std::unordered_map<Key, std::size_t, KeyHash> index_;
    std::vector<std::vector<std::size_t>> cells_;
    std::size_t nodes_ = 0;
};

}  // namespace aobest
