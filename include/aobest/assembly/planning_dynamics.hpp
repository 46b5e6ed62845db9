#pragma once
// The two assembly models of a task over one engine:
//
//  - the judged model (`make_dynamics`): plans are rolled out, checked and
//    evaluated on it; the task's impedance, wrench limit and bounds;
//  - the planning model (`make_planning_dynamics`, type `PlanningDynamics`):
//    what B-EST integrates; the same with the task's planning margins (the
//    wrench limit times `margins.wrench_fraction`), usually over an engine
//    stepped at the coarser planning step.
//
// The planning model is a type of its own so that a planner cannot be built
// over the judged model by mistake (`make_best` takes only this one): with
// margins, the judged model would plan against the limit it is judged by.
//
// The cost is a template parameter, `SpringWork` (the paper's) by default.
// Its time floor l_min is the task's `time_rate_W`: a cost type made from a
// number is made from it; a cost given as a value must agree with it, so the
// scene file's `planner.time_rate_W` never does nothing silently.

#include "aobest/assembly/assembly_dynamics.hpp"
#include "aobest/assembly/assembly_task.hpp"
#include "aobest/assembly/contact_engine.hpp"
#include "aobest/assembly/impedance.hpp"
#include "aobest/assembly/spring_work.hpp"
#include "aobest/concepts/cost_function.hpp"
#include "aobest/errors.hpp"

#include <concepts>
#include <utility>

namespace aobest {

/// A cost made from the task's time floor: `Cost(task.time_rate_W)`.
template <class Cost>
concept CostFromTimeRate = CostFunction<Cost, ImpedanceSample> && std::constructible_from<Cost, double>;

/// Refuses a cost whose time floor is not the task's: the task's
/// `time_rate_W` would otherwise do nothing.
template <CostFunction<ImpedanceSample> Cost>
[[nodiscard]] Cost agreeing_cost(Cost cost, const AssemblyTask& task) {
    const double rate = static_cast<double>(cost.time_rate());
    if (rate != task.time_rate_W)
        detail::refuse("cost.time_rate", detail::describe(rate),
                       "differs from the task's time_rate_W = " + detail::describe(task.time_rate_W) +
                           " (planner.time_rate_W in a scene file); make them agree");
    return cost;
}

/// The model B-EST integrates: the assembly model with the task's planning
/// margins. Everything else is `AssemblyDynamics`'s.
template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost = SpringWork>
class PlanningDynamics : public AssemblyDynamics<Engine, Cost> {
public:
    PlanningDynamics(Engine engine, const AssemblyTask& task, Cost cost)
        : AssemblyDynamics<Engine, Cost>(std::move(engine), task.planning_assembly(),
                                         agreeing_cost(std::move(cost), task)) {}
};

/// The judged model of `task` over `engine`, with a cost made from the
/// task's time floor.
template <CostFromTimeRate Cost = SpringWork, ContactEngine Engine>
[[nodiscard]] AssemblyDynamics<Engine, Cost> make_dynamics(Engine engine, const AssemblyTask& task) {
    return AssemblyDynamics<Engine, Cost>(std::move(engine), task.assembly, Cost(task.time_rate_W));
}

/// As above, with a cost of one's own (its `time_rate()` must be the task's).
template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost>
[[nodiscard]] AssemblyDynamics<Engine, Cost> make_dynamics(Engine engine, const AssemblyTask& task, Cost cost) {
    return AssemblyDynamics<Engine, Cost>(std::move(engine), task.assembly, agreeing_cost(std::move(cost), task));
}

/// The planning model of `task` over `engine` (build the engine at the
/// planning step), with a cost made from the task's time floor.
template <CostFromTimeRate Cost = SpringWork, ContactEngine Engine>
[[nodiscard]] PlanningDynamics<Engine, Cost> make_planning_dynamics(Engine engine, const AssemblyTask& task) {
    return PlanningDynamics<Engine, Cost>(std::move(engine), task, Cost(task.time_rate_W));
}

/// As above, with a cost of one's own (its `time_rate()` must be the task's).
template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost>
[[nodiscard]] PlanningDynamics<Engine, Cost> make_planning_dynamics(Engine engine, const AssemblyTask& task,
                                                                    Cost cost) {
    return PlanningDynamics<Engine, Cost>(std::move(engine), task, std::move(cost));
}

}  // namespace aobest
