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

#include "aobest/concepts/feasible_planner.hpp"
#include "aobest/planners/termination.hpp"

#include <limits>
#include <vector>

namespace aobest {

struct AoxParams {
    bool reuse_tree = true;  ///< keep and prune the tree between rounds (else restart)
};

template <class PlanT>
struct AnytimeResult {
    PlanT best;                           ///< the cheapest plan found (unsolved if none)
    std::vector<Progress> cost_history;   ///< one entry per improvement, in time order
    std::size_t rounds = 0;               ///< planner calls that returned a solution

    [[nodiscard]] bool solved() const noexcept { return best.solved(); }
    [[nodiscard]] double time_to_first_s() const noexcept {
        return cost_history.empty() ? std::numeric_limits<double>::infinity() : cost_history.front().elapsed_s;
    }
};

template <FeasiblePlanner Planner>
AnytimeResult<typename Planner::plan_type> ao_x(Planner& planner, Termination& stop, const AoxParams& params = {}) {
    AnytimeResult<typename Planner::plan_type> result;
    auto record = [&](typename Planner::plan_type&& plan) {
        result.cost_history.push_back(Progress{plan.elapsed_s, plan.iterations, plan.nodes, plan.cost});
        stop.set_best_cost(plan.cost, plan.iterations, plan.nodes);
        result.best = std::move(plan);
        ++result.rounds;
    };
    auto first = planner.plan(stop, std::numeric_limits<double>::infinity());
    if (!first.solved()) {
        result.best = std::move(first);
        return result;
    }
    record(std::move(first));
    while (!stop.reached(planner.iterations())) {
        if (!params.reuse_tree) planner.restart();
        planner.prune_above(result.best.cost);
        auto next = planner.plan(stop, result.best.cost);
        if (!next.solved()) break;
        record(std::move(next));
    }
    return result;
}

}  // namespace aobest
