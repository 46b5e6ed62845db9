#pragma once
// Planning until a plan passes a check on held-out grasps: a departure from
// the paper (docs/design.md, "Held-out check").
//
// B-EST's plan is robust for the N grasps it was planned with, and for most
// grasps near them, but a plan's success on fresh grasps varies from plan to
// plan (on Peg-3D, 76-100 % over 20 plans at N = 10). The check estimates
// each candidate's success on grasps the planner never saw (the caller's
// `success_of`, e.g. Monte-Carlo rollouts from a fixed seed) and restarts the
// tree after a candidate below `min_success`: a kept tree's later solutions
// are near-copies of the rejected one. When the budget ends first, the
// candidate with the best held-out success is returned.

#include "aobest/concepts/feasible_planner.hpp"
#include "aobest/errors.hpp"
#include "aobest/planners/termination.hpp"

#include <concepts>
#include <cstddef>
#include <limits>
#include <utility>

namespace aobest {

template <class PlanT>
struct HeldOutResult {
    PlanT best;                     ///< the candidate with the best held-out success (unsolved if none)
    double best_success = std::numeric_limits<double>::quiet_NaN();  ///< its held-out success
    std::size_t candidates = 0;     ///< solutions checked
    bool passed = false;            ///< `best` reached `min_success`

    [[nodiscard]] bool solved() const noexcept { return best.solved(); }
};

/// `success_of(plan)` returns the plan's success rate in [0, 1] on the
/// held-out grasps. Ties keep the earlier candidate.
template <FeasiblePlanner Planner, class SuccessOf>
    requires std::invocable<SuccessOf&, const typename Planner::plan_type&>
HeldOutResult<typename Planner::plan_type> plan_until_held_out_success(Planner& planner, Termination& stop,
                                                                       SuccessOf&& success_of, double min_success) {
    require_in_left_open("held_out.min_success", min_success, 0.0, 1.0);
    HeldOutResult<typename Planner::plan_type> result;
    while (!stop.reached(planner.iterations())) {
        auto candidate = planner.plan(stop);
        if (!candidate.solved()) {
            if (result.candidates == 0) result.best = std::move(candidate);
            break;
        }
        const double success = static_cast<double>(success_of(std::as_const(candidate)));
        if (!(success >= 0.0 && success <= 1.0))
            detail::refuse("held-out success", detail::describe(success), "must lie in [0, 1]");
        ++result.candidates;
        if (result.candidates == 1 || success > result.best_success) {
            result.best = std::move(candidate);
            result.best_success = success;
        }
        if (result.best_success >= min_success) {
            result.passed = true;
            break;
        }
        planner.restart();
    }
    return result;
}

}  // namespace aobest
