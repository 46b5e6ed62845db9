// The README's demo: the planar toy peg-in-hole on the analytic backend.
// Plans it with standard EST (one nominal particle) and with AO-B-EST
// (N = 10 particles), evaluates every plan on fresh rollouts drawn from the
// grasp uncertainty, and prints a table of success rates, cost and planning
// time. Robust plans come from the particles: EST's plans only work for the
// grasp they assumed.
//
//   aobest-demo [--queries 5] [--time 15] [--rollouts 200] [--seed 1] [--threads 2]

#include "cli.hpp"
#include "scenes.hpp"
#include "terminal_progress.hpp"

#include <cstdio>
#include <thread>

namespace {

using namespace aobest::bench;

struct Row {
    std::string planner;
    Summary summary;
};

int run(int argc, char** argv) {
    const Arguments args(argc, argv, {"--queries", "--time", "--rollouts", "--seed", "--threads"}, {});
    const std::size_t queries = args.count("--queries", 5, 1);
    const double time_s = args.positive("--time", 15.0);
    const std::size_t rollouts = args.count("--rollouts", 200, 1);
    const std::uint64_t seed = args.count("--seed", 1);
    const std::size_t threads = args.count("--threads", std::max(1U, std::thread::hardware_concurrency()), 1);

    const auto runner = find_scene("toy-peg", "analytic", threads);
    std::printf("toy peg: 10 mm peg, 10.5 mm hole, grasp noise 2.5 mm / 0.015 rad; %zu queries of %.3g s, %zu "
                "rollouts per plan, %zu threads\n",
                queries, time_s, rollouts, threads);
    const TerminalProgress progress;
    std::vector<Row> rows;
    for (const auto& [kind, particles] : {std::pair{PlannerKind::est, std::size_t{1}},
                                          std::pair{PlannerKind::ao_best, std::size_t{10}}}) {
        const QueryOptions options{kind, particles, time_s, rollouts, true};
        std::vector<QueryRecord> records;
        std::size_t solved = 0;
        for (std::size_t q = 0; q < queries; ++q) {
            records.push_back(runner->run(options, aobest::Rng::derive_seed(seed, q),
                                          progress.line(to_string(kind), q, queries, solved)));
            solved += records.back().solved ? 1U : 0U;
        }
        progress.clear();
        rows.push_back({kind == PlannerKind::est ? "EST (N = 1)" : "AO-B-EST (N = 10)", summarize(records)});
    }
    std::printf("\n%-18s %8s %14s %12s %14s\n", "planner", "solved", "first plan [s]", "median cost",
                "rollout success");
    for (const Row& r : rows)
        std::printf("%-18s %7.0f%% %14.2f %12.4f %13.1f%%\n", r.planner.c_str(), 100.0 * r.summary.solve_rate,
                    r.summary.median_time_to_first_s, r.summary.median_cost, 100.0 * r.summary.mean_eval_success);
    std::printf("\nfirst plan: median wall time to the first solution; cost: spring work plus time (J), median of "
                "the final plans;\nrollout success: share of fresh grasps for which the plan ends in the hole, at rest, "
                "never over 30 N / 3 N m.\n");
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-demo", [&] { return run(argc, argv); });
}
