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
//
// M held-out grasps measure a success rate only so well: a plan that truly
// succeeds 90 % of the time passes 45 of 50 grasps... or 48. With a
// confidence (`HeldOutRule::z` > 0) a candidate passes when the lower end of
// the Wilson score interval of its rate reaches `min_success`, not the raw
// rate; candidates are then ranked by that lower end.
//
// After a rejected candidate the tree restarts from the same root, or, when
// the caller says so (`restart_after`), from another belief: the grasps the
// candidate failed may join the planning grasps (assembly/adopt_grasps.hpp).

#include "aobest/concepts/feasible_planner.hpp"
#include "aobest/errors.hpp"
#include "aobest/planners/termination.hpp"

#include <cmath>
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

/// The lower end of the Wilson score interval of a success rate measured on
/// `trials` trials, at `z` standard normal quantiles (z = 0: the rate).
[[nodiscard]] inline double wilson_lower_bound(double rate, std::size_t trials, double z) {
    if (z == 0.0) return rate;
    const double n = static_cast<double>(trials);
    const double z2n = z * z / n;
    const double centre = rate + 0.5 * z2n;
    const double spread = z * std::sqrt(rate * (1.0 - rate) / n + 0.25 * z2n / n);
    return std::max(0.0, (centre - spread) / (1.0 + z2n));
}

/// When a candidate passes.
struct HeldOutRule {
    double min_success = 0.96;  ///< in (0, 1]
    /// > 0: pass on the lower end of the Wilson interval at z standard
    /// normal quantiles (1.645: one-sided 95 %); 0: on the raw rate
    double z = 0.0;
    std::size_t trials = 0;  ///< held-out grasps per candidate, >= 1 when z > 0

    void validate() const {
        require_in_left_open("held_out.min_success", min_success, 0.0, 1.0);
        require_non_negative("held_out.z", z);
        if (z > 0.0) require_nonzero_count("held_out.trials", trials);
    }

    /// What candidates are ranked by: the rate, or its Wilson lower bound.
    /// Refuses a `success` outside [0, 1] (the caller's `success_of` gave it).
    [[nodiscard]] double score(double success) const {
        if (!(success >= 0.0 && success <= 1.0))
            detail::refuse("held-out success", detail::describe(success), "must lie in [0, 1]");
        return wilson_lower_bound(success, trials, z);
    }
    [[nodiscard]] bool passes(double score) const noexcept { return score >= min_success; }
};

/// `success_of(plan)` returns the plan's success rate in [0, 1] on the
/// held-out grasps. Ties keep the earlier candidate.
template <FeasiblePlanner Planner, class SuccessOf>
    requires std::invocable<SuccessOf&, const typename Planner::plan_type&>
HeldOutResult<typename Planner::plan_type> plan_until_held_out_success(Planner& planner, Termination& stop,
                                                                       SuccessOf&& success_of, double min_success) {
    return plan_until_held_out_success(planner, stop, std::forward<SuccessOf>(success_of),
                                       HeldOutRule{.min_success = min_success});
}

/// As above, passing candidates by `rule`; `best_success` is then the raw
/// rate of the best-ranked candidate.
template <FeasiblePlanner Planner, class SuccessOf>
    requires std::invocable<SuccessOf&, const typename Planner::plan_type&>
HeldOutResult<typename Planner::plan_type> plan_until_held_out_success(Planner& planner, Termination& stop,
                                                                       SuccessOf&& success_of,
                                                                       const HeldOutRule& rule) {
    return plan_until_held_out_success(planner, stop, std::forward<SuccessOf>(success_of), rule,
                                       [&planner](const auto&) { planner.restart(); });
}

/// As above, with `restart_after(rejected)` in place of `planner.restart()`
/// after a candidate that does not pass: it must restart the tree, and may
/// give it another start belief (adopt_grasps.hpp). It is called after
/// `success_of` on the same candidate.
template <FeasiblePlanner Planner, class SuccessOf, class RestartAfter>
    requires std::invocable<SuccessOf&, const typename Planner::plan_type&> &&
             std::invocable<RestartAfter&, const typename Planner::plan_type&>
HeldOutResult<typename Planner::plan_type> plan_until_held_out_success(Planner& planner, Termination& stop,
                                                                       SuccessOf&& success_of,
                                                                       const HeldOutRule& rule,
                                                                       RestartAfter&& restart_after) {
    rule.validate();
    HeldOutResult<typename Planner::plan_type> result;
    double best_score = -1.0;
    while (!stop.reached(planner.iterations())) {
        auto candidate = planner.plan(stop, std::numeric_limits<double>::infinity());
        if (!candidate.solved()) {
            if (result.candidates == 0) result.best = std::move(candidate);
            break;
        }
        const double success = static_cast<double>(success_of(std::as_const(candidate)));
        const double score = rule.score(success);
        ++result.candidates;
        // Every earlier candidate scored below min_success, so a passing one is also the best.
        const bool passes = rule.passes(score);
        if (!passes) restart_after(std::as_const(candidate));
        if (score > best_score) {
            result.best = std::move(candidate);
            result.best_success = success;
            best_score = score;
        }
        if (passes) {
            result.passed = true;
            break;
        }
    }
    return result;
}

}  // namespace aobest
