#pragma once
// Monte-Carlo evaluation of a plan (paper, Sec. VI-C): replay its set-point
// trajectory open loop on M fresh particles drawn from the start distribution
// with a seed of their own. The M rollouts are one M-particle belief:
// particles are independent, so this is M separate executions, propagated
// in parallel.
//
// Two readings of a rollout's success:
//  - strict (the paper's model, and its Monte-Carlo figures): the rollout
//    fails the moment h passes the wrench limit (the particle is removed);
//    otherwise it succeeds when it ends inside the goal ball at rest;
//  - as executed (a robot that does not watch the limit): the plan runs to
//    its end whatever the wrench; success = inside the goal ball at rest.
// A rollout that never passes the limit moves the same under both, so one
// as-executed run with each rollout's peak wrench gives both readings:
// strict success = as-executed success and a peak within the limit.
//
// A plan whose set point leaves the dynamics' bounds (a plan made under other
// bounds, or rolled out on a scene with tighter ones) cannot be executed
// there: the dynamics refuses the segment without moving anything. The
// evaluation stops at that segment and every rollout fails under both
// readings, with the segment in `RolloutRecord::out_of_bounds_segment`, the
// set point being the same for all rollouts.

#include "aobest/assembly/assembly_dynamics.hpp"
#include "aobest/assembly/grasp_noise.hpp"
#include "aobest/assembly/particle_goal_ball.hpp"
#include "aobest/assembly/set_point_ramp.hpp"
#include "aobest/errors.hpp"

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

namespace aobest {

/// Which readings an evaluation computes.
enum class EvaluationSemantics {
    strict,       ///< the paper's: particles removed at the wrench limit
    as_executed,  ///< the plan runs to its end whatever the wrench
    both,         ///< one as-executed run; the strict reading from its peaks
};

/// "strict", "as-executed" or "both".
[[nodiscard]] constexpr std::string_view to_string(EvaluationSemantics s) noexcept {
    switch (s) {
        case EvaluationSemantics::strict: return "strict";
        case EvaluationSemantics::as_executed: return "as-executed";
        case EvaluationSemantics::both: break;
    }
    return "both";
}

/// One rollout of an evaluation: its grasp, and how it ended.
struct RolloutRecord {
    Pose grasp_error;      ///< the fresh grasp E
    WrenchPeak peak;       ///< as executed: the largest |f| and |τ| of h met (strict: not kept)
    /// the first segment by whose end the strict reading had removed the
    /// rollout (h past the wrench limit); none if it never did
    std::optional<std::size_t> over_limit_segment;
    /// the segment whose set point left the dynamics' bounds, where the
    /// rollout stopped; none if the whole plan ran
    std::optional<std::size_t> out_of_bounds_segment;
    double goal_distance_m = 0.0;  ///< d(x_o, x_goal) at the end (or where it stopped)
    bool at_rest = false;          ///< within the goal's rest speeds at the end (or where it stopped)
    /// alive, at rest and in the goal ball at the plan's end; false when the
    /// plan left the bounds before its end
    bool assembled = false;

    /// Success under `reading`: assembled, and under the strict reading
    /// never over the wrench limit (`both` reads strictly).
    [[nodiscard]] bool succeeded(EvaluationSemantics reading) const noexcept {
        return assembled && !out_of_bounds_segment &&
               (reading == EvaluationSemantics::as_executed || !over_limit_segment);
    }
};

struct EvaluationResult {
    EvaluationSemantics semantics = EvaluationSemantics::both;
    std::size_t rollouts = 0;
    /// strict: never over the wrench limit and in the goal at rest at the end
    std::size_t successes = 0;
    /// as executed: in the goal at rest at the end, whatever the wrench met
    std::size_t successes_as_executed = 0;
    /// rollouts removed in the strict reading: h passed the wrench limit at
    /// some instant (or, rarely, the state stopped being finite)
    std::size_t over_limit = 0;
    /// rollouts stopped where the plan's set point left the bounds (all of
    /// them or none: the set point is the same for all)
    std::size_t out_of_bounds = 0;
    /// per rollout, in the order of the draws
    std::vector<RolloutRecord> records;

    [[nodiscard]] bool has_strict() const noexcept { return semantics != EvaluationSemantics::as_executed; }
    [[nodiscard]] bool has_as_executed() const noexcept { return semantics != EvaluationSemantics::strict; }
    /// The strict success rate (NaN when not computed).
    [[nodiscard]] double success_rate() const noexcept { return has_strict() ? rate(successes) : nan(); }
    /// The as-executed success rate (NaN when not computed).
    [[nodiscard]] double success_rate_as_executed() const noexcept {
        return has_as_executed() ? rate(successes_as_executed) : nan();
    }
    /// The success rate under `reading` (`both` reads strictly).
    [[nodiscard]] double success_rate(EvaluationSemantics reading) const noexcept {
        return reading == EvaluationSemantics::as_executed ? success_rate_as_executed() : success_rate();
    }

private:
    [[nodiscard]] double rate(std::size_t count) const noexcept {
        return rollouts == 0 ? 0.0 : static_cast<double>(count) / static_cast<double>(rollouts);
    }
    [[nodiscard]] static double nan() noexcept { return std::numeric_limits<double>::quiet_NaN(); }
};

/// Start distribution of an evaluation: the same as the planner's.
struct StartDistribution {
    Pose set_point;
    GraspNoise noise;
    DofProjection dof = DofProjection::planar3;
    ContactSpread contact;  ///< each rollout's contact parameters (empty: the scene's)
};

template <ContactEngine Engine, class Cost>
EvaluationResult evaluate_plan(const AssemblyDynamics<Engine, Cost>& dynamics,
                               const std::vector<SetPointRamp>& controls, const StartDistribution& start,
                               const ParticleGoalBall& goal, std::size_t rollouts, std::uint64_t seed,
                               typename AssemblyDynamics<Engine, Cost>::workspace_type& workspace,
                               EvaluationSemantics semantics = EvaluationSemantics::both) {
    require_nonzero_count("rollouts", rollouts);
    Rng rng(seed);
    ParticleBelief belief = sample_start_belief(start.set_point, start.noise, start.dof, rollouts, rng,
                                                BeliefSampling::independent, start.contact);
    ParticleBelief next;
    const bool executed = semantics != EvaluationSemantics::strict;
    // The workspace goes back to the paper's model however this ends.
    struct Modelled {
        typename AssemblyDynamics<Engine, Cost>::workspace_type& ws;
        ~Modelled() { ws.run_as_modelled(); }
    } restore{workspace};
    if (executed) workspace.run_as_executed(rollouts);
    const WrenchLimits& limits = dynamics.params().limits;
    std::vector<RolloutRecord> records(rollouts);
    for (std::size_t i = 0; i < rollouts; ++i) records[i].grasp_error = belief.grasp_error(i);
    std::optional<std::size_t> left_bounds;
    for (std::size_t segment = 0; segment < controls.size(); ++segment) {
        // Out of bounds nothing moved, and the segments after it would start
        // from a set point the plan never had: the rollouts stop here.
        if (!dynamics.propagate(belief, controls[segment], next, workspace).in_bounds) {
            left_bounds = segment;
            break;
        }
        std::swap(belief, next);
        for (std::size_t i = 0; i < rollouts; ++i) {
            RolloutRecord& r = records[i];
            if (r.over_limit_segment) continue;
            // Removed in the strict reading: by the limit, or by a state that
            // stopped being finite (which removes as executed too).
            if (!belief.particles[i].alive || (executed && workspace.peaks()[i].exceeds(limits)))
                r.over_limit_segment = segment;
        }
    }
    EvaluationResult result;
    result.semantics = semantics;
    result.rollouts = rollouts;
    for (std::size_t i = 0; i < rollouts; ++i) {
        const Particle& p = belief.particles[i];
        RolloutRecord& r = records[i];
        if (executed) r.peak = workspace.peaks()[i];
        r.out_of_bounds_segment = left_bounds;
        r.goal_distance_m = goal.distance(p);
        r.at_rest = goal.at_rest(p.twist);
        r.assembled = !left_bounds && goal.reached(p);
        result.over_limit += r.over_limit_segment ? 1U : 0U;
        result.out_of_bounds += r.out_of_bounds_segment ? 1U : 0U;
        result.successes += r.succeeded(EvaluationSemantics::strict) ? 1U : 0U;
        result.successes_as_executed += executed && r.succeeded(EvaluationSemantics::as_executed) ? 1U : 0U;
    }
    result.records = std::move(records);
    return result;
}

}  // namespace aobest
