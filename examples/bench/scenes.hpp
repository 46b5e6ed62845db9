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

#include <array>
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
    /// The planning belief of a query (particles, seed, nominal as in
    /// run_query) at every knot of `controls`: the start, then one per segment.
    std::function<std::vector<ParticleBelief>(const std::vector<SetPointRamp>& controls, std::size_t particles,
                                              std::uint64_t seed, bool nominal)>
        knots;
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
    SceneRunner runner{std::move(scene), std::move(backend), {}, {}, {}};
    runner.run = [shared, task](const QueryOptions& options, std::uint64_t seed, const ProgressLine& progress) {
        return run_query(*shared, task, options, seed, progress);
    };
    runner.evaluate = [shared, task](const std::vector<SetPointRamp>& controls, std::size_t rollouts,
                                     std::uint64_t seed) {
        return evaluate_controls(*shared, task, controls, rollouts, seed);
    };
    runner.knots = [shared, task](const std::vector<SetPointRamp>& controls, std::size_t particles,
                                  std::uint64_t seed, bool nominal) {
        auto workspace = shared->make_workspace();
        return replay(*shared, task.start_belief(particles, seed, nominal), controls, workspace).beliefs;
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

/// The paper's five benchmarks, shipped as scene files.
inline constexpr std::array<const char*, 5> paper_benchmarks{"peg-3d", "peg-5d", "puzzle-3d", "puzzle-5d", "rail-3d"};

[[nodiscard]] inline const std::vector<SceneEntry>& scene_registry() {
    static const std::vector<SceneEntry> entries = [] {
        std::vector<SceneEntry> list{
            {"toy-peg", "analytic", [](std::size_t threads) {
                 analytic::ToyPeg toy = analytic::toy_peg();
                 toy.task.assembly.threads = threads;
                 return make_runner("toy-peg", "analytic", toy.task,
                                    AssemblyDynamics<analytic::PlanarBoxEngine>(analytic::PlanarBoxEngine(toy.scene),
                                                                                toy.task.assembly));
             }}};
        std::vector<std::string> engines;
#ifdef AOBEST_BENCH_WITH_BULLET
        engines.emplace_back("bullet");
#endif
#ifdef AOBEST_BENCH_WITH_SIMBODY
        engines.emplace_back("simbody");
#endif
        for (const auto& engine : engines)
            for (const std::string scene : paper_benchmarks)
                list.push_back({scene, engine, [scene, engine](std::size_t threads) {
                                    return *scene_file_runner(shipped_scene(scene), engine, threads);
                                }});
        return list;
    }();
    return entries;
}

/// The registry's entry for a scene on a backend, or null.
[[nodiscard]] inline const SceneEntry* registered(const std::string& scene, const std::string& backend) {
    for (const auto& entry : scene_registry())
        if (entry.scene == scene && entry.backend == backend) return &entry;
    return nullptr;
}

[[nodiscard]] inline std::optional<SceneRunner> find_scene(const std::string& scene, const std::string& backend,
                                                           std::size_t threads) {
    if (const SceneEntry* entry = registered(scene, backend)) return entry->make(threads);
    return std::nullopt;
}

}  // namespace aobest::bench
