#pragma once
// The harness's scene registry: a scene name and a backend name give a
// query runner. Backends found at configure time add their scenes
// (AOBEST_BENCH_WITH_BULLET is set by examples/CMakeLists.txt).

#include "query.hpp"

#include <aobest/aobest.hpp>
#include <aobest/backends/analytic/from_scene_file.hpp>
#include <aobest/io/scene_file.hpp>
#ifdef AOBEST_BENCH_WITH_BULLET
#include <aobest/backends/bullet/from_scene_file.hpp>
#endif
#ifdef AOBEST_BENCH_WITH_SIMBODY
#include <aobest/backends/simbody/from_scene_file.hpp>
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
    std::function<QueryRecord(const QueryOptions&, std::uint64_t seed, const ProgressLine&)> run;
    Evaluator evaluate;  ///< rollouts on this runner's dynamics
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
    SceneRunner runner{std::move(scene), std::move(backend), {}, {}};
    runner.run = [shared, task](const QueryOptions& options, std::uint64_t seed, const ProgressLine& progress) {
        return run_query(*shared, task, options, seed, progress);
    };
    runner.evaluate = [shared, task](const std::vector<SetPointRamp>& controls, std::size_t rollouts,
                                     std::uint64_t seed) {
        return evaluate_controls(*shared, task, controls, rollouts, seed);
    };
    return runner;
}

/// The shipped scene files (examples/scenes/, found through AOBEST_SCENE_DIR).
[[nodiscard]] inline std::string shipped_scene(const std::string& name) {
    return std::string(AOBEST_SCENE_DIR) + "/" + name + ".json";
}

/// A runner for a scene file on a backend, or nothing for an unknown backend.
[[nodiscard]] inline std::optional<SceneRunner> scene_file_runner(const std::string& path, const std::string& backend,
                                                                  std::size_t threads) {
    SceneFile file = load_scene_file(path);
    file.task.assembly.threads = threads;
    const std::string name = file.task.name.empty() ? path : file.task.name;
    if (backend == "analytic")
        return make_runner(name, backend, file.task,
                           AssemblyDynamics<analytic::PlanarBoxEngine>(
                               analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task.assembly));
#ifdef AOBEST_BENCH_WITH_BULLET
    if (backend == "bullet")
        return make_runner(name, backend, file.task,
                           AssemblyDynamics<bullet::BulletEngine>(bullet::BulletEngine(bullet::scene_from(file)),
                                                                  file.task.assembly));
#endif
#ifdef AOBEST_BENCH_WITH_SIMBODY
    if (backend == "simbody")
        return make_runner(name, backend, file.task,
                           AssemblyDynamics<simbody::SimbodyEngine>(simbody::SimbodyEngine(simbody::scene_from(file)),
                                                                    file.task.assembly));
#endif
    return std::nullopt;
}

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
        {"peg-3d", "bullet",
         [](std::size_t threads) { return *scene_file_runner(shipped_scene("peg-3d"), "bullet", threads); }},
        {"peg-5d", "bullet",
         [](std::size_t threads) { return *scene_file_runner(shipped_scene("peg-5d"), "bullet", threads); }},
#endif
#ifdef AOBEST_BENCH_WITH_SIMBODY
        {"peg-3d", "simbody",
         [](std::size_t threads) { return *scene_file_runner(shipped_scene("peg-3d"), "simbody", threads); }},
        {"peg-5d", "simbody",
         [](std::size_t threads) { return *scene_file_runner(shipped_scene("peg-5d"), "simbody", threads); }},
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
