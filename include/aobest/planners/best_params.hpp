#pragma once
// BestParams: B-EST's set-up (planners/best.hpp), plain data that a scene
// file fills without pulling in the planner; and `algorithm1`, the set-up of
// the paper's Algorithm 1 as written.

#include "aobest/detail/thread_limit.hpp"
#include "aobest/errors.hpp"

#include <cstddef>

namespace aobest {

struct BestParams {
    /// isValid: the fraction of the N particles that must survive, in (0, 1].
    /// A node below the goal's γ can never reach the goal; default 1 keeps
    /// only beliefs in which no particle broke the wrench limit.
    double min_surviving_fraction = 1.0;
    /// T_max of the paper (Sec. III-B): longest trajectory considered, > 0.
    double max_plan_duration_s = 30.0;
    /// Resolution of the cost axis AO-x adds: cell size = bound / cost_cells, > 0.
    double cost_cells = 8.0;
    /// Share of the parents drawn from the nodes closest to the goal, in [0, 1).
    double goal_bias = 0.1;
    /// Expand each new node near the goal with the stop controls too (needs an
    /// `ApproachableGoal` and a `StoppingSampler`).
    bool stop_near_goal = true;
    /// Hold the set point still this long at a node in the goal, >= 0 s (needs
    /// a `HoldingSampler`): the solution is the node after the hold, if it is
    /// in the goal too. 0 ends the plan where the goal is first met, as in the
    /// paper. A departure for robustness: a grasp the planner did not sample
    /// settles more slowly than the planned ones, and the robot holding its
    /// last set point gives it that time.
    double goal_hold_s = 0.0;
    /// How many of the closest nodes the goal bias draws from, >= 1.
    std::size_t guide_nodes = 8;
    /// Edge of the cells along the belief's spread (`SpreadBelief`,
    /// `SpreadCellMap`), > 0 in the belief's units (m for particles), or 0
    /// for cells over the projection (and cost) alone, as in the paper.
    double spread_cell = 0.0;
    /// Share of the expansions drawn as RRT does, in [0, 1): the node whose
    /// projection is nearest a random target, with a control steered toward
    /// it (needs a `SteeringSampler`). 0 draws every expansion as EST does.
    double directed_share = 0.0;
    /// Share of the parents the goal bias draws whose control steers toward
    /// the goal's target instead of being drawn at random, in [0, 1] (needs a
    /// `TargetGoal` and a `SteeringSampler`; 0: off, as in the paper).
    double goal_steer_share = 0.0;
    /// Guarded moves, >= 0 (0: off, as in the paper; needs `GuardedDynamics`):
    /// when a drawn control's segment rises to this level of the dynamics'
    /// guard measure (the assembly model: the particles' mean spring force,
    /// N), the control cut at that step is expanded too, as an expansion of
    /// its own. A random move that runs into contact then also leaves the
    /// node where contact began, which the sampler cannot aim for.
    double guard_force_N = 0.0;
    /// Expansions drawn together and integrated concurrently, >= 1. All
    /// parents of a batch are drawn before any of its children joins the
    /// tree, so the tree depends on the batch size (1: Algorithm 1 as
    /// written) but not on the threads.
    std::size_t batch_size = 1;
    /// Threads B-EST integrates on, counting the caller, >= 1: the
    /// expansions of a batch when batch_size > 1, else the particles of the
    /// one expansion. One pool serves both levels (the dynamics takes it
    /// through `PoolDynamics`), so they never nest; the tree does not depend
    /// on it.
    std::size_t threads = 1;
    /// Tell the dynamics isValid's limits before integrating, so that it stops
    /// a segment once the child is lost (`AbandoningDynamics`), and skip the
    /// physics of a segment that ends past T_max. The tree is the same either
    /// way; false simulates every segment to its end, as Algorithm 1 reads.
    bool abandon_lost_segments = true;

    void validate() const {
        require_in_left_open("planner.min_surviving_fraction", min_surviving_fraction, 0.0, 1.0);
        require_non_negative("planner.goal_bias", goal_bias);
        if (!(goal_bias < 1.0))
            detail::refuse("planner.goal_bias", detail::describe(goal_bias), "must be < 1: the cells keep the tree complete");
        require_nonzero_count("planner.guide_nodes", guide_nodes);
        require_non_negative("planner.spread_cell", spread_cell);
        require_non_negative("planner.directed_share", directed_share);
        if (!(directed_share < 1.0))
            detail::refuse("planner.directed_share", detail::describe(directed_share),
                           "must be < 1: the cells keep the tree complete");
        require_non_negative("planner.guard_force_N", guard_force_N);
        require_non_negative("planner.goal_steer_share", goal_steer_share);
        if (goal_steer_share > 1.0)
            detail::refuse("planner.goal_steer_share", detail::describe(goal_steer_share), "must be <= 1");
        require_nonzero_count("planner.batch_size", batch_size);
        require_thread_count("planner.threads", threads);
        require_positive("planner.max_plan_duration_s", max_plan_duration_s);
        require_non_negative("planner.goal_hold_s", goal_hold_s);
        if (!(goal_hold_s < max_plan_duration_s))
            detail::refuse("planner.goal_hold_s", detail::describe(goal_hold_s),
                           "must be < planner.max_plan_duration_s = " + detail::describe(max_plan_duration_s));
        require_positive("planner.cost_cells", cost_cells);
    }
};

/// The paper's Algorithm 1 as written, from `params`: parents through the
/// cells only, random controls only (none cut by a guard, none steered), one expansion at
/// a time, the plan ended
/// where the goal is first met. The isValid
/// limits (survivors, T_max, cost bound) are kept; threads and abandoning
/// lost segments do not change the tree and are kept too.
[[nodiscard]] inline BestParams algorithm1(BestParams params) {
    params.goal_bias = 0.0;
    params.stop_near_goal = false;
    params.goal_hold_s = 0.0;
    params.spread_cell = 0.0;
    params.directed_share = 0.0;
    params.guard_force_N = 0.0;
    params.goal_steer_share = 0.0;
    params.batch_size = 1;
    return params;
}

}  // namespace aobest
