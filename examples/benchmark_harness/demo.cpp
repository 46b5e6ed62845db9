// The README's demo: Peg-3D on Bullet (the toy peg on the analytic backend
// in a build without Bullet). Plans it with standard EST (one nominal
// particle) and with AO-B-EST (N = 10 particles), evaluates every plan on
// fresh rollouts drawn from the grasp uncertainty, prints a table of success
// rates, cost and planning time, and writes the AO-B-EST plan with the best
// rollout success as a 200 Hz set-point trajectory (PREFIX.csv, PREFIX.json)
// and as a page that shows it in 3D (PREFIX.html, aobest-view).
// Robust plans come from the particles: EST's plans only work for the grasp
// they assumed.
//
//   aobest-demo [--scene peg-3d] [--backend bullet] [--queries 3] [--time 20] [--rollouts 200]
//               [--seed 1] [--threads 2] [--rate 200] [--out peg-3d-demo] [--html peg-3d-demo.html] [--fresh 50]
//               [--preset robust]   (the second line plans with the library's named configuration)
//               [--strict-scene]    (refuse a scene whose goal check warns, docs/scene-files.md)

#include "cli.hpp"
#include "goal_check.hpp"
#include "lever_flags.hpp"
#include "plan_page.hpp"
#include "scenes.hpp"
#include "terminal_progress.hpp"
#include "trajectory_output.hpp"

#include <cstdio>
#include <filesystem>
#include <thread>

namespace {

using namespace aobest;
using namespace aobest::bench;

#ifdef AOBEST_BENCH_WITH_BULLET
constexpr const char* default_scene = "peg-3d";
constexpr const char* default_backend = "bullet";
#else
constexpr const char* default_scene = "toy-peg";
constexpr const char* default_backend = "analytic";
#endif

struct Row {
    std::string planner;
    Summary summary;
};

int run(int argc, char** argv) {
    CommandLine app("aobest-demo",
                    "Plans a scene with standard EST (one nominal particle) and with AO-B-EST (N = 10), "
                    "evaluates every plan on fresh grasps, prints a table, and writes the most robust AO-B-EST "
                    "plan as a set-point trajectory (PREFIX.csv, PREFIX.json).");
    std::string scene = default_scene;
    std::string backend = default_backend;
    std::size_t queries = 3;
    double time_s = 20.0;
    std::size_t rollouts = 200;
    std::uint64_t seed = 1;
    std::size_t threads = std::max(1U, std::thread::hardware_concurrency());
    double rate = 200.0;
    std::string prefix;
    std::string html;
    std::size_t fresh = 50;
    app.add_option("--scene", scene, "a shipped scene (aobest-bench --list)")->capture_default_str();
    app.add_option("--backend", backend, "physics backend")->capture_default_str();
    app.add_option("--queries", queries, "queries per planner")->type_name("Q")->check(whole_number(1))->capture_default_str();
    app.add_option("--time", time_s, "planning budget per query in seconds")
        ->type_name("S")
        ->check(positive_number())
        ->capture_default_str();
    app.add_option("--rollouts", rollouts, "Monte-Carlo rollouts per plan")
        ->type_name("M")
        ->check(whole_number(1))
        ->capture_default_str();
    app.add_option("--seed", seed, "base seed")->type_name("S")->check(whole_number())->capture_default_str();
    add_threads_flag(app, threads, "threads of each expansion's particles and of the rollouts");
    add_trajectory_flags(app, rate, prefix, "SCENE-demo");
    add_page_flags(app, html, fresh, "PREFIX.html, when three.js is there");
    add_preset_flag(app, "; the second line plans with it instead of AO-B-EST (its budget unless --time is given)");
    bool strict_scene = false;
    add_strict_scene_flag(app, strict_scene);
    // The two lines: EST, and AO-B-EST at N = 10 or the preset.
    QueryOptions est;
    est.planner = PlannerKind::est;
    est.particles = 1;
    QueryOptions robust_line;
    robust_line.planner = PlannerKind::ao_best;
    robust_line.particles = 10;
    LeverFlags levers;
    const auto preset = preset_in(argc, argv);
    if (preset) take_preset(*preset, robust_line, levers);
    if (!app.read(argc, argv)) return 0;
    levers.apply_to(robust_line);
    for (QueryOptions* line : {&est, &robust_line}) {
        line->rollouts = rollouts;
        if (!preset || line == &est || app.count("--time") > 0) {
            line->time_s = time_s;
            line->iterations = 0;
        }
    }
    const std::string robust_label = preset ? "preset (N = " + std::to_string(robust_line.particles) + ")"
                                            : std::string("AO-B-EST (N = 10)");
    if (prefix.empty()) prefix = scene + "-demo";
    // The built-in toy-peg reads no file; the shipped scenes do.
    const std::string scene_path = shipped_scene(scene);
    const InputFiles inputs = std::filesystem::exists(scene_path) ? scene_file_inputs(scene_path) : InputFiles{};
    require_writable_prefix(prefix, inputs);
    // The page by default only where it can be written; asked for, it must be.
    if (html.empty() && pages_available()) html = prefix + ".html";
    if (!html.empty()) require_writable_page(html, inputs);

    const auto runner = find_scene(scene, backend, on_threads(threads));
    if (!runner) throw UsageError("--scene/--backend: '" + scene + "' on '" + backend + "' is not in this build");
    check_goal("aobest-demo", *runner, strict_scene);
    std::printf("%s on %s: 10 mm peg, 10.5 mm hole, grasp noise 2.5 mm / 0.015 rad; %zu queries of %.3g s, %zu "
                "rollouts per plan, %zu threads\n",
                scene.c_str(), backend.c_str(), queries, time_s, rollouts, threads);
    const TerminalProgress progress;
    std::vector<Row> rows;
    const QueryRecord* best_plan = nullptr;
    std::vector<QueryRecord> robust;
    for (const QueryOptions* line : {&est, &robust_line}) {
        const QueryOptions& options = *line;
        const bool is_est = line == &est;
        std::vector<QueryRecord> records;
        std::size_t solved = 0;
        for (std::size_t q = 0; q < queries; ++q) {
            records.push_back(runner->run(options, Rng::derive_seed(seed, q),
                                          progress.line(is_est ? "est" : robust_label, q, queries, solved)));
            solved += records.back().solved ? 1U : 0U;
        }
        progress.clear();
        rows.push_back({is_est ? "EST (N = 1)" : robust_label, summarize(records)});
        if (!is_est) robust = std::move(records);
    }
    std::printf("\n%-18s %8s %14s %12s %16s %12s\n", "planner", "solved", "first plan [s]", "median cost",
                "success: strict", "as executed");
    for (const Row& r : rows)
        std::printf("%-18s %7.0f%% %14.2f %12.4f %15.1f%% %11.1f%%\n", r.planner.c_str(), 100.0 * r.summary.solve_rate,
                    r.summary.median_time_to_first_s, r.summary.median_cost, 100.0 * r.summary.mean_eval_success,
                    100.0 * r.summary.mean_eval_success_as_executed);
    std::printf("\nfirst plan: median wall time to the first solution; cost: spring work plus time (J), median of "
                "the final plans;\nsuccess: share of fresh grasps for which the plan ends in the hole, at rest; "
                "strict: never over 30 N / 3 N m\n(the paper's reading), as executed: whatever the force on the way.\n");

    for (const QueryRecord& r : robust)
        if (r.solved && (best_plan == nullptr || r.eval_success > best_plan->eval_success)) best_plan = &r;
    if (best_plan == nullptr) {
        std::printf("no %s plan to write\n", robust_label.c_str());
        return 1;
    }
    const SceneFile file = load_scene_file(shipped_scene(scene));
    const TrajectoryMetadata metadata{{"scene", scene},
                                      {"backend", backend},
                                      {"planner", std::string(to_string(robust_line.planner))},
                                      {"particles", std::uint64_t{robust_line.particles}}};
    const TrajectoryOutput written =
        write_plan_trajectory(prefix, file.task.start, file.time_step_s, rate, *best_plan, metadata);
    std::printf("\nwrote %s.csv and %s.json: the %s plan of seed %llu (%.1f %% rollout success strict, %.1f %% "
                "as executed, %.2f s of motion), %zu set points at %.0f Hz\n",
                prefix.c_str(), prefix.c_str(), robust_label.c_str(), static_cast<unsigned long long>(best_plan->seed),
                100.0 * best_plan->eval_success, 100.0 * best_plan->eval_success_as_executed,
                best_plan->plan_duration_s, written.samples, rate);
    if (html.empty()) {
        std::printf("no page of the plan: three.js was not found when aobest was configured (Debian: libjs-three)\n");
        return 0;
    }
    const PageSummary page =
        write_plan_page(html, *runner, file, {best_plan->controls, robust_line.particles, best_plan->seed, false},
                        fresh, rate, plan_metadata(metadata, *best_plan, rate));
    std::printf("wrote %s (%.1f kB): the plan in 3D with its particles and %zu fresh grasps; open it in a browser\n",
                html.c_str(), static_cast<double>(page.bytes) / 1000.0, page.fresh);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-demo", [&] { return run(argc, argv); });
}
