#pragma once
// AO-x whose every improvement must pass the held-out check: a departure from
// the paper (docs/design.md, "AO-x with the held-out check").
//
// AO-x (ao_x.hpp) keeps whatever trajectory is cheapest, and cheaper is not
// more robust: a plan that presses less and sweeps less of the face covers
// fewer of the grasps it was not planned for. Here the first incumbent is the
// held-out loop's (plan_until_held_out_success), and a later round's solution,
// strictly cheaper than the incumbent as in AO-x, replaces it only when it
// also passes the check. A rejected solution restarts the tree (through
// `restart_after`, as in the held-out loop: a kept tree's next solution is a
// near-copy of the one rejected), and the bound stays the incumbent's cost.
//
// When no candidate passes before the budget ends, the result is the held-out
// loop's: the best-ranked candidate, `passed` false, and no AO-x round.

#include "aobest/concepts/feasible_planner.hpp"
#include "aobest/errors.hpp"
#include "aobest/planners/ao_x.hpp"
#include "aobest/planners/held_out_check.hpp"
#include "aobest/planners/termination.hpp"

#include <concepts>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

namespace aobest {

template <class PlanT>
struct HeldOutAnytimeResult : AnytimeResult<PlanT> {
    double best_success = std::numeric_limits<double>::quiet_NaN();  ///< `best`'s held-out success
    std::size_t candidates = 0;  ///< solutions checked, over the held-out loop and the rounds
    bool passed = false;         ///< `best` passed the rule (then every entry of cost_history did)
};

/// `success_of(plan)` returns the plan's success rate in [0, 1] on the
/// held-out grasps; `restart_after(rejected)` restarts the tree after a
/// candidate that fails `rule` (planner.restart(), or from another belief).
/// `params.shortcut_trials` must be 0: a shortcut solution is not checked.
template <FeasiblePlanner Planner, class SuccessOf, class RestartAfter>
    requires std::invocable<SuccessOf&, const typename Planner::plan_type&> &&
             std::invocable<RestartAfter&, const typename Planner::plan_type&>
HeldOutAnytimeResult<typename Planner::plan_type> ao_x_held_out(Planner& planner, Termination& stop,
                                                                SuccessOf&& success_of, const HeldOutRule& rule,
                                                                RestartAfter&& restart_after,
                                                                const AoxParams& params = {}) {
    if (params.shortcut_trials > 0)
        detail::refuse("aox.shortcut_trials", std::to_string(params.shortcut_trials),
                       "must be 0 with the held-out check (a shortcut solution is not checked)");
    using PlanT = typename Planner::plan_type;
    HeldOutAnytimeResult<PlanT> result;
    auto keep = [&](PlanT&& plan, double success) {
        ++result.rounds;
        detail::keep_as_best(result, stop, std::move(plan));
        result.best_success = success;
    };
    auto first = plan_until_held_out_success(planner, stop, success_of, rule, restart_after);
    result.candidates = first.candidates;
    result.passed = first.passed;
    if (!first.solved()) {
        result.best = std::move(first.best);
        return result;
    }
    keep(std::move(first.best), first.best_success);
    if (!result.passed) return result;
    detail::improve_while_budget(planner, stop, params, result, [&](PlanT&& next) {
        const double success = static_cast<double>(success_of(std::as_const(next)));
        ++result.candidates;
        const bool rejected = !rule.passes(rule.score(success));
        if (rejected)
            restart_after(std::as_const(next));
        else
            keep(std::move(next), success);
        return rejected;
    });
    return result;
}

/// As above, restarting from the same root after a rejected candidate.
template <FeasiblePlanner Planner, class SuccessOf>
    requires std::invocable<SuccessOf&, const typename Planner::plan_type&>
HeldOutAnytimeResult<typename Planner::plan_type> ao_x_held_out(Planner& planner, Termination& stop,
                                                                SuccessOf&& success_of, const HeldOutRule& rule,
                                                                const AoxParams& params = {}) {
    return ao_x_held_out(planner, stop, std::forward<SuccessOf>(success_of), rule,
                         [&planner](const auto&) { planner.restart(); }, params);
}

}  // namespace aobest
