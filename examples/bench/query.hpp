#pragma once
// One planning query of the harness: plan with EST, B-EST or AO-B-EST under a
// wall-clock budget, then evaluate the plan by Monte-Carlo rollouts. Shared by
// aobest-bench and the demo.

#include <aobest/aobest.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace aobest::bench {

enum class PlannerKind { est, best, ao_best };

[[nodiscard]] inline std::string to_string(PlannerKind kind) {
    switch (kind) {
        case PlannerKind::est: return "est";
        case PlannerKind::best: return "best";
        case PlannerKind::ao_best: break;
    }
    return "ao-best";
}

/// Monte-Carlo rollouts of a plan's controls over `rollouts` fresh grasps.
using Evaluator = std::function<EvaluationResult(const std::vector<SetPointRamp>& controls, std::size_t rollouts,
                                                 std::uint64_t seed)>;

/// The evaluator on `dynamics` for `task`'s start distribution and goal.
template <class Dynamics>
EvaluationResult evaluate_controls(const Dynamics& dynamics, const AssemblyTask& task, const std::vector<SetPointRamp>& controls,
                         std::size_t rollouts, std::uint64_t seed) {
    auto workspace = dynamics.make_workspace();
    return evaluate_plan(dynamics, controls, task.start_distribution(), ParticleGoalBall(task.goal), rollouts, seed,
                         workspace);
}

struct QueryOptions {
    PlannerKind planner = PlannerKind::best;
    std::size_t particles = 10;  ///< ignored by est (one nominal particle)
    double time_s = 10.0;        ///< wall-clock budget per query
    /// also stop after this many expansions, whichever of the two budgets ends
    /// first; 0 = time only. With a large time the tree does not depend on the
    /// machine's speed.
    std::size_t iterations = 0;
    std::size_t rollouts = 0;    ///< Monte-Carlo evaluation per plan; 0 = none
    bool reuse_tree = true;      ///< AO-x: prune and keep the tree, else restart
    /// plan with the paper's Algorithm 1 as written (`algorithm1`)
    bool algorithm1 = false;
    std::size_t batch_size = 1;         ///< BestParams::batch_size
    /// BestParams::threads; 0 = the scene's AssemblyParams::threads (which
    /// the rollouts use)
    std::size_t threads = 0;
    /// est and best: check each solution on this many held-out grasps and
    /// restart below `held_out_min_success` (planners/held_out_check.hpp); 0 = off
    std::size_t held_out = 0;
    double held_out_min_success = 0.96;
    /// Evaluates the plans instead of the planning dynamics (cross-engine
    /// evaluation); empty = the planning dynamics.
    Evaluator evaluate_with;
};

struct QueryRecord {
    std::uint64_t seed = 0;
    bool solved = false;
    double time_to_first_s = std::numeric_limits<double>::infinity();
    double cost = std::numeric_limits<double>::infinity();
    std::vector<std::pair<double, double>> cost_history;  ///< [t, c] at each improvement
    double eval_success = std::numeric_limits<double>::quiet_NaN();  ///< NaN when not evaluated
    double held_out_success = std::numeric_limits<double>::quiet_NaN();  ///< NaN without the check
    std::size_t candidates = 0;  ///< solutions checked on held-out grasps
    std::size_t iterations = 0;
    std::size_t iterations_to_first = 0;  ///< expansions tried up to the first solution
    ExpansionStats expansions;            ///< where all the query's expansions went
    std::size_t nodes = 0;
    double plan_duration_s = 0.0;
    std::vector<SetPointRamp> controls;

    /// The best cost known at time t of the query (inf before the first solution).
    [[nodiscard]] double cost_at(double t) const {
        double c = std::numeric_limits<double>::infinity();
        for (const auto& [time, cost_then] : cost_history)
            if (time <= t) c = cost_then;
        return c;
    }
};

using ProgressLine = std::function<void(const Progress&)>;

template <class Dynamics>
QueryRecord run_query(const Dynamics& dynamics, const AssemblyTask& task, const QueryOptions& options,
                      std::uint64_t seed, const ProgressLine& progress) {
    const bool nominal = options.planner == PlannerKind::est;
    AssemblyTask planning = task;
    planning.planner.batch_size = options.batch_size;
    planning.planner.threads = options.threads > 0 ? options.threads : task.assembly.threads;
    if (options.algorithm1) planning.planner = algorithm1(planning.planner);
    auto planner = make_best(dynamics, planning, task.start_belief(options.particles, seed, nominal), seed);
    Termination stop(options.time_s, options.iterations > 0 ? options.iterations : Termination::unlimited_iterations);
    if (progress) stop.on_progress(progress, 0.2);

    QueryRecord record;
    record.seed = seed;
    typename decltype(planner)::plan_type plan;
    if (options.planner == PlannerKind::ao_best) {
        auto result = ao_x(planner, stop, AoxParams{.reuse_tree = options.reuse_tree});
        for (const auto& p : result.cost_history) record.cost_history.emplace_back(p.elapsed_s, p.best_cost);
        if (!result.cost_history.empty()) record.iterations_to_first = result.cost_history.front().iterations;
        plan = std::move(result.best);
    } else if (options.held_out > 0) {
        auto success_of = [&](const auto& candidate) {
            return evaluate_controls(dynamics, task, candidate.controls, options.held_out,
                                     Rng::derive_seed(seed, 0x4E1D))
                .success_rate();
        };
        auto result = plan_until_held_out_success(planner, stop, success_of, options.held_out_min_success);
        record.held_out_success = result.best_success;
        record.candidates = result.candidates;
        plan = std::move(result.best);
        if (plan.solved()) record.cost_history.emplace_back(plan.elapsed_s, plan.cost);
        record.iterations_to_first = plan.iterations;
    } else {
        plan = planner.plan(stop);
        if (plan.solved()) record.cost_history.emplace_back(plan.elapsed_s, plan.cost);
        record.iterations_to_first = plan.iterations;
    }
    record.solved = plan.solved();
    record.iterations = planner.iterations();
    record.expansions = planner.stats();
    record.nodes = planner.node_count();
    if (!record.solved) return record;
    record.time_to_first_s = record.cost_history.front().first;
    record.cost = plan.cost;
    record.plan_duration_s = plan.duration_s();
    record.controls = plan.controls;
    if (options.rollouts > 0) {
        const std::uint64_t eval_seed = Rng::derive_seed(seed, 0xE7A1);
        record.eval_success = (options.evaluate_with
                                   ? options.evaluate_with(plan.controls, options.rollouts, eval_seed)
                                   : evaluate_controls(dynamics, task, plan.controls, options.rollouts, eval_seed))
                                  .success_rate();
    }
    return record;
}

[[nodiscard]] inline double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Summary {
    std::size_t queries = 0;
    double solve_rate = 0.0;
    double median_time_to_first_s = std::numeric_limits<double>::quiet_NaN();  ///< over solved queries
    double median_cost = std::numeric_limits<double>::quiet_NaN();             ///< over solved queries
    double mean_eval_success = std::numeric_limits<double>::quiet_NaN();       ///< over evaluated plans
    double mean_eval_success_all = std::numeric_limits<double>::quiet_NaN();   ///< unsolved queries as 0
};

[[nodiscard]] inline Summary summarize(const std::vector<QueryRecord>& records) {
    Summary s;
    s.queries = records.size();
    std::vector<double> times, costs;
    double eval_sum = 0.0;
    std::size_t evaluated = 0, solved = 0;
    for (const auto& r : records) {
        if (!r.solved) continue;
        ++solved;
        times.push_back(r.time_to_first_s);
        costs.push_back(r.cost);
        if (!std::isnan(r.eval_success)) {
            eval_sum += r.eval_success;
            ++evaluated;
        }
    }
    if (s.queries > 0) s.solve_rate = static_cast<double>(solved) / static_cast<double>(s.queries);
    s.median_time_to_first_s = median(times);
    s.median_cost = median(costs);
    if (evaluated > 0) {
        s.mean_eval_success = eval_sum / static_cast<double>(evaluated);
        if (evaluated == solved) s.mean_eval_success_all = eval_sum / static_cast<double>(s.queries);
    }
    return s;
}

/// The anytime state of the queries at time t: the share solved by then and
/// the median best cost among those.
struct CostAt {
    double solved_fraction = 0.0;
    double median_cost = std::numeric_limits<double>::quiet_NaN();
};

[[nodiscard]] inline CostAt cost_at(const std::vector<QueryRecord>& records, double t) {
    std::vector<double> c;
    for (const auto& r : records)
        if (const double cost = r.cost_at(t); std::isfinite(cost)) c.push_back(cost);
    CostAt out;
    if (!records.empty()) out.solved_fraction = static_cast<double>(c.size()) / static_cast<double>(records.size());
    out.median_cost = median(c);
    return out;
}

}  // namespace aobest::bench
