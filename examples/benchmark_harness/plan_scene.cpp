// aobest-plan: plan one scene file and write the robot-ready trajectory.
// Shows progress on a terminal, then writes the set-point trajectory
// resampled at the command rate as PREFIX.csv and PREFIX.json (time, pose,
// twist of the controlled frame, plus the planning metadata).
//
//   aobest-plan examples/scenes/peg-3d.json --backend bullet --planner ao-best
//               --time 30 --seed 1 --threads 2 --out peg-3d-plan [--rate 200] [--rollouts 200]
//               [--html peg-3d-plan.html --fresh 50] [--strict-scene]
//
// Before planning it checks the part's play at the goal against the goal
// ball and prints any warning (docs/scene-files.md); --strict-scene refuses
// the scene instead.

#include "cli.hpp"
#include "goal_check.hpp"
#include "lever_flags.hpp"
#include "plan_page.hpp"
#include "scenes.hpp"
#include "terminal_progress.hpp"
#include "trajectory_output.hpp"

#include <cstdio>
#include <thread>

namespace {

using namespace aobest;
using namespace aobest::bench;

/// Whether this build's analytic backend takes `file` (its restrictions pass).
bool analytic_takes(const SceneFile& file) {
    if (backend_registry().find("analytic") == nullptr) return false;
    const SceneRestriction restrictions = restrictions_of("analytic");
    if (!restrictions) return true;
    try {
        restrictions(file);
        return true;
    } catch (const InvalidInput&) {
        return false;
    }
}

int run(int argc, char** argv) {
    CommandLine app("aobest-plan",
                    "Plans one scene file and writes the robot-ready set-point trajectory, resampled at the "
                    "command rate, as PREFIX.csv and PREFIX.json.");
    std::string path;
    std::string backend;
    QueryOptions options;
    options.planner = PlannerKind::ao_best;
    options.rollouts = 200;
    double time_s = 0.0;
    std::uint64_t seed = 1;
    std::size_t threads = std::max(1U, std::thread::hardware_concurrency());
    double rate = 200.0;
    std::string prefix;
    std::string html;
    std::size_t fresh = 50;
    app.add_option("SCENE.json", path, "the scene file (docs/scene-files.md)")->required();
    app.add_option("--backend", backend, "physics backend (default: analytic for a 3-DoF scene it takes, one box for the part and "
                   "axis-aligned boxes, else bullet)")
        ->type_name("B");
    add_choice(app, "--planner", options.planner, planner_names, "est = one nominal particle");
    app.add_option("--time", time_s,
                   "planning budget in seconds (default: the file's planner.time_budget_s, or the preset's)")
        ->type_name("S")
        ->check(positive_number());
    app.add_option("--seed", seed, "seed of the planning and the rollouts")
        ->type_name("S")
        ->check(whole_number())
        ->capture_default_str();
    add_threads_flag(app, threads, "threads of each expansion's particles and of the rollouts");
    app.add_option("--rollouts", options.rollouts, "Monte-Carlo rollouts of the plan on fresh grasps")
        ->type_name("M")
        ->check(whole_number())
        ->capture_default_str();
    add_trajectory_flags(app, rate, prefix, "SCENE-plan");
    add_page_flags(app, html, fresh, "");
    add_preset_flag(app, "; without it, AO-B-EST with the file's particles and budget");
    bool strict_scene = false;
    add_strict_scene_flag(app, strict_scene);
    LeverFlags levers;
    const auto preset = preset_in(argc, argv);
    if (preset) take_preset(*preset, options, levers);
    if (!app.read(argc, argv)) return 0;
    levers.apply_to(options);

    // The backend's restrictions as the file is read: a scene it cannot take
    // is refused by the rule it breaks. By default a scene the analytic
    // backend takes (3 DoF, one box for the part, axis-aligned boxes) goes
    // to it, any other to Bullet.
    const SceneFile file = load_scene_file(path, [&](const SceneFile& f) {
        if (backend.empty()) backend = analytic_takes(f) ? "analytic" : "bullet";
        if (const SceneRestriction restrictions = restrictions_of(backend)) restrictions(f);
    });
    const auto runner = scene_file_runner(path, backend, on_threads(threads));
    if (!runner) throw UsageError("--backend: value '" + backend + "' is not a backend of this build");
    const std::string planner(to_string(options.planner));
    if (!preset) {
        options.particles = file.particles;
        options.time_s = file.time_budget_s;
    }
    if (time_s > 0.0) options.time_s = time_s;
    if (prefix.empty()) prefix = runner->scene + "-plan";
    const InputFiles inputs = scene_inputs(file);
    require_writable_prefix(prefix, inputs);
    if (!html.empty()) require_writable_page(html, inputs);

    check_goal("aobest-plan", *runner, strict_scene);

    const TerminalProgress progress;
    stop_on_interrupt();
    const QueryRecord record = runner->run(options, seed, progress.line(planner + " " + runner->scene, 0, 1, 0));
    progress.clear();
    if (interrupt_requested) {
        std::fprintf(stderr, "aobest-plan: interrupted: no plan written\n");
        return interrupted_exit_status;
    }
    if (!record.solved) {
        std::printf("%s: no plan within %.3g s (%zu iterations, %zu nodes)\n", runner->scene.c_str(), options.time_s,
                    record.iterations, record.nodes);
        return 1;
    }
    const TrajectoryMetadata metadata{
        {"scene", runner->scene},
        {"scene_file", path},
        {"backend", backend},
        {"planner", planner},
        {"particles", options.planner == PlannerKind::est ? std::uint64_t{1} : std::uint64_t{options.particles}}};
    const TrajectoryOutput written =
        write_plan_trajectory(prefix, file.task.start, file.time_step_s, rate, record, metadata);
    std::printf("%s on %s, %s: cost %.4f, %.2f s of motion, first plan after %.2f s, rollout success %.1f %% strict, "
                "%.1f %% as executed\nwrote %s.csv and %s.json (%zu samples at %.0f Hz)\n",
                runner->scene.c_str(), backend.c_str(), planner.c_str(), record.cost, record.plan_duration_s,
                record.time_to_first_s, 100.0 * record.eval_success, 100.0 * record.eval_success_as_executed,
                prefix.c_str(), prefix.c_str(), written.samples, rate);
    if (!html.empty()) {
        const PageSummary page = write_plan_page(
            html, *runner, file, {record.controls, options.particles, seed, options.planner == PlannerKind::est}, fresh,
            rate, plan_metadata(metadata, record, rate));
        std::printf("wrote %s (%.1f kB): the plan in 3D with %zu fresh grasps, opens offline in a browser\n",
                    html.c_str(), static_cast<double>(page.bytes) / 1000.0, page.fresh);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-plan", [&] { return run(argc, argv); });
}
