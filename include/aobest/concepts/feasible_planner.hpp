#pragma once
// Concept `FeasiblePlanner`: what the AO-x meta-planner (Hauser & Zhou 2016;
// paper Sec. IV-B) needs of the planner it wraps.
//
// Semantic contract:
//  - `plan(stop, bound)` grows the search until it reaches the goal with a
//    trajectory of cost < `bound`, or `stop` says so; it returns a plan whose
//    `solved()` tells which. Iterations accumulate over calls.
//  - `prune_above(bound)` keeps the tree but drops every node whose cost-to-
//    come is >= `bound` (none of their descendants can do better, costs being
//    positive), and puts the cost axis into the sampling structure.
//  - `restart()` drops the whole tree but the root (the restart variant).
//  - Deterministic for a given seed and sequence of calls, under an
//    iteration budget.

#include <concepts>
#include <cstddef>

namespace aobest {

class Termination;  // planners/termination.hpp

template <class P>
concept FeasiblePlanner = requires(P& planner, const P& const_planner, Termination& stop, double bound) {
    typename P::plan_type;
    { planner.plan(stop, bound) } -> std::same_as<typename P::plan_type>;
    { planner.prune_above(bound) } -> std::same_as<void>;
    { planner.restart() } -> std::same_as<void>;
    { const_planner.iterations() } -> std::convertible_to<std::size_t>;
} && std::default_initializable<typename P::plan_type> && std::movable<typename P::plan_type> &&
    requires(const typename P::plan_type& plan) {
    // AO-x keeps the best plan and reports, per solution, when it came
    // (elapsed_s), after how many iterations and with how many nodes.
    { plan.solved() } -> std::convertible_to<bool>;
    { plan.cost } -> std::convertible_to<double>;
    { plan.elapsed_s } -> std::convertible_to<double>;
    { plan.iterations } -> std::convertible_to<std::size_t>;
    { plan.nodes } -> std::convertible_to<std::size_t>;
};

/// Refinement `RefiningPlanner`: the planner can also improve the solution
/// its last `plan` call returned, with at most `trials` attempts and within
/// `stop`, before any prune or restart; it returns the cheapest solution it
/// then knows (the same one when no attempt held).
template <class P>
concept RefiningPlanner = FeasiblePlanner<P> && requires(P& planner, Termination& stop, std::size_t trials) {
    { planner.refine(stop, trials) } -> std::same_as<typename P::plan_type>;
};

}  // namespace aobest
