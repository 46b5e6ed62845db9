#pragma once
// The B-EST planner of an assembly task: the task's goal ball, control
// sampler and cells around its planning model (`make_planning_dynamics`,
// assembly/planning_dynamics.hpp). Only a planning model is taken: the judged
// model would plan against the limits it is judged by.

#include "aobest/assembly/assembly_task.hpp"
#include "aobest/assembly/particle_belief.hpp"
#include "aobest/assembly/particle_goal_ball.hpp"
#include "aobest/assembly/piecewise_linear_velocity.hpp"
#include "aobest/assembly/planning_dynamics.hpp"
#include "aobest/errors.hpp"
#include "aobest/planners/best.hpp"
#include "aobest/sampling/grid_cell_map.hpp"
#include "aobest/sampling/random.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace aobest {

using GridCellMap6 = GridCellMap<6>;

template <class Dynamics>
using AssemblyBest = Best<Dynamics, ParticleGoalBall, PiecewiseLinearVelocity, GridCellMap6>;

/// B-EST over the planning model `dynamics` for `task`, from `start`,
/// seeded with `seed`.
template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost>
[[nodiscard]] AssemblyBest<PlanningDynamics<Engine, Cost>> make_best(const PlanningDynamics<Engine, Cost>& dynamics,
                                                                     const AssemblyTask& task, ParticleBelief start,
                                                                     std::uint64_t seed) {
    if (task.planner.directed_share > 0.0 && !task.assembly.bounds.finite())
        detail::refuse("planner.directed_share", detail::describe(task.planner.directed_share),
                       "needs finite bounds.min_position_m and bounds.max_position_m to draw targets in");
    task.require_poses_within_bounds();
    dynamics.check_start(start);
    dynamics.check_goal(task.goal.goal);
    return AssemblyBest<PlanningDynamics<Engine, Cost>>(
        dynamics, ParticleGoalBall(task.planning_goal()),
        PiecewiseLinearVelocity(task.sampler, task.dof, dynamics.time_step(), task.assembly.bounds),
        GridCellMap6(task.cell_size()), std::move(start), task.planner,
        Rng::derive_seed(seed, 0xB357));
}

}  // namespace aobest
