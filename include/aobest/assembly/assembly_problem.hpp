#pragma once
// The planning problem of an assembly task in one call. From an
// `AssemblyTask` and its contact engine, built twice (at the step plans are
// judged at, and at the step planning integrates at):
//
//   auto problem = aobest::make_problem(Engine(judged_scene), Engine(planning_scene), task);
//   auto planner = problem.make_planner(/*particles=*/10, /*seed=*/1);
//
// `problem.judged` is the model plans are rolled out, checked and evaluated
// on; `problem.planning` the one the planner integrates (the task's margins,
// assembly/planning_dynamics.hpp). The cost is a template parameter:
// `make_problem<MyCost>(...)` for a cost made from the task's time floor, or
// `make_problem(..., task, my_cost)`. A scene file gives both engines
// (io/scene_problem.hpp).

#include "aobest/assembly/assembly_dynamics.hpp"
#include "aobest/assembly/assembly_planner.hpp"
#include "aobest/assembly/assembly_task.hpp"
#include "aobest/assembly/contact_engine.hpp"
#include "aobest/assembly/impedance.hpp"
#include "aobest/assembly/particle_belief.hpp"
#include "aobest/assembly/planning_dynamics.hpp"
#include "aobest/assembly/spring_work.hpp"
#include "aobest/concepts/cost_function.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>

namespace aobest {

template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost = SpringWork>
struct AssemblyProblem {
    using engine_type = Engine;
    using cost_type = Cost;
    using judged_type = AssemblyDynamics<Engine, Cost>;
    using planning_type = PlanningDynamics<Engine, Cost>;
    using planner_type = AssemblyBest<planning_type>;

    AssemblyTask task;
    judged_type judged;      ///< as plans are judged: the task's limits, the judged step
    planning_type planning;  ///< as B-EST integrates: the task's margins, the planning step

    /// B-EST from the task's start belief of `particles` grasps drawn with
    /// `seed` (one nominal grasp, standard EST, when `nominal`).
    [[nodiscard]] planner_type make_planner(std::size_t particles, std::uint64_t seed, bool nominal = false) const {
        return make_best(planning, task, task.start_belief(particles, seed, nominal), seed);
    }
};

namespace detail {

/// Refuses a problem whose nominal start overlaps the environment or whose
/// goal the part cannot reach, before any planning.
template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost>
AssemblyProblem<Engine, Cost> checked_problem(AssemblyProblem<Engine, Cost> problem) {
    problem.judged.check_start(nominal_start_belief(problem.task.start));
    problem.judged.check_goal(problem.task.goal.goal);
    return problem;
}

}  // namespace detail

/// The problem of `task`: `judged_engine` stepped as plans are judged,
/// `planning_engine` as planning integrates (the same engine when the two
/// steps agree), with a cost made from the task's time floor.
template <CostFromTimeRate Cost = SpringWork, ContactEngine Engine>
[[nodiscard]] AssemblyProblem<Engine, Cost> make_problem(Engine judged_engine, Engine planning_engine,
                                                         const AssemblyTask& task) {
    return detail::checked_problem(AssemblyProblem<Engine, Cost>{
        task, make_dynamics<Cost>(std::move(judged_engine), task),
        make_planning_dynamics<Cost>(std::move(planning_engine), task)});
}

/// As above, with a cost of one's own (its `time_rate()` must be the task's).
template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost>
[[nodiscard]] AssemblyProblem<Engine, Cost> make_problem(Engine judged_engine, Engine planning_engine,
                                                         const AssemblyTask& task, Cost cost) {
    return detail::checked_problem(AssemblyProblem<Engine, Cost>{
        task, make_dynamics(std::move(judged_engine), task, cost),
        make_planning_dynamics(std::move(planning_engine), task, cost)});
}

}  // namespace aobest
