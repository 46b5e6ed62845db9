#pragma once
// B-EST, the paper's Algorithm 1 (Sec. IV-A): an expansive space tree
// (Hsu et al.) over beliefs. Models `FeasiblePlanner`, so AO-x can wrap it.
//
//   V = {s_start}
//   while withinTimeBudget():
//     s  = sampleWeighted(V)          // CellMap::sample
//     u  = sampleControl()            // ControlSampler::sample
//     s' = integrate(s, u)            // DynamicsBackend::propagate
//     if isValid(s, u, c_best):       // in bounds, cost < bound, enough particles, t <= T_max
//       V.append(s'); E.append(s, u, s')
//       if s' ∈ 𝒢: return trajectory to s'
//   return failure
//
// One refinement (docs/design.md): the goal asks for rest, which a random
// control rarely gives. When the goal says a new node is near
// (`ApproachableGoal`) and the sampler knows how to stop (`StoppingSampler`),
// B-EST also expands that node with the stop controls, each counted as an
// iteration and checked by isValid like any other; the plan then ends with
// the robot at rest.
//
// A second one: when the goal can say how far a belief is from it
// (`GuidedGoal`), a share `goal_bias` of the parents is drawn from the
// `guide_nodes` closest nodes instead of through the cells (guided EST,
// Phillips et al. 2004, which the paper cites for sampleWeighted). The cells
// keep the tree spreading; the guide pushes the cloud on once part of it
// has found its way in.
//
// Parallel expansions (`batch_size`, `expansion_threads`): the parents and
// controls of a batch are drawn in order, then integrated concurrently, then
// checked and appended in order; see BestParams.
//
// Standard EST is this planner with a one-particle belief (the nominal grasp).
// All randomness comes from the planner's own Rng, drawn on the calling
// thread, so a seed and an iteration budget fix the tree.

#include "aobest/concepts/cell_map.hpp"
#include "aobest/concepts/control_sampler.hpp"
#include "aobest/concepts/dynamics_backend.hpp"
#include "aobest/concepts/goal_region.hpp"
#include "aobest/detail/thread_pool.hpp"
#include "aobest/errors.hpp"
#include "aobest/planners/closest_nodes.hpp"
#include "aobest/planners/plan.hpp"
#include "aobest/planners/search_tree.hpp"
#include "aobest/planners/termination.hpp"
#include "aobest/sampling/random.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <algorithm>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace aobest {

struct BestParams {
    /// isValid: the fraction of the N particles that must survive, in (0, 1].
    /// A node below the goal's γ can never reach the goal; default 1 keeps
    /// only beliefs in which no particle broke the wrench limit.
    double min_surviving_fraction = 1.0;
    /// T_max of the paper (Sec. III-B): longest trajectory considered, > 0.
    double max_plan_duration_s = 30.0;
    /// Resolution of the cost axis AO-x adds: cell size = bound / cost_cells, > 0.
    double cost_cells = 8.0;
    /// Share of the parents drawn from the nodes closest to the goal, in [0, 1).
    double goal_bias = 0.1;
    /// How many of the closest nodes the goal bias draws from, >= 1.
    std::size_t guide_nodes = 8;
    /// Expansions drawn together and integrated concurrently, >= 1. All
    /// parents of a batch are drawn before any of its children joins the
    /// tree, so the tree depends on the batch size (1: Algorithm 1 as
    /// written) but not on the threads.
    std::size_t batch_size = 1;
    /// Threads that integrate a batch, counting the caller, >= 1. Each
    /// expansion has its own workspace, whose dynamics may use threads too
    /// (AssemblyParams::threads): set that to 1 when batching.
    std::size_t expansion_threads = 1;

    void validate() const {
        require_in_left_open("planner.min_surviving_fraction", min_surviving_fraction, 0.0, 1.0);
        require_non_negative("planner.goal_bias", goal_bias);
        if (!(goal_bias < 1.0))
            detail::refuse("planner.goal_bias", detail::describe(goal_bias), "must be < 1: the cells keep the tree complete");
        require_nonzero_count("planner.guide_nodes", guide_nodes);
        require_nonzero_count("planner.batch_size", batch_size);
        require_nonzero_count("planner.expansion_threads", expansion_threads);
        require_positive("planner.max_plan_duration_s", max_plan_duration_s);
        require_positive("planner.cost_cells", cost_cells);
    }
};

template <DynamicsBackend Dynamics, GoalRegion<typename Dynamics::belief_type> Goal,
          ControlSampler<typename Dynamics::belief_type, typename Dynamics::control_type> Sampler,
          CellMap<typename Dynamics::belief_type::projection_type> Cells>
class Best {
public:
    using belief_type = typename Dynamics::belief_type;
    using control_type = typename Dynamics::control_type;
    using plan_type = Plan<belief_type, control_type>;
    using tree_type = SearchTree<belief_type, control_type>;

    Best(Dynamics dynamics, Goal goal, Sampler sampler, Cells cells, belief_type start, const BestParams& params,
         std::uint64_t seed)
        : dynamics_(std::move(dynamics)), goal_(std::move(goal)), sampler_(std::move(sampler)),
          cells_(std::move(cells)), params_(params), rng_(seed), start_(std::move(start)),
          closest_(params.guide_nodes) {
        params.validate();
        batch_.resize(params.batch_size);
        for (std::size_t k = 0; k < params.batch_size; ++k) workspaces_.push_back(dynamics_.make_workspace());
        pool_ = std::make_unique<detail::ThreadPool>(std::min(params.expansion_threads, params.batch_size));
        if (start_.particle_count() == 0) detail::refuse("start.particles", "0", "must hold at least one particle");
        restart();
    }

    /// Grows the tree until a goal node of cost < `cost_bound` or `stop`.
    plan_type plan(Termination& stop, double cost_bound = std::numeric_limits<double>::infinity()) {
        if (std::isnan(cost_bound)) detail::refuse("cost_bound", "nan", "must be a number");
        const std::size_t n = start_.particle_count();
        const auto min_alive =
            static_cast<std::size_t>(std::ceil(params_.min_surviving_fraction * static_cast<double>(n) - 1e-9));
        if (tree_.size() == 1 && cost_bound > 0.0 && goal_.contains(tree_[0].belief)) return extract(0, stop);
        while (!stop.reached(iterations_)) {
            stop.report(iterations_ + 1, tree_.size());
            propagate_batch();
            for (std::size_t k = 0; k < batch_.size(); ++k) {
                if (k > 0 && stop.reached(iterations_)) return failure(stop);
                Expansion& e = batch_[k];
                const auto node = accept(e.parent, e.control, e.outcome, e.child, cost_bound, min_alive);
                if (!node) continue;
                if (goal_.contains(tree_[*node].belief)) return extract(*node, stop);
                if constexpr (ApproachableGoal<Goal, belief_type> &&
                              StoppingSampler<Sampler, belief_type, control_type>) {
                    if (!goal_.near(tree_[*node].belief)) continue;
                    std::optional<std::size_t> last = node;
                    for (const control_type& halt : sampler_.stop_controls(tree_[*node].belief)) {
                        if (stop.reached(iterations_)) return failure(stop);
                        last = expand(*last, halt, cost_bound, min_alive);
                        if (!last) break;
                        if (goal_.contains(tree_[*last].belief)) return extract(*last, stop);
                    }
                }
            }
        }
        return failure(stop);
    }

    /// Tree reuse between AO-x rounds (Hauser's AO-EST): drop nodes of cost
    /// >= bound and file the rest under the cost axis too.
    void prune_above(double bound) {
        require_positive("cost_bound", bound);
        tree_.prune_above(bound);
        cells_.set_cost_cell_size(bound / params_.cost_cells);
        refile();
    }

    /// The restart variant: back to the root alone, without the cost axis.
    void restart() {
        tree_.reset(start_);
        cells_.set_cost_cell_size(0.0);
        refile();
    }

    [[nodiscard]] std::size_t iterations() const noexcept { return iterations_; }
    [[nodiscard]] std::size_t node_count() const noexcept { return tree_.size(); }
    [[nodiscard]] const tree_type& tree() const noexcept { return tree_; }
    [[nodiscard]] const Cells& cells() const noexcept { return cells_; }
    [[nodiscard]] const Dynamics& dynamics() const noexcept { return dynamics_; }
    [[nodiscard]] const belief_type& start() const noexcept { return start_; }

private:
    // sampleWeighted of Algorithm 1, with the goal bias when the goal guides.
    std::size_t sample_parent() {
        if constexpr (GuidedGoal<Goal, belief_type>) {
            if (params_.goal_bias > 0.0 && rng_.uniform() < params_.goal_bias && !closest_.empty())
                return closest_.sample(rng_);
        }
        return cells_.sample(rng_);
    }

    void file(std::size_t node) {
        cells_.insert(node, tree_[node].belief.projection(), tree_[node].cost);
        if constexpr (GuidedGoal<Goal, belief_type>) closest_.offer(node, goal_.distance(tree_[node].belief));
    }

    // sampleWeighted and sampleControl for the whole batch, in order on the
    // calling thread, then integrate for each, concurrently: the batch
    // depends on the seed and the batch size only.
    void propagate_batch() {
        for (Expansion& e : batch_) {
            e.parent = sample_parent();
            e.control = sampler_.sample(tree_[e.parent].belief, rng_);
        }
        pool_->run(batch_.size(), [&](std::size_t k) {
            Expansion& e = batch_[k];
            e.outcome = dynamics_.propagate(tree_[e.parent].belief, e.control, e.child, workspaces_[k]);
        });
    }

    // integrate + isValid + append of Algorithm 1 for one control, on the
    // calling thread (the stop controls).
    std::optional<std::size_t> expand(std::size_t parent, const control_type& u, double cost_bound,
                                      std::size_t min_alive) {
        const SegmentOutcome outcome = dynamics_.propagate(tree_[parent].belief, u, child_, workspaces_[0]);
        return accept(parent, u, outcome, child_, cost_bound, min_alive);
    }

    // isValid + append for a propagated control; counts an iteration.
    // Returns the new node, or nothing when isValid rejects it.
    std::optional<std::size_t> accept(std::size_t parent, const control_type& u, const SegmentOutcome& outcome,
                                      const belief_type& child, double cost_bound, std::size_t min_alive) {
        ++iterations_;
        const double cost = tree_[parent].cost + outcome.cost;
        const double time = tree_[parent].time_s + dynamics_.duration(u);
        // isValid: inside the state space, the cost bound of AO-x, enough
        // survivors, T_max.
        if (!outcome.in_bounds || !(cost < cost_bound) || child.alive_count() < min_alive ||
            time > params_.max_plan_duration_s)
            return std::nullopt;
        const std::size_t node = tree_.add(child, u, parent, cost, time);
        file(node);
        return node;
    }

    plan_type failure(const Termination& stop) const {
        plan_type out;
        out.iterations = iterations_;
        out.nodes = tree_.size();
        out.elapsed_s = stop.elapsed_s();
        return out;
    }

    void refile() {
        cells_.clear();
        closest_.clear();
        for (std::size_t i = 0; i < tree_.size(); ++i) file(i);
    }

    plan_type extract(std::size_t leaf, const Termination& stop) const {
        plan_type plan;
        plan.status = PlanStatus::solved;
        for (const std::size_t i : tree_.path_to(leaf)) {
            const auto& node = tree_[i];
            if (i != 0) {
                plan.controls.push_back(node.control);
                plan.durations_s.push_back(dynamics_.duration(node.control));
            }
            plan.beliefs.push_back(node.belief);
        }
        plan.cost = tree_[leaf].cost;
        plan.iterations = iterations_;
        plan.nodes = tree_.size();
        plan.elapsed_s = stop.elapsed_s();
        return plan;
    }

    Dynamics dynamics_;
    Goal goal_;
    Sampler sampler_;
    Cells cells_;
    BestParams params_;
    Rng rng_;
    struct Expansion {
        std::size_t parent = 0;
        control_type control{};
        SegmentOutcome outcome;
        belief_type child;
    };
    std::vector<Expansion> batch_;
    std::vector<typename Dynamics::workspace_type> workspaces_;  // one per expansion of a batch
    std::unique_ptr<detail::ThreadPool> pool_;
    belief_type start_;
    tree_type tree_;
    belief_type child_;
    detail::ClosestNodes closest_;
    std::size_t iterations_ = 0;
};

}  // namespace aobest
