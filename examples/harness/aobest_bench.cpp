// aobest-bench: the benchmark harness. Runs Q planning queries of one scene on
// one backend with EST (one nominal particle), B-EST or AO-B-EST, evaluates
// each plan by Monte-Carlo rollouts on fresh particles, prints a summary and
// optionally writes every query to a JSON file.
//
//   aobest-bench --scene toy-peg --backend analytic --planner best
//                --particles 10 --time 30 --queries 20 --rollouts 200 --json best.json
//
// Query q plans with seed derive(--seed, q) and evaluates with a seed derived
// from that, so a query can be rerun alone; `--threads` only changes speed.

#include "cli.hpp"
#include "lever_flags.hpp"
#include "output_file.hpp"
#include "record_json.hpp"
#include "scenes.hpp"
#include "terminal_progress.hpp"

#include <cstdio>
#include <iostream>

namespace {

using namespace aobest::bench;

constexpr const char* usage = R"(usage: aobest-bench [options]
  --scene NAME          scene to plan (default toy-peg); --list shows them
  --backend NAME        physics backend (default analytic)
  --eval-backend NAME   evaluate the plans' rollouts on this backend instead (same scene):
                        a plan made in one engine, run in another
  --scene-file PATH     plan the scene in a scene file (docs/scene-files.md) instead
  --planner KIND        est | best | ao-best (default best); est = one nominal particle
  --config NAME         default | paper (default: default): paper plans with the paper's
                        Algorithm 1 as written (parents through the cells only, random
                        controls only, one expansion at a time)
  --particles N         particles of B-EST and AO-B-EST (default 10)
  --plan-time-step S    integrate planning at S seconds, a whole multiple of the scene's step;
                        the plans are still rolled out at the scene's step (default: the scene
                        file's planner.time_step_s)
  --time S              wall-clock budget per query in seconds (default 10)
  --max-expansions E    also stop a query after E expansions, whichever budget ends first
                        (default 0 = time only); with a long --time the trees and plans
                        no longer depend on the machine's speed
  --queries Q           number of queries (default 10)
  --rollouts M          Monte-Carlo rollouts per plan, 0 for none (default 200)
  --eval-mode MODE      strict | as-executed | both (default both): strict fails a rollout the
                        moment it passes the wrench limit (the paper's reading); as-executed
                        runs the plan to its end whatever the wrench and records each
                        rollout's peak force and torque; both gives both from one run
  --seed S              base seed (default 1)
  --threads T           threads of one pool: a batch's expansions with --batch, else each
                        expansion's particles; and the rollouts' particles (default 1)
  --batch B             expansions drawn together and integrated on the threads (default 1:
                        Algorithm 1 as written; the tree depends on B, not on T)
  --tree MODE           AO-B-EST between rounds: reuse | restart (default reuse)
  --cost-at LIST        also report, at these times (e.g. 1,10), the share of queries
                        solved and their median best cost
  --json FILE           write every query and the summary to FILE
  --list                list scenes and backends
  --help                this text
scene changes and departures from the paper, each off by default:
)";

aobest::EvaluationSemantics parse_eval_mode(const std::string& s) {
    using aobest::EvaluationSemantics;
    for (const auto mode : {EvaluationSemantics::strict, EvaluationSemantics::as_executed, EvaluationSemantics::both})
        if (s == to_string(mode)) return mode;
    throw UsageError("--eval-mode: value '" + s + "' is not one of strict, as-executed, both");
}

PlannerKind parse_planner(const std::string& s) {
    if (s == "est") return PlannerKind::est;
    if (s == "best") return PlannerKind::best;
    if (s == "ao-best") return PlannerKind::ao_best;
    throw UsageError("--planner: value '" + s + "' is not one of est, best, ao-best");
}

void write_json(const std::string& path, const SceneRunner& runner, const RunnerSettings& settings,
                const std::string& eval_backend, const QueryOptions& options,
                std::uint64_t seed, std::size_t threads, const std::vector<QueryRecord>& records,
                const Summary& summary, const std::vector<double>& checkpoints) {
    OutputFile file(path, "--json");
    JsonWriter json(file.stream());
    json.begin_object();
    json.field("scene", runner.scene).field("backend", runner.backend).field("eval_backend", eval_backend);
    json.field("planner", to_string(options.planner)).field("config", options.algorithm1 ? "paper" : "default");
    json.field("plan_time_step_s", runner.plan_time_step_s).field("time_step_s", runner.time_step_s);
    json.field("particles", options.planner == PlannerKind::est ? std::size_t{1} : options.particles);
    json.field("time_budget_s", options.time_s).field("max_expansions", options.iterations);
    json.field("rollouts", options.rollouts).field("eval_mode", std::string(to_string(options.semantics)));
    json.field("seed", static_cast<std::size_t>(seed)).field("threads", threads);
    json.key("set").begin_array();
    for (const auto& [member, text] : settings.overrides) json.value(member + "=" + text);
    json.end_array();
    json.field("tree", options.reuse_tree ? "reuse" : "restart").field("batch", options.batch_size);
    json.field("shortcut_trials", options.shortcut_trials);
    json.field("held_out", options.held_out).field("held_out_min_success", options.held_out_min_success);
    json.field("held_out_z", options.held_out_z);
    json.key("queries").begin_array();
    for (const auto& r : records) {
        json.begin_object();
        write_query_fields(json, r);
        json.field("eval_success", r.eval_success).field("eval_success_as_executed", r.eval_success_as_executed);
        json.key("rollouts");
        write_rollouts(json, r.eval_rollouts);
        json.field("held_out_success", r.held_out_success).field("candidates", r.candidates);
        json.field("held_out_passed", r.held_out_passed);
        json.end_object();
    }
    json.end_array();
    json.key("summary").begin_object();
    json.field("queries", summary.queries).field("solve_rate", summary.solve_rate);
    json.field("median_time_to_first_s", summary.median_time_to_first_s);
    json.field("median_cost", summary.median_cost);
    json.field("mean_eval_success", summary.mean_eval_success);
    json.field("mean_eval_success_all", summary.mean_eval_success_all);
    json.field("mean_eval_success_as_executed", summary.mean_eval_success_as_executed);
    json.field("mean_eval_success_as_executed_all", summary.mean_eval_success_as_executed_all);
    json.key("cost_at_s").begin_object();
    for (const double t : checkpoints) {
        const CostAt c = cost_at(records, t);
        json.key(aobest::detail::describe(t)).begin_object();
        json.field("solved_fraction", c.solved_fraction).field("median_cost", c.median_cost);
        json.end_object();
    }
    json.end_object();
    json.end_object();
    json.end_object();
    file.commit();
}

int run(int argc, char** argv) {
    std::vector<std::string> flags{"--scene", "--scene-file", "--backend", "--eval-backend", "--planner",
                                   "--config", "--particles", "--plan-time-step", "--time", "--max-expansions",
                                   "--queries", "--rollouts", "--eval-mode", "--seed", "--threads",
                                   "--batch", "--tree", "--cost-at", "--json"};
    flags.insert(flags.end(), lever_flag_names.begin(), lever_flag_names.end());
    const Arguments args(argc, argv, flags, {"--list", "--help"});
    if (args.has("--help")) {
        std::cout << usage << lever_flags_usage;
        return 0;
    }
    if (args.has("--list")) {
        for (const auto& e : scene_registry()) std::cout << e.scene << " (backend " << e.backend << ")\n";
        return 0;
    }
    if (args.has("--json")) require_writable(args.text("--json", ""), "--json");
    QueryOptions options;
    options.planner = parse_planner(args.text("--planner", "best"));
    options.particles = args.count("--particles", 10, 1);
    options.time_s = args.positive("--time", 10.0);
    options.iterations = args.count("--max-expansions", 0);
    options.rollouts = args.count("--rollouts", 200);
    options.semantics = parse_eval_mode(args.text("--eval-mode", "both"));
    const LeverFlags levers = parse_lever_flags(args);
    levers.apply_to(options);
    if (options.held_out > 0 && options.planner == PlannerKind::ao_best)
        throw UsageError("--held-out: checks est and best plans; ao-best keeps improving its plan instead");
    const std::string tree = args.text("--tree", "reuse");
    if (tree != "reuse" && tree != "restart")
        throw UsageError("--tree: value '" + tree + "' is not one of reuse, restart");
    options.reuse_tree = tree == "reuse";
    if (options.shortcut_trials > 0 && options.planner != PlannerKind::ao_best)
        throw UsageError("--shortcut: shortcuts AO-B-EST's solutions between rounds; needs --planner ao-best");
    const std::size_t queries = args.count("--queries", 10, 1);
    const std::uint64_t seed = args.count("--seed", 1);
    const std::size_t threads = args.count("--threads", 1, 1, aobest::max_threads);
    options.batch_size = args.count("--batch", 1, 1);
    const std::string config = args.text("--config", "default");
    if (config != "default" && config != "paper")
        throw UsageError("--config: value '" + config + "' is not one of default, paper");
    options.algorithm1 = config == "paper";
    if (options.algorithm1 && options.batch_size > 1)
        throw UsageError("--config paper: plans one expansion at a time; drop --batch");
    options.threads = threads;
    const std::vector<double> checkpoints = args.positive_list("--cost-at");
    const std::string scene = args.text("--scene", "toy-peg");
    const std::string backend = args.text("--backend", "analytic");

    RunnerSettings settings = on_threads(threads);
    settings.plan_time_step_s = args.positive("--plan-time-step", 0.0);
    settings.overrides = levers.overrides;
    const auto runner = args.has("--scene-file") ? scene_file_runner(args.text("--scene-file", ""), backend, settings)
                                                 : find_scene(scene, backend, settings);
    if (!runner) throw UsageError("--scene/--backend: no scene '" + scene + "' on backend '" + backend + "' (--list)");
    const std::string eval_backend = args.text("--eval-backend", backend);
    if (eval_backend != backend) {
        RunnerSettings evaluation = settings;
        evaluation.plan_time_step_s = 0.0;
        evaluation.without_contact_spread = true;
        const auto evaluator = args.has("--scene-file")
                                   ? scene_file_runner(args.text("--scene-file", ""), eval_backend, evaluation)
                                   : find_scene(scene, eval_backend, evaluation);
        if (!evaluator)
            throw UsageError("--eval-backend: no scene '" + runner->scene + "' on backend '" + eval_backend + "'");
        options.evaluate_with = evaluator->evaluate;
    }

    const TerminalProgress progress;
    const std::string label = to_string(options.planner) + " " + runner->scene;
    std::vector<QueryRecord> records;
    std::size_t solved = 0;
    stop_on_interrupt();
    for (std::size_t q = 0; q < queries && !interrupt_requested; ++q) {
        records.push_back(runner->run(options, aobest::Rng::derive_seed(seed, q),
                                      progress.line(label, q, queries, solved)));
        solved += records.back().solved ? 1U : 0U;
    }
    progress.clear();
    if (interrupt_requested) {
        std::fprintf(stderr, "aobest-bench: interrupted: no summary, nothing written\n");
        return interrupted_exit_status;
    }

    const Summary summary = summarize(records);
    std::printf("scene %s, backend %s (rollouts on %s), planner %s, particles %zu, %zu queries of %.3g s, %zu rollouts per plan\n",
                runner->scene.c_str(), backend.c_str(), eval_backend.c_str(), to_string(options.planner).c_str(),
                options.planner == PlannerKind::est ? std::size_t{1} : options.particles, queries, options.time_s,
                options.rollouts);
    std::printf("  solve rate               %.3f\n", summary.solve_rate);
    std::printf("  median time to first    %8.3f s\n", summary.median_time_to_first_s);
    std::printf("  median cost             %8.4f\n", summary.median_cost);
    std::printf("  mean Monte-Carlo success %.3f strict (unsolved queries as 0: %.3f)\n", summary.mean_eval_success,
                summary.mean_eval_success_all);
    std::printf("                           %.3f as executed (unsolved queries as 0: %.3f)\n",
                summary.mean_eval_success_as_executed, summary.mean_eval_success_as_executed_all);
    if (options.held_out > 0) {
        std::size_t passed = 0;
        for (const auto& r : records) passed += r.held_out_passed ? 1U : 0U;
        std::printf("  held-out check passed    %zu of %zu queries\n", passed, queries);
    }
    for (const double t : checkpoints) {
        const CostAt c = cost_at(records, t);
        std::printf("  at %6.3g s: %5.1f %% solved, median best cost %.4f\n", t, 100.0 * c.solved_fraction,
                    c.median_cost);
    }
    if (args.has("--json")) write_json(args.text("--json", ""), *runner, settings, eval_backend, options, seed, threads, records, summary, checkpoints);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-bench", [&] { return run(argc, argv); });
}
