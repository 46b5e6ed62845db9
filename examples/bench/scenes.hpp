#pragma once
// The harness's scene registry: a scene name and a backend name give a
// query runner. Backends found at configure time add their scenes
// (AOBEST_BENCH_WITH_BULLET is set by examples/CMakeLists.txt).

#include "query.hpp"

#include <aobest/aobest.hpp>
#ifdef AOBEST_BENCH_WITH_BULLET
#include <aobest/backends/bullet/peg.hpp>
#endif

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aobest::bench {

struct SceneRunner {
    std::string scene;
    std::string backend;
    AssemblyTask task;
    std::function<QueryRecord(const QueryOptions&, std::uint64_t seed, const ProgressLine&)> run;
};

struct SceneEntry {
    std::string scene;
    std::string backend;
    std::function<SceneRunner(std::size_t threads)> make;
};

/// A runner over any dynamics: the dynamics is shared by the runner's calls.
template <class Dynamics>
SceneRunner make_runner(std::string scene, std::string backend, AssemblyTask task, Dynamics dynamics) {
    auto shared = std::make_shared<const Dynamics>(std::move(dynamics));
    SceneRunner runner{std::move(scene), std::move(backend), task, {}};
    runner.run = [shared, task](const QueryOptions& options, std::uint64_t seed, const ProgressLine& progress) {
        return run_query(*shared, task, options, seed, progress);
    };
    return runner;
}

#ifdef AOBEST_BENCH_WITH_BULLET
inline SceneRunner bullet_peg(DofProjection dof, std::size_t threads) {
    bullet::PegProblem peg = bullet::peg(dof);
    peg.task.assembly.threads = threads;
    return make_runner(peg.task.name, "bullet", peg.task,
                       AssemblyDynamics<bullet::BulletEngine>(bullet::BulletEngine(peg.scene), peg.task.assembly));
}
#endif

[[nodiscard]] inline const std::vector<SceneEntry>& scene_registry() {
    static const std::vector<SceneEntry> entries{
        {"toy-peg", "analytic",
         [](std::size_t threads) {
             analytic::ToyPeg toy = analytic::toy_peg();
             toy.task.assembly.threads = threads;
             return make_runner("toy-peg", "analytic", toy.task,
                                AssemblyDynamics<analytic::PlanarBoxEngine>(analytic::PlanarBoxEngine(toy.scene),
                                                                            toy.task.assembly));
         }},
#ifdef AOBEST_BENCH_WITH_BULLET
        {"peg-3d", "bullet", [](std::size_t threads) { return bullet_peg(DofProjection::planar3, threads); }},
        {"peg-5d", "bullet", [](std::size_t threads) { return bullet_peg(DofProjection::spatial5, threads); }},
#endif
    };
    return entries;
}

[[nodiscard]] inline std::optional<SceneRunner> find_scene(const std::string& scene, const std::string& backend,
                                                           std::size_t threads) {
    for (const auto& entry : scene_registry())
        if (entry.scene == scene && entry.backend == backend) return entry.make(threads);
    return std::nullopt;
}

}  // namespace aobest::bench
