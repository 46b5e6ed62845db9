#pragma once
// AssemblyTask: everything about one assembly problem besides the physics
// engine's scene: start and goal, uncertainty, gains and limits, and the
// planner's set-up. Scenes (the toy peg, later the files of the benchmarks)
// fill one; `make_best` turns it and a dynamics into a B-EST planner.

#include "aobest/belief/grasp_noise.hpp"
#include "aobest/cost/spring_work.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/models/assembly_dynamics.hpp"
#include "aobest/models/monte_carlo.hpp"
#include "aobest/models/particle_goal_ball.hpp"
#include "aobest/planners/best.hpp"
#include "aobest/sampling/grid_cell_map.hpp"
#include "aobest/sampling/piecewise_linear_velocity.hpp"

#include <cstdint>
#include <limits>
#include <string>

namespace aobest {

struct AssemblyTask {
    std::string name;
    Pose start;                  ///< set point at the start (nominal object pose, at rest)
    GoalBallParams goal;
    GraspNoise noise;
    /// How B-EST's N grasps are drawn (Monte-Carlo rollouts are always independent).
    BeliefSampling belief_sampling = BeliefSampling::stratified;
    DofProjection dof = DofProjection::planar3;
    AssemblyParams assembly;
    double time_rate_W = 0.01;   ///< l_min of the spring-work cost
    PiecewiseLinearVelocityParams sampler;
    Vector6 cell_size = Vector6::Constant(std::numeric_limits<double>::infinity());  ///< per projection axis
    BestParams planner;

    [[nodiscard]] StartDistribution start_distribution() const { return {start, noise, dof}; }

    /// The N-particle start belief of B-EST, or the one nominal particle of
    /// standard EST when `nominal` is set.
    [[nodiscard]] ParticleBelief start_belief(std::size_t particles, std::uint64_t seed, bool nominal = false) const {
        if (nominal) return nominal_start_belief(start);
        Rng rng(seed);
        return sample_start_belief(start, noise, dof, particles, rng, belief_sampling);
    }
};

using GridCellMap6 = GridCellMap<6>;

template <class Dynamics>
using AssemblyBest = Best<Dynamics, ParticleGoalBall, PiecewiseLinearVelocity, GridCellMap6>;

/// B-EST over `dynamics` for `task`, from `start`, seeded with `seed`.
template <class Dynamics>
[[nodiscard]] AssemblyBest<Dynamics> make_best(const Dynamics& dynamics, const AssemblyTask& task,
                                               ParticleBelief start, std::uint64_t seed) {
    if (task.sampler.dof != task.dof)
        detail::refuse("sampler.dof", std::string(to_string(task.sampler.dof)),
                       "differs from the task's dof " + std::string(to_string(task.dof)));
    if (task.planner.directed_share > 0.0 && !task.assembly.bounds.finite())
        detail::refuse("planner.directed_share", detail::describe(task.planner.directed_share),
                       "needs finite bounds.min_position_m and bounds.max_position_m to draw targets in");
    dynamics.check_start(start);
    return AssemblyBest<Dynamics>(dynamics, ParticleGoalBall(task.goal),
                                  PiecewiseLinearVelocity(task.sampler, dynamics.time_step(), task.assembly.bounds),
                                  GridCellMap6(task.cell_size), std::move(start), task.planner,
                                  Rng::derive_seed(seed, 0xB357));
}

}  // namespace aobest
