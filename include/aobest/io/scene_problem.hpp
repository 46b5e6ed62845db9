#pragma once
// The planning problem of a scene file in one call, over any engine:
//
//   const aobest::SceneFile file = aobest::load_scene_file("peg-3d.json");
//   const auto problem = aobest::make_problem(file, [](const aobest::SceneFile& f) {
//       return aobest::bullet::BulletEngine(aobest::bullet::scene_from(f));
//   });
//
// `engine_from(f)` builds the engine of a scene file; it is called for the
// file as judged (its `time_step_s`) and for its planning scene (stepped at
// `planner.time_step_s`). An error the engine or the models find is placed
// at the file and line of its field.

#include "aobest/assembly/assembly_problem.hpp"
#include "aobest/assembly/contact_engine.hpp"
#include "aobest/assembly/impedance.hpp"
#include "aobest/assembly/planning_dynamics.hpp"
#include "aobest/assembly/spring_work.hpp"
#include "aobest/concepts/cost_function.hpp"
#include "aobest/errors.hpp"
#include "aobest/io/scene_file.hpp"

#include <concepts>
#include <type_traits>
#include <utility>

namespace aobest {

/// Builds an engine from a scene file.
template <class F>
concept EngineFromSceneFile =
    std::invocable<F&, const SceneFile&> && ContactEngine<std::invoke_result_t<F&, const SceneFile&>>;

/// The problem of `file`, with a cost made from its time floor
/// (`planner.time_rate_W`).
template <CostFromTimeRate Cost = SpringWork, EngineFromSceneFile EngineFrom>
[[nodiscard]] auto make_problem(const SceneFile& file, EngineFrom&& engine_from) {
    try {
        return make_problem<Cost>(engine_from(file), engine_from(file.planning_scene()), file.task);
    } catch (const InvalidInput& e) {
        throw file.located(e);
    }
}

/// As above, with a cost of one's own (its `time_rate()` must be the file's
/// `planner.time_rate_W`).
template <EngineFromSceneFile EngineFrom, CostFunction<ImpedanceSample> Cost>
[[nodiscard]] auto make_problem(const SceneFile& file, EngineFrom&& engine_from, Cost cost) {
    try {
        return make_problem(engine_from(file), engine_from(file.planning_scene()), file.task, std::move(cost));
    } catch (const InvalidInput& e) {
        throw file.located(e);
    }
}

}  // namespace aobest
