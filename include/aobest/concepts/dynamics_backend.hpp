#pragma once
// Concept `DynamicsBackend`: the belief dynamics of the paper (Eq. 4 without
// measurement update) and the `integrate` step of Algorithm 1.
//
// `propagate(from, control, to, workspace)` writes into `to` the belief
// reached from `from` under `control`, and returns the segment's integrated
// cost (Eq. 5) and how many particles it removed.
//
// `to` is overwritten entirely: B-EST hands in the child of its last
// expansion, not a default-made belief, so a field `propagate` leaves alone
// keeps a stale value (the conformance of a backend checks it against a
// belief with every field stale, tests/unit/assembly/assembly_dynamics.cpp).
//
// Semantic contract:
//  - Deterministic: the same `from` and `control` give bit-identical `to` and
//    cost, whatever happened before in the workspace and whatever the number
//    of threads the workspace uses. Replaying a plan therefore reproduces its
//    stored beliefs.
//  - The backend object is immutable and may be shared by threads; all
//    mutable scratch (physics worlds, buffers, worker threads) lives in the
//    workspace, one per planner (one per expansion of a batch: with
//    `batch_size > 1` B-EST calls `propagate` concurrently on the one const
//    backend, each call with its own workspace). `make_workspace()` is not
//    in the hot loop.
//  - The planner takes the backend by value and keeps its workspaces in a
//    vector: both must be movable.
//  - `duration(control)` (s) is the length of the segment a control drives.
//  - Controls are plain values (`std::semiregular`): the planner keeps one
//    per tree node and fills default-made ones as it draws them.

#include "aobest/concepts/belief.hpp"

#include <concepts>
#include <cstddef>
#include <limits>

namespace aobest {

class ThreadPool;  // thread_pool.hpp

/// What one `propagate` call reports besides the child belief.
struct SegmentOutcome {
    double cost = 0.0;          ///< ∫ ℓ dt over the segment (Eq. 5)
    std::size_t removed = 0;    ///< particles removed during the segment
    bool in_bounds = true;      ///< false when the segment left the bounded state space
    /// true when the backend stopped simulating because `SegmentLimits` made
    /// the child invalid: `to` is then not a belief to keep, and cost and
    /// removed count only what was simulated.
    bool abandoned = false;
    /// With `SegmentLimits::guard_force` (`GuardedDynamics`): the first step
    /// k, 0 < k < steps, at which the guard measure rose to the guard, or 0
    /// when it did not (the stop of a guarded move: the control cut there,
    /// `truncated(from, control, k)`, ends where contact begins).
    std::size_t guard_step = 0;
};

/// What the planner's isValid will accept of a segment, told to the backend
/// beforehand so that it can stop simulating a child that is already lost.
struct SegmentLimits {
    /// a child with fewer alive particles is rejected (0: no limit)
    std::size_t min_alive = 0;
    /// a segment whose cost reaches this is rejected (the AO-x bound minus
    /// the parent's cost-to-come)
    double max_cost = std::numeric_limits<double>::infinity();
    /// > 0: report `SegmentOutcome::guard_step` for this level of the
    /// dynamics' guard measure (the assembly model: the mean |f| of h over
    /// the alive particles, N); 0: no guard. Changes nothing else.
    double guard_force = 0.0;
};

template <class D>
concept DynamicsBackend = requires(const D& dynamics, const typename D::belief_type& from,
                                   const typename D::control_type& control, typename D::belief_type& to,
                                   typename D::workspace_type& workspace) {
    requires Belief<typename D::belief_type>;
    requires std::semiregular<typename D::control_type>;
    requires std::move_constructible<D>;
    requires std::movable<typename D::workspace_type>;
    { dynamics.make_workspace() } -> std::same_as<typename D::workspace_type>;
    { dynamics.propagate(from, control, to, workspace) } -> std::same_as<SegmentOutcome>;
    { dynamics.duration(control) } -> std::convertible_to<double>;
};

/// Refinement `PoolDynamics`: `make_workspace(pool)` gives a workspace that
/// runs its parallel work on the caller's thread pool (`nullptr`: on the
/// calling thread alone). A planner that also runs expansions concurrently
/// then owns the one pool of the process: it hands it to the workspace of a
/// lone expansion, and a null pool to each of a concurrent batch, so the two
/// levels never nest and never oversubscribe the cores.
template <class D>
concept PoolDynamics = DynamicsBackend<D> && requires(const D& dynamics, ThreadPool* pool) {
    { dynamics.make_workspace(pool) } -> std::same_as<typename D::workspace_type>;
};

/// Refinement `AbandoningDynamics`: `propagate(from, control, to, workspace,
/// limits)` may stop as soon as the child breaks `limits` for certain, and
/// then says so in `SegmentOutcome::abandoned`. A child it does not abandon
/// is bit-identical to the one of the four-argument call, so the planner's
/// tree does not change; only the physics time spent on rejected children
/// does.
template <class D>
concept AbandoningDynamics =
    DynamicsBackend<D> && requires(const D& dynamics, const typename D::belief_type& from,
                                   const typename D::control_type& control, typename D::belief_type& to,
                                   typename D::workspace_type& workspace, const SegmentLimits& limits) {
        { dynamics.propagate(from, control, to, workspace, limits) } -> std::same_as<SegmentOutcome>;
    };

/// Refinement `GuardedDynamics`: guarded moves. Given
/// `SegmentLimits::guard_force`, `propagate` reports where the segment's
/// guard measure first rose to it (`SegmentOutcome::guard_step`), and
/// `truncated(from, control, steps)` is the control that drives the first
/// `steps` steps of `control` from `from`: the move stopped where contact
/// began, which B-EST then expands as a control of its own
/// (BestParams::guard_force_N).
template <class D>
concept GuardedDynamics =
    AbandoningDynamics<D> && requires(const D& dynamics, const typename D::belief_type& from,
                                      const typename D::control_type& control, std::size_t steps) {
        { dynamics.truncated(from, control, steps) } -> std::same_as<typename D::control_type>;
    };

}  // namespace aobest
