#pragma once
// AssemblyDynamics: the impedance-controlled assembly model over any physics
// engine. Turns a `ContactEngine` into a `DynamicsBackend` over
// `ParticleBelief` with `SetPointRamp` controls (the `integrate` step of
// Algorithm 1):
//
//  1. the set point follows the ramp (`ramp_set_points`);
//  2. each particle gets -h of Eq. 6 through its own grasp (impedance.hpp);
//  3. a particle is removed at the first instant (knots included) where h
//     exceeds the wrench limit, or its state stops being finite (a workspace
//     may instead run as executed: the particle keeps moving and its peak
//     wrench is kept, for evaluating plans as a robot runs them);
//  4. the segment cost is Σ_steps Δt · (l_min + mean over alive particles of
//     ℓ(p_i)), ℓ evaluated at the start of each step (Eq. 5, rectangle rule).
//
// Parallelism: the particles are split into contiguous chunks, one physics
// world per chunk, run on the workspace's thread pool (its own, or one a
// planner shares with it). Particles are independent (each
// touches only the static environment) and each step's cost is reduced in
// particle order on one thread, so results are bit-identical for any number
// of threads.

#include "aobest/assembly/contact_engine.hpp"
#include "aobest/assembly/impedance.hpp"
#include "aobest/assembly/particle_belief.hpp"
#include "aobest/assembly/set_point_ramp.hpp"
#include "aobest/assembly/spring_work.hpp"
#include "aobest/concepts/cost_function.hpp"
#include "aobest/concepts/dynamics_backend.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/set_point_bounds.hpp"
#include "aobest/thread_pool.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aobest {

struct AssemblyParams {
    ImpedanceParams impedance;
    WrenchLimits limits;
    SetPointBounds bounds;
    std::size_t threads = 1;  ///< threads used to propagate particles, >= 1

    void validate() const {
        impedance.validate();
        limits.validate();
        bounds.validate();
        require_thread_count("threads", threads);
    }
};

/// The deepest overlap of the part with the environment at the goal pose
/// that still lets it get there (m). Parts resting at their goal report a few
/// micrometres at most (a tessellated mesh's facets); a peg 0.05 mm wider
/// than its hole overlaps each wall by 25 micrometres.
inline constexpr double goal_overlap_tolerance_m = 1e-5;

/// Refuses a goal at which the part overlaps the environment by `depth_m`,
/// deeper than `tolerance_m`.
inline void require_reachable_goal(double depth_m, double tolerance_m = goal_overlap_tolerance_m) {
    if (depth_m > tolerance_m)
        detail::refuse("goal.position_m", detail::describe(depth_m) + " m",
                       "of overlap with the environment at the goal pose (more than " + detail::describe(tolerance_m) +
                           " m): the part cannot reach the goal; is it wider than its hole?");
}

/// One particle at one time step of a traced segment (Workspace::trace_steps).
struct StepTrace {
    Pose pose;
    Wrench wrench = Wrench::Zero();  ///< h at that instant [N; N m]
    double spring_rate_W = 0.0;      ///< the cost's per-particle rate ℓ at that instant
    bool alive = false;              ///< false once removed (and at the step that removed it)
};

template <ContactEngine Engine, CostFunction<ImpedanceSample> Cost = SpringWork>
class AssemblyDynamics {
public:
    using belief_type = ParticleBelief;
    using control_type = SetPointRamp;
    using engine_type = Engine;

    class Workspace {
    public:
        /// Particles on a pool of its own with `threads` threads (1: on the caller).
        explicit Workspace(std::size_t threads)
            : own_pool_(threads > 1 ? std::make_unique<ThreadPool>(threads) : nullptr),
              pool_(own_pool_.get()) {}
        /// Particles on `shared` (a planner's pool), or on the caller when null.
        explicit Workspace(ThreadPool* shared) : pool_(shared) {}

        [[nodiscard]] std::size_t threads() const noexcept { return pool_ != nullptr ? pool_->size() : 1; }

        /// As executed, for beliefs of `particles` particles: from now on a
        /// particle whose h passes the wrench limit keeps moving (the robot
        /// does not watch the limit), and each particle's peak |force| and
        /// |torque| of h is kept, across segments, until the next call. A
        /// particle whose state stops being finite is still removed.
        void run_as_executed(std::size_t particles) {
            peaks_.assign(particles, WrenchPeak{});
            as_executed_ = true;
        }
        /// Back to the paper's model: a particle is removed at the limit.
        void run_as_modelled() noexcept {
            as_executed_ = false;
            peaks_.clear();
        }
        /// Per particle, the peaks met since `run_as_executed`.
        [[nodiscard]] const std::vector<WrenchPeak>& peaks() const noexcept { return peaks_; }

        /// Keep (or stop keeping) every particle's state at each step of a
        /// segment, knots included, until the next segment: for looking at a
        /// plan between its knots. Planning never needs it.
        void trace_steps(bool on) noexcept {
            tracing_ = on;
            trace_.clear();
        }
        /// The last segment's trace, particle-major: `trace()[i * (steps + 1) + k]`
        /// for step k = 0 … steps of particle i; empty unless tracing.
        [[nodiscard]] const std::vector<StepTrace>& trace() const noexcept { return trace_; }

        /// Keep each particle's contact points (an engine that models
        /// `ContactReportingEngine`; none otherwise) at these steps of every
        /// segment from now on: k in 0 … steps, ascending; empty: none. The
        /// contacts are those the world reports at step k before it steps
        /// (after a segment's reset, at k = 0, an engine that reports the last
        /// step's contacts has none). Asking changes no result.
        void trace_contacts_at(std::vector<std::size_t> steps) {
            for (std::size_t j = 1; j < steps.size(); ++j)
                if (!(steps[j] > steps[j - 1]))
                    detail::refuse("contact_steps[" + std::to_string(j) + "]", std::to_string(steps[j]),
                                   "must be greater than the step before it, " + std::to_string(steps[j - 1]));
            contact_steps_ = std::move(steps);
            contact_trace_.clear();
        }
        /// The last segment's contact points of particle i at the j-th step
        /// given to `trace_contacts_at` (empty where the segment had fewer
        /// steps, or the particle was out).
        [[nodiscard]] const std::vector<ContactPoint>& traced_contacts(std::size_t i, std::size_t j) const {
            return contact_trace_[i * contact_steps_.size() + j];
        }

    private:
        friend class AssemblyDynamics;
        template <class F>
        void run(std::size_t tasks, F&& f) {
            if (pool_ != nullptr) {
                pool_->run(tasks, std::forward<F>(f));
                return;
            }
            for (std::size_t t = 0; t < tasks; ++t) f(t);
        }

        std::unique_ptr<ThreadPool> own_pool_;
        ThreadPool* pool_ = nullptr;
        std::vector<typename Engine::world_type> worlds_;
        std::size_t bodies_per_world_ = 0;
        std::vector<SetPoint> set_points_;   // per step of the current segment, knots included
        std::vector<double> rates_;          // particle-major: rates_[i * steps + k]
        std::vector<double> forces_;         // with a guard, particle-major: |f| of h, forces_[i * steps + k]
        std::vector<std::size_t> chunk_steps_;  // with a guard, per chunk: the steps it evaluated before stopping
        std::vector<std::size_t> removed_at_;  // step of removal, `steps + 1` if never
        bool as_executed_ = false;
        std::vector<WrenchPeak> peaks_;        // per particle, while as executed
        bool tracing_ = false;
        std::vector<StepTrace> trace_;         // particle-major, steps + 1 per particle, while tracing
        std::vector<std::size_t> contact_steps_;  // the steps whose contacts are kept
        std::vector<std::vector<ContactPoint>> contact_trace_;  // particle-major, one per kept step
        // The last traits table checked: a tree shares one, so it is checked once.
        std::shared_ptr<const std::vector<ParticleTraits>> checked_traits_;
    };
    using workspace_type = Workspace;

    AssemblyDynamics(Engine engine, const AssemblyParams& params, Cost cost = Cost{})
        : engine_(std::move(engine)), params_(params), cost_(std::move(cost)),
          impedance_(params.impedance, engine_.body_inertia()) {
        params.validate();
        require_positive("engine.time_step_s", engine_.time_step());
        require_positive("cost.time_rate", cost_.time_rate());
    }

    /// A workspace whose particles run on `AssemblyParams::threads` threads.
    [[nodiscard]] Workspace make_workspace() const { return Workspace(params_.threads); }
    /// A workspace whose particles run on `pool`, or on the caller when null
    /// (models `PoolDynamics`: a planner's one pool serves every level).
    [[nodiscard]] Workspace make_workspace(ThreadPool* pool) const { return Workspace(pool); }
    [[nodiscard]] double time_step() const { return engine_.time_step(); }
    [[nodiscard]] double duration(const SetPointRamp& u) const { return u.duration_s; }
    [[nodiscard]] const Engine& engine() const noexcept { return engine_; }
    [[nodiscard]] const AssemblyParams& params() const noexcept { return params_; }
    [[nodiscard]] const Impedance& impedance() const noexcept { return impedance_; }
    [[nodiscard]] const Cost& cost() const noexcept { return cost_; }

    /// Number of whole time steps in `duration_s`; refuses anything else.
    [[nodiscard]] std::size_t steps_of(double duration_s) const {
        const double dt = engine_.time_step();
        require_positive("control.duration_s", duration_s);
        const std::optional<std::size_t> n = whole_steps(duration_s, dt);
        if (!n)
            detail::refuse("control.duration_s", detail::describe(duration_s),
                           "must be a positive whole multiple of the time step " + detail::describe(dt) + " s");
        return *n;
    }

    SegmentOutcome propagate(const ParticleBelief& from, const SetPointRamp& control, ParticleBelief& to,
                             Workspace& ws) const {
        return propagate(from, control, to, ws, SegmentLimits{});
    }

    /// As above, but stops the segment at the first step after which the
    /// child breaks `limits` for certain (models `AbandoningDynamics`): more
    /// particles removed than `limits.min_alive` allows, or a lower bound of
    /// the segment cost at `limits.max_cost`. With `limits.guard_force`, also
    /// the guard's step (models `GuardedDynamics`): the first step at which
    /// the mean |f| of h over the particles alive there rose to the guard
    /// from below it, among the steps every particle chunk simulated. A
    /// segment abandoned on several threads stops where their timing has
    /// it: a caller that needs the guard deterministic asks for it without
    /// `min_alive` and `max_cost` (B-EST does).
    SegmentOutcome propagate(const ParticleBelief& from, const SetPointRamp& control, ParticleBelief& to,
                             Workspace& ws, const SegmentLimits& limits) const {
        require_finite_entries("control.end_twist", control.end_twist);
        const std::size_t steps = steps_of(control.duration_s);
        const std::size_t n = from.particle_count();
        if (ws.as_executed_ && ws.peaks_.size() != n)
            detail::refuse("workspace.peaks", std::to_string(ws.peaks_.size()) + " particles",
                           "run_as_executed was given another count than the belief's " + std::to_string(n));
        if (from.traits && from.traits->size() != n)
            detail::refuse("belief.traits", std::to_string(from.traits->size()) + " entries",
                           "must hold one per particle, " + std::to_string(n));
        if (from.traits && from.traits != ws.checked_traits_) {
            check_materials(*from.traits);
            ws.checked_traits_ = from.traits;
        }
        to = from;
        if (!ws.contact_steps_.empty()) {
            ws.contact_trace_.resize(n * ws.contact_steps_.size());
            for (auto& points : ws.contact_trace_) points.clear();
        }
        ramp_set_points(from.set_point, control, steps, engine_.time_step(), ws.set_points_);
        SegmentOutcome outcome;
        for (const SetPoint& sp : ws.set_points_) outcome.in_bounds = outcome.in_bounds && params_.bounds.contains(sp.pose);
        if (!outcome.in_bounds) return outcome;  // invalid: skip the physics
        const std::size_t alive_at_start = from.alive_count();
        if (alive_at_start < limits.min_alive) {
            outcome.abandoned = true;
            return outcome;
        }
        ws.rates_.assign(n * steps, 0.0);
        ws.removed_at_.assign(n, steps + 1);
        const bool guarded = limits.guard_force > 0.0;
        if (guarded) ws.forces_.assign(n * steps, 0.0);
        if (ws.tracing_) {
            ws.trace_.assign(n * (steps + 1), StepTrace{});
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t k = 0; k <= steps; ++k) ws.trace_[i * (steps + 1) + k].pose = from.particles[i].pose;
        }

        const std::size_t chunks = std::min(ws.threads(), std::max<std::size_t>(n, 1));
        const std::size_t per_chunk = (n + chunks - 1) / std::max<std::size_t>(chunks, 1);
        ensure_worlds(ws, chunks, per_chunk);
        SegmentWatch watch(limits, alive_at_start, engine_.time_step(), cost_.time_rate());
        ws.chunk_steps_.assign(chunks, 0);
        ws.run(chunks, [&](std::size_t chunk) {
            const std::size_t first = chunk * per_chunk;
            const std::size_t last = std::min(n, first + per_chunk);
            ws.chunk_steps_[chunk] = simulate_chunk(ws.worlds_[chunk], first, last, steps, ws, to, watch, guarded);
        });

        for (std::size_t i = 0; i < n; ++i)
            if (from.particles[i].alive && !to.particles[i].alive) ++outcome.removed;
        if (guarded) outcome.guard_step = guard_step(from, steps, ws, limits.guard_force);
        if (watch.abandoned()) {
            outcome.abandoned = true;
            return outcome;
        }
        const double dt = engine_.time_step();
        for (std::size_t k = 0; k < steps; ++k) {
            const auto [sum, alive] = sum_over_alive(from, ws, ws.rates_, steps, k);
            const double mean = alive > 0 ? sum / static_cast<double>(alive) : 0.0;
            outcome.cost += dt * (cost_.time_rate() + mean);
        }
        to.set_point = ws.set_points_[steps];
        to.time_s = from.time_s + static_cast<double>(steps) * dt;
        return outcome;
    }

    /// The first `steps` steps of `control` from `from` as a control of
    /// their own (models `GuardedDynamics`): the ramp toward the twist it
    /// reaches there. Its set points agree with the first `steps` of the
    /// whole ramp to rounding.
    [[nodiscard]] SetPointRamp truncated(const ParticleBelief& from, const SetPointRamp& control,
                                         std::size_t steps) const {
        const std::size_t whole = steps_of(control.duration_s);
        if (steps == 0 || steps > whole)
            detail::refuse("truncated.steps", std::to_string(steps),
                           "must be in 1 … " + std::to_string(whole) + ", the steps of the control");
        const double share = static_cast<double>(steps) / static_cast<double>(whole);
        return {from.set_point.twist + (control.end_twist - from.set_point.twist) * share,
                static_cast<double>(steps) * engine_.time_step()};
    }

    /// Refuses a start belief with a particle inside the environment
    /// (deeper than `tolerance_m`), naming the particle and the depth.
    void check_start(const ParticleBelief& start, double tolerance_m = 1e-6) const {
        auto world = engine_.make_world(1);
        world.set_enabled(0, true);
        for (std::size_t i = 0; i < start.particle_count(); ++i) {
            const Particle& p = start.particles[i];
            require_finite_entries("start.particles[" + std::to_string(i) + "].pose.position", p.pose.position);
            world.reset_body(0, p.pose, p.twist);
            const double depth = world.penetration_depth(0);
            if (depth > tolerance_m)
                detail::refuse("start.particles[" + std::to_string(i) + "]", detail::describe(depth) + " m",
                               "of overlap: the start is in collision with the environment");
        }
    }

    /// Refuses a goal the part cannot reach: the part placed at `goal`
    /// overlaps the environment deeper than `tolerance_m` (a part wider than
    /// its hole, a goal inside a wall).
    void check_goal(const Pose& goal, double tolerance_m = goal_overlap_tolerance_m) const {
        require_finite_entries("goal.position_m", goal.position);
        auto world = engine_.make_world(1);
        world.set_enabled(0, true);
        world.reset_body(0, goal, Twist::Zero());
        require_reachable_goal(world.penetration_depth(0), tolerance_m);
    }

private:
    void ensure_worlds(Workspace& ws, std::size_t chunks, std::size_t per_chunk) const {
        if (ws.worlds_.size() >= chunks && ws.bodies_per_world_ >= per_chunk) return;
        const std::size_t bodies = std::max(per_chunk, ws.bodies_per_world_);
        ws.worlds_.clear();
        for (std::size_t c = 0; c < chunks; ++c) ws.worlds_.push_back(engine_.make_world(bodies));
        ws.bodies_per_world_ = bodies;
    }

    // Contact parameters only where the engine can give them.
    void check_materials(const std::vector<ParticleTraits>& traits) const {
        for (std::size_t i = 0; i < traits.size(); ++i) {
            const ContactMaterial& m = traits[i].material;
            if (m.nominal()) continue;
            const std::string field = "belief.traits[" + std::to_string(i) + "].material";
            if constexpr (MaterialEngine<Engine>)
                engine_.check_material(m, field);
            else
                detail::refuse(field, "set", "this engine gives every body the scene's contact parameters");
        }
    }

    [[nodiscard]] static bool finite_state(const Particle& p) {
        return p.pose.position.allFinite() && p.pose.orientation.coeffs().allFinite() && p.twist.allFinite();
    }

    // Checks the wrench limit at the particle's current state (as executed:
    // records its peak instead); on a breach, or a state that is no longer
    // finite, marks it removed at `step` and returns false.
    bool check_alive(Particle& p, std::size_t i, std::size_t step, const ImpedanceEvaluation& e, Workspace& ws) const {
        if (finite_state(p) && e.sample.wrench.allFinite()) {
            if (ws.as_executed_) {
                ws.peaks_[i].take(e.sample.wrench);
                return true;
            }
            if (!params_.limits.exceeded(e.sample.wrench)) return true;
        }
        p.alive = false;
        ws.removed_at_[i] = step;
        return false;
    }

    // Shared by the chunks of one segment: tells each of them when the child
    // has become invalid for certain, so that all stop simulating it.
    class SegmentWatch {
    public:
        SegmentWatch(const SegmentLimits& limits, std::size_t alive_at_start, double time_step_s, double time_rate)
            : affordable_removals_(alive_at_start - limits.min_alive), max_cost_(limits.max_cost),
              alive_at_start_(static_cast<double>(alive_at_start)), time_step_s_(time_step_s), time_rate_(time_rate) {}

        void count_removals(std::size_t removed) {
            if (removed == 0) return;
            if (removed_.fetch_add(removed, std::memory_order_relaxed) + removed > affordable_removals_) abandon();
        }

        // Adds one step to a chunk's running cost. A chunk's rates divided by
        // the particles alive at the start never exceed Eq. 5's mean (taken
        // over all chunks' rates and over fewer particles), so the running
        // cost is a lower bound of the segment's.
        void add_step_cost(double& chunk_cost, double chunk_rate_sum) {
            if (max_cost_ == std::numeric_limits<double>::infinity()) return;
            chunk_cost += time_step_s_ * (time_rate_ + chunk_rate_sum / alive_at_start_);
            if (chunk_cost >= max_cost_) abandon();
        }

        [[nodiscard]] bool abandoned() const { return abandoned_.load(std::memory_order_relaxed); }

    private:
        void abandon() { abandoned_.store(true, std::memory_order_relaxed); }

        std::size_t affordable_removals_;
        double max_cost_;
        double alive_at_start_;
        double time_step_s_;
        double time_rate_;
        std::atomic<std::size_t> removed_{0};
        std::atomic<bool> abandoned_{false};
    };

    // Step k of a particle-major per-step array (rates_, forces_), summed in
    // particle order over the particles alive at k, and their count.
    struct AliveSum {
        double sum = 0.0;
        std::size_t alive = 0;
    };
    [[nodiscard]] static AliveSum sum_over_alive(const ParticleBelief& from, const Workspace& ws,
                                                 const std::vector<double>& values, std::size_t steps, std::size_t k) {
        AliveSum out;
        for (std::size_t i = 0; i < from.particle_count(); ++i) {
            if (!from.particles[i].alive || ws.removed_at_[i] <= k) continue;
            out.sum += values[i * steps + k];
            ++out.alive;
        }
        return out;
    }

    // The guard's step (see propagate): over the steps every chunk evaluated.
    [[nodiscard]] static std::size_t guard_step(const ParticleBelief& from, std::size_t steps, const Workspace& ws,
                                                double guard_force) {
        const std::size_t evaluated = std::min(steps, *std::min_element(ws.chunk_steps_.begin(), ws.chunk_steps_.end()));
        bool below = false;
        for (std::size_t k = 0; k < evaluated; ++k) {
            const auto [sum, alive] = sum_over_alive(from, ws, ws.forces_, steps, k);
            if (alive == 0) return 0;
            const bool reached = sum >= guard_force * static_cast<double>(alive);
            if (reached && below && k > 0) return k;
            below = !reached;
        }
        return 0;
    }

    // Returns how many of the steps 0 … steps - 1 it evaluated: all of them
    // unless the segment was abandoned (a chunk whose particles were all
    // removed counts as complete: removed particles leave the guard's mean).
    std::size_t simulate_chunk(typename Engine::world_type& world, std::size_t first, std::size_t last,
                               std::size_t steps, Workspace& ws, ParticleBelief& to, SegmentWatch& watch,
                               bool guarded) const {
        const std::size_t capacity = ws.bodies_per_world_;
        for (std::size_t body = 0; body < capacity; ++body) {
            const std::size_t i = first + body;
            const bool active = i < last && to.particles[i].alive;
            world.set_enabled(body, active);
            if (!active) continue;
            if constexpr (MaterialEngine<Engine>) world.set_material(body, to.traits_of(i).material);
            world.reset_body(body, to.particles[i].pose, to.particles[i].twist);
        }
        double chunk_cost = 0.0;
        [[maybe_unused]] std::size_t next_contact_step = 0;  // into ws.contact_steps_
        for (std::size_t k = 0; k <= steps; ++k) {
            if constexpr (ContactReportingEngine<Engine>)
                if (next_contact_step < ws.contact_steps_.size() && ws.contact_steps_[next_contact_step] == k) {
                    for (std::size_t i = first; i < last; ++i)
                        if (to.particles[i].alive)
                            world.contacts(i - first, ws.contact_trace_[i * ws.contact_steps_.size() + next_contact_step]);
                    ++next_contact_step;
                }
            bool any_alive = false;
            std::size_t removed = 0;
            double rate_sum = 0.0;
            for (std::size_t i = first; i < last; ++i) {
                Particle& p = to.particles[i];
                if (!p.alive) continue;
                const ImpedanceEvaluation e = impedance_.evaluate(p, to.grasp_error(i), ws.set_points_[k]);
                const bool alive = check_alive(p, i, k, e, ws);
                if (ws.tracing_)
                    ws.trace_[i * (steps + 1) + k] = {p.pose, e.sample.wrench,
                                                      alive ? cost_.particle_rate(e.sample) : 0.0, alive};
                if (!alive) {
                    world.set_enabled(i - first, false);
                    ++removed;
                    continue;
                }
                any_alive = true;
                if (k == steps) continue;  // the end knot is checked, not stepped
                const double rate = cost_.particle_rate(e.sample);
                ws.rates_[i * steps + k] = rate;
                if (guarded) ws.forces_[i * steps + k] = e.sample.wrench.head<3>().norm();
                rate_sum += rate;
                world.apply_wrench(i - first, Impedance::body_wrench(e));
            }
            watch.count_removals(removed);
            if (k < steps) watch.add_step_cost(chunk_cost, rate_sum);
            if (k == steps || !any_alive) return steps;  // a removed particle's steps are not counted
            if (watch.abandoned()) return k + 1;
            world.step();
            for (std::size_t i = first; i < last; ++i) {
                Particle& p = to.particles[i];
                if (!p.alive) continue;
                p.pose = world.body_pose(i - first);
                p.twist = world.body_twist(i - first);
            }
        }
        return steps;
    }

    Engine engine_;
    AssemblyParams params_;
    Cost cost_;
    Impedance impedance_;
};

}  // namespace aobest
