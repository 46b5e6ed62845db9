#pragma once
// The result of a planner call: a status and the trajectory it found.

#include <cstddef>
#include <limits>
#include <vector>

namespace aobest {

enum class PlanStatus {
    solved,            ///< a trajectory into the goal region with cost below the bound
    budget_exhausted,  ///< the termination predicate fired first
};

template <class BeliefT, class ControlT>
struct Plan {
    PlanStatus status = PlanStatus::budget_exhausted;
    std::vector<ControlT> controls;     ///< one per segment, in order
    std::vector<double> durations_s;    ///< duration of each segment
    std::vector<BeliefT> beliefs;       ///< the belief at every knot: start, then one per segment
    double cost = std::numeric_limits<double>::infinity();  ///< C(τ) of Eq. 5
    std::size_t iterations = 0;         ///< expansions tried so far (cumulative over calls)
    std::size_t nodes = 0;              ///< tree size when the call returned
    double elapsed_s = 0.0;             ///< wall time since the termination clock started

    [[nodiscard]] bool solved() const noexcept { return status == PlanStatus::solved; }
    [[nodiscard]] double duration_s() const noexcept {
        double t = 0.0;
        for (const double d : durations_s) t += d;
        return t;
    }
};

}  // namespace aobest
