#pragma once
// Replays a control sequence from a start belief through any dynamics
// backend. Because propagation is deterministic, replaying a plan's controls
// from its first belief reproduces every stored knot belief bit for bit.
//
// A segment that leaves the dynamics' bounded state space (a plan made
// under other bounds) ends the replay: the backend did not propagate it, and
// the segments after it would start from a belief the plan never reached.
// `left_bounds_segment` then names it, and `beliefs` ends at its start.

#include "aobest/concepts/dynamics_backend.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace aobest {

template <DynamicsBackend Dynamics>
struct Replay {
    /// the start, then one per control replayed (all of them unless the
    /// replay left the bounds)
    std::vector<typename Dynamics::belief_type> beliefs;
    double cost = 0.0;  ///< of the segments replayed
    /// the first control whose segment left the bounds; none if every one
    /// stayed in
    std::optional<std::size_t> left_bounds_segment;

    [[nodiscard]] bool complete() const noexcept { return !left_bounds_segment; }
};

template <DynamicsBackend Dynamics>
Replay<Dynamics> replay(const Dynamics& dynamics, const typename Dynamics::belief_type& start,
                        const std::vector<typename Dynamics::control_type>& controls,
                        typename Dynamics::workspace_type& workspace) {
    Replay<Dynamics> out;
    out.beliefs.reserve(controls.size() + 1);
    out.beliefs.push_back(start);
    for (std::size_t i = 0; i < controls.size(); ++i) {
        typename Dynamics::belief_type next;
        const SegmentOutcome outcome = dynamics.propagate(out.beliefs.back(), controls[i], next, workspace);
        if (!outcome.in_bounds) {
            out.left_bounds_segment = i;
            break;
        }
        out.cost += outcome.cost;
        out.beliefs.push_back(std::move(next));
    }
    return out;
}

}  // namespace aobest
