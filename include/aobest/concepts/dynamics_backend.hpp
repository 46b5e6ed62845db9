#pragma once
// Concept `DynamicsBackend`: the belief dynamics of the paper (Eq. 4 without
// measurement update) and the `integrate` step of Algorithm 1.
//
// `propagate(from, control, to, workspace)` writes into `to` the belief
// reached from `from` under `control`, and returns the segment's integrated
// cost (Eq. 5) and how many particles it removed.
//
// Semantic contract:
//  - Deterministic: the same `from` and `control` give bit-identical `to` and
//    cost, whatever happened before in the workspace and whatever the number
//    of threads the workspace uses. Replaying a plan therefore reproduces its
//    stored beliefs.
//  - The backend object is immutable and may be shared by threads; all
//    mutable scratch (physics worlds, buffers, worker threads) lives in the
//    workspace, one per planner. `make_workspace()` is not in the hot loop.
//  - `time_step()` (s) is the fixed integration step; `duration(control)` (s)
//    the length of the segment a control drives, a whole multiple of it.

#include "aobest/concepts/belief.hpp"

#include <concepts>
#include <cstddef>

namespace aobest {

/// What one `propagate` call reports besides the child belief.
struct SegmentOutcome {
    double cost = 0.0;          ///< ∫ ℓ dt over the segment (Eq. 5)
    std::size_t removed = 0;    ///< particles removed during the segment
    bool in_bounds = true;      ///< false when the segment left the bounded state space
};

template <class D>
concept DynamicsBackend = requires(const D& dynamics, const typename D::belief_type& from,
                                   const typename D::control_type& control, typename D::belief_type& to,
                                   typename D::workspace_type& workspace) {
    requires Belief<typename D::belief_type>;
    requires std::copyable<typename D::control_type>;
    { dynamics.make_workspace() } -> std::same_as<typename D::workspace_type>;
    { dynamics.propagate(from, control, to, workspace) } -> std::same_as<SegmentOutcome>;
    { dynamics.time_step() } -> std::convertible_to<double>;
    { dynamics.duration(control) } -> std::convertible_to<double>;
};

}  // namespace aobest
