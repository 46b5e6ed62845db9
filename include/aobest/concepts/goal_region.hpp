#pragma once
// Concept `GoalRegion<G, B>`: the end-game region 𝒢 of the paper (Def. 2).
//
// Semantic contract: `contains` is a pure, thread-safe function of the belief
// value. A planner stops at the first node whose belief it contains, so a
// region should only contain beliefs that stay in it when the plan ends there
// (for assembly: particles and set point at rest, see ParticleGoalBall).

#include "aobest/concepts/belief.hpp"

#include <concepts>

namespace aobest {

template <class G, class B>
concept GoalRegion = Belief<B> && requires(const G& goal, const B& belief) {
    { goal.contains(belief) } -> std::convertible_to<bool>;
};

/// Refinement `ApproachableGoal`: `near(belief)` says that stopping there may
/// reach the goal. It only decides where B-EST spends the extra stop
/// expansions; the goal itself is still decided by `contains`.
template <class G, class B>
concept ApproachableGoal = GoalRegion<G, B> && requires(const G& goal, const B& belief) {
    { goal.near(belief) } -> std::convertible_to<bool>;
};

/// Refinement `GuidedGoal`: `distance(belief)` >= 0 estimates how far the
/// belief is from the goal (0 once the particles are inside, rest aside).
/// B-EST expands the closest nodes more often (goal bias, after the guided
/// EST the paper cites, Phillips et al. 2004); completeness still comes from
/// the uniform cell draws.
template <class G, class B>
concept GuidedGoal = GoalRegion<G, B> && requires(const G& goal, const B& belief) {
    { goal.distance(belief) } -> std::convertible_to<double>;
};

/// Refinement `TargetGoal`: `target()` is a point of the belief's projection
/// space to steer toward, to reach the goal (B-EST's goal steering,
/// BestParams::goal_steer_share, with a `SteeringSampler`).
template <class G, class B>
concept TargetGoal = GuidedGoal<G, B> && requires(const G& goal) {
    { goal.target() } -> std::same_as<typename B::projection_type>;
};

}  // namespace aobest
