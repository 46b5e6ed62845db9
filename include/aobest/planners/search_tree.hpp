#pragma once
// The search tree of B-EST: nodes referred to by index, parents before
// children. Each node stores its belief by value (for the particle belief:
// one array of N particles, 128 B each) and nothing that follows from the
// path: a node's time is its controls' durations summed from the root.
// The nodes live in a deque, which grows by fixed blocks without moving
// them: a vector's doubling would leave up to one node's worth of capacity
// unused per node, and move every belief at each growth.

#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

namespace aobest {

template <class BeliefT, class ControlT>
class SearchTree {
public:
    static constexpr std::size_t no_parent = std::numeric_limits<std::size_t>::max();

    struct Node {
        BeliefT belief;
        ControlT control{};          ///< the edge from the parent (unused at the root)
        std::size_t parent = no_parent;
        double cost = 0.0;           ///< cost-to-come from the root
    };

    void reset(BeliefT root) {
        nodes_.clear();
        nodes_.push_back(Node{std::move(root), ControlT{}, no_parent, 0.0});
    }

    std::size_t add(BeliefT belief, const ControlT& control, std::size_t parent, double cost) {
        nodes_.push_back(Node{std::move(belief), control, parent, cost});
        return nodes_.size() - 1;
    }

    /// Trajectory time at node `i`: `duration(control)` summed over the
    /// edges from the root, in root-to-leaf order (each level adds its
    /// segment to its parent's time, so a replay gets the same doubles).
    template <class Duration>
    [[nodiscard]] double time_at(std::size_t i, const Duration& duration) const {
        return i == 0 ? 0.0 : time_at(nodes_[i].parent, duration) + duration(nodes_[i].control);
    }

    /// Keeps the root and the nodes with cost < bound whose parents are kept,
    /// compacting in place (order and relative indices preserved).
    void prune_above(double bound) {
        std::vector<std::size_t> new_index(nodes_.size(), no_parent);
        std::size_t kept = 0;
        for (std::size_t i = 0; i < nodes_.size(); ++i) {
            Node& n = nodes_[i];
            const bool keep = i == 0 || (n.cost < bound && new_index[n.parent] != no_parent);
            if (!keep) continue;
            if (i != 0) n.parent = new_index[n.parent];
            new_index[i] = kept;
            if (kept != i) nodes_[kept] = std::move(n);
            ++kept;
        }
        nodes_.resize(kept);
    }

    [[nodiscard]] const Node& operator[](std::size_t i) const { return nodes_[i]; }
    [[nodiscard]] std::size_t size() const noexcept { return nodes_.size(); }
    [[nodiscard]] const std::deque<Node>& nodes() const noexcept { return nodes_; }

    /// Indices from the root to `leaf`, inclusive.
    [[nodiscard]] std::vector<std::size_t> path_to(std::size_t leaf) const {
        std::vector<std::size_t> path;
        for (std::size_t i = leaf; i != no_parent; i = nodes_[i].parent) path.push_back(i);
        return {path.rbegin(), path.rend()};
    }

private:
    std::deque<Node> nodes_;
};

}  // namespace aobest
