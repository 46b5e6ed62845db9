// aobest-plan: plan one scene file and write the robot-ready trajectory.
// Shows progress on a terminal, then writes the set-point trajectory
// resampled at the command rate as PREFIX.csv and PREFIX.json (time, pose,
// twist of the controlled frame, plus the planning metadata).
//
//   aobest-plan examples/scenes/peg-3d.json --backend bullet --planner ao-best
//               --time 30 --seed 1 --threads 2 --out peg-3d-plan [--rate 200] [--rollouts 200]

#include "cli.hpp"
#include "scenes.hpp"
#include "terminal_progress.hpp"
#include "trajectory_output.hpp"

#include <cstdio>
#include <thread>

namespace {

using namespace aobest;
using namespace aobest::bench;

int run(int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-')
        throw UsageError("usage: aobest-plan SCENE.json [--backend B] [--planner P] [--time S] [--seed S] "
                         "[--threads T] [--rate HZ] [--rollouts M] [--out PREFIX]");
    const std::string path = argv[1];
    const Arguments args(argc - 1, argv + 1,
                         {"--backend", "--planner", "--time", "--seed", "--threads", "--rate", "--rollouts", "--out"},
                         {});
    const SceneFile file = load_scene_file(path);
    const std::string backend = args.text("--backend", file.task.dof == DofProjection::planar3 ? "analytic" : "bullet");
    const std::size_t threads = args.count("--threads", std::max(1U, std::thread::hardware_concurrency()), 1, max_threads);
    const auto runner = scene_file_runner(path, backend, on_threads(threads));
    if (!runner) throw UsageError("--backend: value '" + backend + "' is not a backend of this build");

    QueryOptions options;
    const std::string planner = args.text("--planner", "ao-best");
    options.planner = planner == "est" ? PlannerKind::est : planner == "best" ? PlannerKind::best : PlannerKind::ao_best;
    if (planner != "est" && planner != "best" && planner != "ao-best")
        throw UsageError("--planner: value '" + planner + "' is not one of est, best, ao-best");
    options.particles = file.particles;
    options.time_s = args.positive("--time", file.time_budget_s);
    options.rollouts = args.count("--rollouts", 200);
    const std::uint64_t seed = args.count("--seed", 1);
    const double rate = args.positive("--rate", 200.0);
    const std::string prefix = args.text("--out", runner->scene + "-plan");
    require_writable_prefix(prefix);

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
    const TrajectoryOutput written =
        write_plan_trajectory(prefix, file.task.start, file.time_step_s, rate, record,
                              {{"scene", runner->scene},
                               {"scene_file", path},
                               {"backend", backend},
                               {"planner", planner},
                               {"particles", std::to_string(options.planner == PlannerKind::est ? 1 : options.particles)}});
    std::printf("%s on %s, %s: cost %.4f, %.2f s of motion, first plan after %.2f s, rollout success %.1f %% strict, "
                "%.1f %% as executed\nwrote %s.csv and %s.json (%zu samples at %.0f Hz)\n",
                runner->scene.c_str(), backend.c_str(), planner.c_str(), record.cost, record.plan_duration_s,
                record.time_to_first_s, 100.0 * record.eval_success, 100.0 * record.eval_success_as_executed,
                prefix.c_str(), prefix.c_str(), written.samples, rate);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-plan", [&] { return run(argc, argv); });
}
