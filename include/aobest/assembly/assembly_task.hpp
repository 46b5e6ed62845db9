#pragma once
// AssemblyTask: everything about one assembly problem besides the physics
// engine's scene: start and goal, uncertainty, gains and limits, and the
// planner's set-up. Scenes (the toy peg, the scene files) fill one;
// `make_problem` (assembly/assembly_problem.hpp) turns it and a contact engine
// into the models plans are planned and judged on, and the planner.

#include "aobest/assembly/assembly_dynamics.hpp"
#include "aobest/assembly/grasp_noise.hpp"
#include "aobest/assembly/monte_carlo.hpp"
#include "aobest/assembly/particle_goal_ball.hpp"
#include "aobest/assembly/piecewise_linear_velocity.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/planners/best_params.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace aobest {

/// Margins the planner keeps (departures from the paper, all off at 1): it
/// plans against a stricter problem than the one its plans are judged on, so
/// that grasps it did not sample still fit.
struct PlanningMargins {
    double wrench_fraction = 1.0;       ///< plan with the wrench limit times this, in (0, 1]
    double noise_scale = 1.0;           ///< draw the planning grasps with the noise times this, > 0
    double goal_radius_fraction = 1.0;  ///< plan into the goal ball of radius times this, in (0, 1]

    void validate() const {
        require_in_left_open("planner.wrench_fraction", wrench_fraction, 0.0, 1.0);
        require_positive("planner.noise_scale", noise_scale);
        require_in_left_open("planner.goal_radius_fraction", goal_radius_fraction, 0.0, 1.0);
    }
};

struct AssemblyTask {
    std::string name;
    Pose start;                  ///< set point at the start (nominal object pose, at rest)
    GoalBallParams goal;
    GraspNoise noise;
    /// Model uncertainty: each particle's own contact parameters (empty: the
    /// scene's for all, the paper's model).
    ContactSpread contact_spread;
    /// How B-EST's N grasps are drawn (Monte-Carlo rollouts are always independent).
    BeliefSampling belief_sampling = BeliefSampling::stratified;
    DofProjection dof = DofProjection::planar3;
    AssemblyParams assembly;
    double time_rate_W = 0.01;   ///< l_min of the spring-work cost
    PlanningMargins margins;
    PiecewiseLinearVelocityParams sampler;
    double cell_position_m = 0.005;  ///< B-EST's cell edge on the free translational axes of `dof`
    double cell_rotation_rad = 0.1;  ///< and on its free rotational axes
    BestParams planner;

    /// The cell edge per projection axis; a locked axis of `dof` has none (+inf).
    [[nodiscard]] Vector6 cell_size() const {
        const AxisMask free = free_axes(dof);
        Vector6 size = Vector6::Constant(std::numeric_limits<double>::infinity());
        for (int a = 0; a < 6; ++a)
            if (free[static_cast<std::size_t>(a)]) size[a] = a < 3 ? cell_position_m : cell_rotation_rad;
        return size;
    }

    /// Refuses a start or a goal outside the set-point bounds: the planner
    /// could never leave the one nor reach the other.
    void require_poses_within_bounds() const {
        const SetPointBounds& b = assembly.bounds;
        for (const auto& [field, pose] : {std::pair{"start", &start}, std::pair{"goal", &goal.goal}}) {
            for (int a = 0; a < 3; ++a)
                if (!(pose->position[a] >= b.min_position_m[a] && pose->position[a] <= b.max_position_m[a]))
                    detail::refuse(std::string(field) + ".position_m[" + std::to_string(a) + "]",
                                   detail::describe(pose->position[a]),
                                   "lies outside the set-point bounds [" + detail::describe(b.min_position_m[a]) + ", " +
                                       detail::describe(b.max_position_m[a]) + "] (bounds.min_position_m, .max_position_m)");
            const double angle = rotation_log(pose->orientation * b.reference_orientation.conjugate()).norm();
            if (!(angle <= b.max_rotation_rad))
                detail::refuse(std::string(field) + ".rotation_rad", detail::describe(angle) + " rad",
                               "turns farther than bounds.max_rotation_rad = " + detail::describe(b.max_rotation_rad));
        }
    }

    /// Where plans are judged: the true start distribution.
    [[nodiscard]] StartDistribution start_distribution() const { return {start, noise, dof, contact_spread}; }

    /// The N-particle start belief of B-EST (grasps drawn with the noise
    /// times `margins.noise_scale`), or the one nominal particle of standard
    /// EST when `nominal` is set.
    [[nodiscard]] ParticleBelief start_belief(std::size_t particles, std::uint64_t seed, bool nominal = false) const {
        if (nominal) return nominal_start_belief(start);
        margins.validate();
        GraspNoise planning_noise = noise;
        planning_noise.translation_sigma_m *= margins.noise_scale;
        planning_noise.rotation_sigma_rad *= margins.noise_scale;
        Rng rng(seed);
        return sample_start_belief(start, planning_noise, dof, particles, rng, belief_sampling, contact_spread);
    }

    /// The model the planner integrates: the wrench limit times
    /// `margins.wrench_fraction`. Plans are rolled out on `assembly`.
    [[nodiscard]] AssemblyParams planning_assembly() const {
        margins.validate();
        AssemblyParams params = assembly;
        params.limits.max_force_N *= margins.wrench_fraction;
        params.limits.max_torque_Nm *= margins.wrench_fraction;
        return params;
    }

    /// The goal the planner plans into: the ball's radius times
    /// `margins.goal_radius_fraction`, approached (moved and turned) from
    /// the start. Plans are judged on `goal`.
    [[nodiscard]] GoalBallParams planning_goal() const {
        margins.validate();
        GoalBallParams params = goal;
        params.radius_m *= margins.goal_radius_fraction;
        const Vector3 way = goal.goal.position - start.position;
        params.approach = way.norm() > 0.0 ? (way / way.norm()).eval() : Vector3::Zero();
        const Vector3 turn = rotation_log(goal.goal.orientation * start.orientation.inverse());
        params.approach_rotation = turn.norm() > 0.0 ? (turn / turn.norm()).eval() : Vector3::Zero();
        return params;
    }
};

}  // namespace aobest
