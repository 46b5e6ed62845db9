#pragma once
// AO-x, the asymptotically optimal meta-planner of Hauser & Zhou (T-RO 2016),
// as the paper's Algorithm 2 (Sec. IV-B): with B-EST inside it is AO-B-EST.
//
//   τ = plan(∞); c_best = cost(τ)
//   while withinTimeBudget():
//     τ = plan(c_best); c_best = cost(τ)
//
// Between rounds the tree is either kept and pruned of every node whose
// cost-to-come reaches the new bound (Hauser's own AO-EST: "resets seem to
// really hurt performance"), or restarted from the root; in both cases the
// cost becomes an axis of the cell map. Each round only accepts a trajectory
// strictly cheaper than the last, so the best cost never rises.
//
// One departure, off by default (`shortcut_trials`): with a
// `RefiningPlanner`, each solution is shortcut before the next round, so the
// rounds start from a cheaper bound than the first goal node under the last
// one (in 5 DoF those are near copies of the last solution, a fraction of a
// per cent cheaper).

#include "aobest/concepts/feasible_planner.hpp"
#include "aobest/errors.hpp"
#include "aobest/planners/termination.hpp"

#include <limits>
#include <string>
#include <vector>

namespace aobest {

struct AoxParams {
    bool reuse_tree = true;  ///< keep and prune the tree between rounds (else restart)
    /// Shortcut attempts on each solution before the next round (needs a
    /// `RefiningPlanner`); 0 = AO-x as Hauser & Zhou wrote it.
    std::size_t shortcut_trials = 0;
};

template <class PlanT>
struct AnytimeResult {
    PlanT best;                           ///< the cheapest plan found (unsolved if none)
    std::vector<Progress> cost_history;   ///< one entry per improvement, in time order
    std::size_t rounds = 0;               ///< planner calls that returned a solution (shortcuts not counted)

    [[nodiscard]] bool solved() const noexcept { return best.solved(); }
    [[nodiscard]] double time_to_first_s() const noexcept {
        return cost_history.empty() ? std::numeric_limits<double>::infinity() : cost_history.front().elapsed_s;
    }
};

namespace detail {

/// `plan` becomes the best of `result` (Algorithm 2's c_best = cost(τ)), and
/// `stop` learns its cost.
template <class PlanT>
void keep_as_best(AnytimeResult<PlanT>& result, Termination& stop, PlanT&& plan) {
    result.cost_history.push_back(Progress{plan.elapsed_s, plan.iterations, plan.nodes, plan.cost});
    stop.set_best_cost(plan.cost, plan.iterations, plan.nodes);
    result.best = std::move(plan);
}

/// Algorithm 2's loop after its first solution: while the budget lasts,
/// τ = plan(c_best), handed to `take(τ)`, which returns whether it restarted
/// the tree itself (then a restart round does not restart it again). Ends
/// at the first round that finds nothing cheaper.
template <FeasiblePlanner Planner, class Take>
void improve_while_budget(Planner& planner, Termination& stop, const AoxParams& params,
                          const AnytimeResult<typename Planner::plan_type>& result, Take&& take) {
    bool restarted = false;
    while (!stop.reached(planner.iterations())) {
        if (!params.reuse_tree && !restarted) planner.restart();
        planner.prune_above(result.best.cost);
        auto next = planner.plan(stop, result.best.cost);
        if (!next.solved()) break;
        restarted = take(std::move(next));
    }
}

}  // namespace detail

template <FeasiblePlanner Planner>
AnytimeResult<typename Planner::plan_type> ao_x(Planner& planner, Termination& stop, const AoxParams& params = {}) {
    if constexpr (!RefiningPlanner<Planner>) {
        if (params.shortcut_trials > 0)
            detail::refuse("aox.shortcut_trials", std::to_string(params.shortcut_trials),
                           "needs a planner that can refine its solutions (RefiningPlanner)");
    }
    using PlanT = typename Planner::plan_type;
    AnytimeResult<PlanT> result;
    auto solution = [&](PlanT&& plan) {
        ++result.rounds;
        detail::keep_as_best(result, stop, std::move(plan));
        if constexpr (RefiningPlanner<Planner>) {
            if (params.shortcut_trials > 0) {
                auto shorter = planner.refine(stop, params.shortcut_trials);
                if (shorter.solved() && shorter.cost < result.best.cost)
                    detail::keep_as_best(result, stop, std::move(shorter));
            }
        }
        return false;  // the tree is kept (and pruned) or restarted by the loop
    };
    auto first = planner.plan(stop, std::numeric_limits<double>::infinity());
    if (!first.solved()) {
        result.best = std::move(first);
        return result;
    }
    solution(std::move(first));
    detail::improve_while_budget(planner, stop, params, result, solution);
    return result;
}

}  // namespace aobest
