#pragma once
// Monte-Carlo evaluation of a plan (paper, Sec. VI-C): replay its set-point
// trajectory open loop on M fresh particles drawn from the start distribution
// with a seed of their own. A rollout succeeds when its particle ends the plan
// alive (never over the wrench limit) and inside the goal ball at rest.
// The M rollouts are one M-particle belief: particles are independent, so
// this is M separate executions, propagated in parallel.

#include "aobest/belief/grasp_noise.hpp"
#include "aobest/concepts/dynamics_backend.hpp"
#include "aobest/errors.hpp"
#include "aobest/models/particle_goal_ball.hpp"
#include "aobest/sampling/set_point_ramp.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aobest {

struct EvaluationResult {
    std::size_t rollouts = 0;
    std::size_t successes = 0;
    std::size_t removed = 0;  ///< rollouts that broke the wrench limit

    [[nodiscard]] double success_rate() const noexcept {
        return rollouts == 0 ? 0.0 : static_cast<double>(successes) / static_cast<double>(rollouts);
    }
};

/// Start distribution of an evaluation: the same as the planner's.
struct StartDistribution {
    Pose set_point;
    GraspNoise noise;
    DofProjection dof = DofProjection::planar3;
};

template <DynamicsBackend Dynamics>
    requires std::same_as<typename Dynamics::belief_type, ParticleBelief> &&
             std::same_as<typename Dynamics::control_type, SetPointRamp>
EvaluationResult evaluate_plan(const Dynamics& dynamics, const std::vector<SetPointRamp>& controls,
                               const StartDistribution& start, const ParticleGoalBall& goal, std::size_t rollouts,
                               std::uint64_t seed, typename Dynamics::workspace_type& workspace) {
    require_nonzero_count("rollouts", rollouts);
    Rng rng(seed);
    ParticleBelief belief = sample_start_belief(start.set_point, start.noise, start.dof, rollouts, rng);
    ParticleBelief next;
    for (const auto& u : controls) {
        dynamics.propagate(belief, u, next, workspace);
        std::swap(belief, next);
    }
    EvaluationResult result;
    result.rollouts = rollouts;
    for (const auto& p : belief.particles) {
        result.successes += goal.reached(p) ? 1U : 0U;
        result.removed += p.alive ? 0U : 1U;
    }
    return result;
}

}  // namespace aobest
