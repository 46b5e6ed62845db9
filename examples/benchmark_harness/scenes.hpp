#pragma once
// The harness's registries. Backends: each physics backend the tools know,
// by name, with the reader of its own scene-file section `contact.<name>` and
// how a scene file becomes a query runner on it; each registers itself from
// its own source file (backends/*.cpp, linked into every tool; a downstream
// engine adds one more, tests/backends/downstream/). Scenes: a scene name
// and a backend name give a query runner.

#include "cli.hpp"
#include "plan_trace.hpp"
#include "query.hpp"

#include <aobest/aobest.hpp>
#include <aobest/assembly/goal_play.hpp>
#include <aobest/backends/analytic/from_scene_file.hpp>
#include <aobest/io/scene_file.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aobest::bench {

struct SceneRunner {
    std::string scene;
    std::string backend;
    double plan_time_step_s = 0.0;  ///< the step planning integrates at
    double time_step_s = 0.0;       ///< the step plans are rolled out at
    std::function<QueryRecord(const QueryOptions&, std::uint64_t seed, const ProgressLine&)> run;
    Evaluator evaluate;  ///< rollouts on this runner's dynamics
    /// The planning belief of a query (particles, seed, nominal as in
    /// run_query) at every knot of `controls`: the start, then one per segment.
    std::function<std::vector<ParticleBelief>(const std::vector<SetPointRamp>& controls, std::size_t particles,
                                              std::uint64_t seed, bool nominal)>
        knots;
    /// A plan replayed for looking at it (plan_trace.hpp), sampled at
    /// `rate_hz`: a query's planning particles on the planning dynamics, and
    /// `fresh` grasps of seed `fresh_seed` on the rollout dynamics.
    std::function<PlanReplay(const std::vector<SetPointRamp>& controls, std::size_t particles, std::uint64_t seed,
                             bool nominal, std::size_t fresh, std::uint64_t fresh_seed, double rate_hz)>
        replay;
    /// The goal check (assembly/goal_play.hpp): the part's play at the goal
    /// against the file's goal ball, on the scene's boxes, or on the rollout
    /// engine where there are meshes; at most a few milliseconds, run when asked.
    std::function<GoalPlay()> goal_play;
};

/// How a runner is built from a scene.
struct RunnerSettings {
    std::size_t threads = 1;        ///< AssemblyParams::threads (rollouts; planning by default)
    double plan_time_step_s = 0.0;  ///< 0: the scene file's `planner.time_step_s`
    /// scene-file members to replace, as (dotted path, JSON text): `--set planner.goal_bias=0.3`
    std::vector<std::pair<std::string, std::string>> overrides;
    /// Drop the file's `contact_spread`: rollouts in another engine than the
    /// planner's run that engine's own contact, as a robot runs the world's.
    bool without_contact_spread = false;
};

/// The settings of a runner on `threads` threads, the scene as its file says.
[[nodiscard]] inline RunnerSettings on_threads(std::size_t threads) {
    RunnerSettings settings;
    settings.threads = threads;
    return settings;
}


struct SceneEntry {
    std::string scene;
    std::string backend;
    std::function<SceneRunner(const RunnerSettings&)> make;
};

/// A runner that plans on `planning` and rolls plans out on `executing` (the
/// same model, at the scene's time step where planning takes a coarser one);
/// both are shared by the runner's calls.
template <class Planning, class Judged>
SceneRunner make_runner(std::string scene, std::string backend, AssemblyTask task, Planning planning,
                        Judged executing) {
    auto plan_on = std::make_shared<const Planning>(std::move(planning));
    auto run_on = std::make_shared<const Judged>(std::move(executing));
    SceneRunner runner{std::move(scene), std::move(backend), plan_on->time_step(), run_on->time_step(), {}, {}, {}, {},
                       {}};
    runner.evaluate = [run_on, task](const std::vector<SetPointRamp>& controls, std::size_t rollouts,
                                     std::uint64_t seed, EvaluationSemantics semantics) {
        return evaluate_for_task(*run_on, task, controls, rollouts, seed, semantics);
    };
    runner.run = [plan_on, task, evaluate = runner.evaluate](QueryOptions options, std::uint64_t seed,
                                                               const ProgressLine& progress) {
        if (!options.evaluate_with) options.evaluate_with = evaluate;
        options.check_with = evaluate;
        return run_query(*plan_on, task, options, seed, progress);
    };
    runner.knots = [plan_on, task](const std::vector<SetPointRamp>& controls, std::size_t particles,
                                   std::uint64_t seed, bool nominal) {
        auto workspace = plan_on->make_workspace();
        return replay(*plan_on, task.start_belief(particles, seed, nominal), controls, workspace).beliefs;
    };
    runner.replay = [plan_on, run_on, task](const std::vector<SetPointRamp>& controls, std::size_t particles,
                                            std::uint64_t seed, bool nominal, std::size_t fresh,
                                            std::uint64_t fresh_seed, double rate_hz) {
        PlanReplay out;
        out.set_points = resample_set_points(SetPoint{task.start, Twist::Zero()}, controls, run_on->time_step(), rate_hz);
        out.planning = trace_cloud(*plan_on, task.start_belief(particles, seed, nominal), controls, rate_hz,
                                   /*as_executed=*/false);
        if (fresh > 0) out.fresh = trace_fresh_grasps(*run_on, task, controls, fresh, fresh_seed, rate_hz);
        return out;
    };
    runner.goal_play = [run_on, task] { return check_goal_play(run_on->engine(), task.goal, task.dof); };
    return runner;
}

/// A runner for a scene file on `Engine`, whose scene `scene_from` makes from
/// a file (the backend's from_scene_file.hpp): planning on `planning` (the
/// planner's step and margins), rollouts on `file` (its step, as judged).
/// A scene the backend refuses, or whose goal the part cannot reach, is
/// refused before any planning, with the file and line of the field.
template <class Engine, class SceneFrom>
SceneRunner file_runner(const SceneFile& file, const SceneFile& planning, const std::string& name,
                        const std::string& backend, SceneFrom scene_from) {
    try {
        auto problem = make_problem(Engine(scene_from(file)), Engine(scene_from(planning)), file.task);
        SceneRunner runner =
            make_runner(name, backend, file.task, std::move(problem.planning), std::move(problem.judged));
        // A scene of boxes only is measured on its boxes, exactly: they are
        // what every backend models (the analytic one their x-z section),
        // and an engine's own measure may sample them (Simbody's, at 26
        // points of each part box, misses Rail's 1 mm lips). A scene with
        // meshes, on the engine (Bullet's hulls). Each warning is placed at
        // the goal ball's line of the file, " (peg.json:41)".
        if (file.part_meshes.empty() && file.environment_meshes.empty())
            runner.goal_play = [part = file.part, environment = file.environment, goal = file.task.goal,
                                dof = file.task.dof] {
                return check_goal_play(
                    [&](const Pose& pose) { return part_overlap_depth(part, pose, environment); }, goal, dof);
            };
        runner.goal_play = [check = std::move(runner.goal_play),
                            where = file.located(InvalidInput("goal.radius_m", "")).message()] {
            GoalPlay play = check();
            for (std::string& warning : play.warnings) warning += where;
            return play;
        };
        return runner;
    } catch (const InvalidInput& e) {
        throw file.located(e);
    }
}

/// One physics backend as the tools know it.
struct Backend {
    /// A runner named `scene` of a scene file (`file`: as rolled out;
    /// `planning`: as planned, `SceneFile::planning_scene`).
    using MakeRunner =
        std::function<SceneRunner(const SceneFile& file, const SceneFile& planning, const std::string& scene)>;

    std::string name;  ///< `--backend`, and the section `contact.<name>` of a scene file
    /// Reads and checks that section, throwing InvalidInput that names the
    /// member; empty: the backend has no settings, and the section must be
    /// empty. Needs no engine, so a file is checked where the engine was not built.
    std::function<void(const SceneFile&)> read_settings;
    MakeRunner make;  ///< empty where the engine was not built
    /// Whether the shipped benchmark scenes are registered on it (--list).
    bool runs_shipped_scenes = false;
    /// What the backend cannot take of a scene (e.g. analytic::require_supported),
    /// checked as the file is read, before the part is placed at its goal;
    /// empty: it takes every scene.
    SceneRestriction restrictions;
};

/// `Backend::make` for an engine whose scene `scene_from(const SceneFile&)` makes.
template <class Engine, class SceneFrom>
[[nodiscard]] Backend::MakeRunner runner_of(std::string backend, SceneFrom scene_from) {
    return [backend = std::move(backend), scene_from](const SceneFile& file, const SceneFile& planning,
                                                       const std::string& scene) {
        return file_runner<Engine>(file, planning, scene, backend, scene_from);
    };
}

/// The backends the tools know, by name.
class BackendRegistry {
public:
    /// Refuses a second backend of the same name: two sources would claim
    /// one `--backend` and one scene-file section.
    void add(Backend backend) {
        if (backend.name.empty() || find(backend.name) != nullptr)
            throw std::logic_error("backend registry: '" + backend.name + "' is empty or registered twice");
        const auto at = std::find_if(backends_.begin(), backends_.end(),
                                     [&](const Backend& b) { return b.name > backend.name; });
        backends_.insert(at, std::move(backend));
    }

    [[nodiscard]] const Backend* find(const std::string& name) const {
        for (const Backend& b : backends_)
            if (b.name == name) return &b;
        return nullptr;
    }

    [[nodiscard]] const std::vector<Backend>& backends() const { return backends_; }

    /// "analytic, bullet, simbody": for messages.
    [[nodiscard]] std::string names() const {
        std::string out;
        for (const Backend& b : backends_) out += (out.empty() ? "" : ", ") + b.name;
        return out;
    }

private:
    std::vector<Backend> backends_;  // sorted by name: the same order whatever the link order
};

[[nodiscard]] inline BackendRegistry& backend_registry() {
    static BackendRegistry registry;
    return registry;
}

/// Registers a backend when the program starts: one of these at namespace
/// scope in a source file linked into the tool (examples/benchmark_harness/backends/).
struct BackendRegistration {
    explicit BackendRegistration(Backend backend) { backend_registry().add(std::move(backend)); }
};

/// Every section `contact.<name>` of a scene file read by its backend's own
/// reader, whatever backend the file is planned on (a bad value is refused
/// before any planning); a section no registered backend has is refused,
/// naming the known ones (a misspelt `contact.bulet`).
inline void read_backend_sections(const SceneFile& file) {
    const BackendRegistry& registry = backend_registry();
    for (const auto& [name, section] : file.contact.sections)
        if (registry.find(name) == nullptr)
            throw file.located(InvalidInput("contact." + name, "value " + section.describe() +
                                                                   " names no backend: the known backends are " +
                                                                   registry.names()));
    for (const Backend& backend : registry.backends()) {
        if (backend.read_settings)
            backend.read_settings(file);
        else
            read_contact_section(file, backend.name, [](detail::ObjectReader&) {});
    }
}

/// The shipped scene files (examples/scenes/, found through AOBEST_SCENE_DIR).
[[nodiscard]] inline std::string shipped_scene(const std::string& name) {
    return std::string(AOBEST_SCENE_DIR) + "/" + name + ".json";
}

/// A runner for a scene file on a backend, or nothing for an unknown backend.
/// Plans at `settings.plan_time_step_s` (0: the file's `planner.time_step_s`)
/// and rolls the plans out at the file's `time_step_s`.
/// The restrictions of backend `name` (none for an unknown one).
[[nodiscard]] inline SceneRestriction restrictions_of(const std::string& name) {
    const Backend* backend = backend_registry().find(name);
    return backend != nullptr ? backend->restrictions : SceneRestriction{};
}

[[nodiscard]] inline std::optional<SceneRunner> scene_file_runner(const std::string& path, const std::string& backend,
                                                                  const RunnerSettings& settings) {
    const SceneRestriction restrictions = restrictions_of(backend);
    SceneFile file = [&] {
        if (settings.overrides.empty()) return load_scene_file(path, restrictions);
        json::Value doc;
        try {
            doc = json::parse_file(path);
        } catch (const json::ParseError& e) {
            throw InvalidInput("scene_file", e.what());
        }
        for (const auto& [member, text] : settings.overrides) {
            try {
                override_member(doc, member, json::parse(text, "--set " + member));
            } catch (const InvalidInput& e) {
                throw UsageError("--set " + e.field() + ": " + e.message());
            } catch (const json::ParseError& e) {
                throw InvalidInput("scene_file", e.what());
            }
        }
        return read_scene(doc, path, restrictions);
    }();
    file.task.assembly.threads = settings.threads;
    if (settings.without_contact_spread) file.task.contact_spread = {};
    if (settings.plan_time_step_s > 0.0) file.plan_time_step_s = settings.plan_time_step_s;
    read_backend_sections(file);
    const SceneFile planning = file.planning_scene();
    const std::string name = file.task.name.empty() ? path : file.task.name;
    const Backend* entry = backend_registry().find(backend);
    if (entry == nullptr || !entry->make) return std::nullopt;
    return entry->make(file, planning, name);
}

/// The paper's five benchmarks, shipped as scene files.
inline constexpr std::array<const char*, 5> paper_benchmarks{"peg-3d", "peg-5d", "puzzle-3d", "puzzle-5d", "rail-3d"};
/// Peg under the other reading of the paper's tolerance (20 mm peg, 21 mm hole).
inline constexpr std::array<const char*, 2> wide_peg_scenes{"peg-3d-wide", "peg-5d-wide"};

[[nodiscard]] inline const std::vector<SceneEntry>& scene_registry() {
    static const std::vector<SceneEntry> entries = [] {
        std::vector<SceneEntry> list{
            {"toy-peg", "analytic", [](const RunnerSettings& settings) {
                 if (!settings.overrides.empty())
                     throw UsageError("--set: the built-in toy-peg has no scene file; use --scene-file "
                                      "examples/scenes/toy-peg.json");
                 analytic::ToyPeg toy = analytic::toy_peg();
                 toy.task.assembly.threads = settings.threads;
                 analytic::PlanarBoxScene planning = toy.scene;
                 if (settings.plan_time_step_s > 0.0) planning.time_step_s = settings.plan_time_step_s;
                 return make_runner("toy-peg", "analytic", toy.task,
                                    make_planning_dynamics(analytic::PlanarBoxEngine(planning), toy.task),
                                    make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task));
             }}};
        std::vector<std::string> engines;
        for (const Backend& backend : backend_registry().backends())
            if (backend.make && backend.runs_shipped_scenes) engines.push_back(backend.name);
        auto add = [&](const std::string& scene) {
            for (const auto& engine : engines)
                list.push_back({scene, engine, [scene, engine](const RunnerSettings& settings) {
                                    return *scene_file_runner(shipped_scene(scene), engine, settings);
                                }});
        };
        for (const std::string scene : paper_benchmarks) add(scene);
        for (const std::string scene : wide_peg_scenes) add(scene);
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
                                                           const RunnerSettings& settings) {
    if (const SceneEntry* entry = registered(scene, backend)) return entry->make(settings);
    return std::nullopt;
}

}  // namespace aobest::bench
