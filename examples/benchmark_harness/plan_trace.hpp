#pragma once
// A plan replayed step by step for looking at it (aobest-view, --html): the
// planning particles through the planning dynamics as the planner modelled
// them, and fresh Monte-Carlo grasps through the rollout dynamics as
// executed (evaluate_plan's grasps, seed and semantics), each sampled at a
// rate. The replay is the dynamics' own propagate with its step trace on
// (Workspace::trace_steps), so what is shown is what planning and
// evaluation computed, knots and resets included.
// A plan whose set point leaves the dynamics' bounds is traced up to the
// segment that leaves them, as replay() and evaluate_plan stop there.
// At each sample the particles' contact points are kept too
// (Workspace::trace_contacts_at), which changes none of the motion.

#include <aobest/aobest.hpp>
#include <aobest/io/trajectory_export.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace aobest::bench {

/// A belief traced through a plan, sampled at `rate_hz`.
struct CloudTrace {
    std::vector<double> times_s;              ///< per sample
    std::vector<std::vector<Pose>> poses;     ///< [sample][particle]
    /// per particle: the first sample at which it was no longer alive (as
    /// modelled) or past the wrench limit (as executed), if any
    std::vector<std::optional<std::size_t>> removed_at;
    std::vector<double> mean_force_N;         ///< per sample: mean |f| of h over the particles still in
    std::vector<double> spring_work_J;        ///< per sample: ∫ mean spring-work rate so far (the cost without its time floor)
    /// [sample][particle]: its contact points there, as the engine reports
    /// them (assembly/contact_engine.hpp); empty for an engine that does not
    std::vector<std::vector<std::vector<ContactPoint>>> contacts;
    ParticleBelief end;                       ///< the belief at the end of the plan (or where it left the bounds)
    /// the segment whose set point left the dynamics' bounds, where the
    /// trace stops; none if the whole plan is traced
    std::optional<std::size_t> left_bounds_segment;
};

/// How a fresh grasp ended, under both readings (monte_carlo.hpp):
/// out_of_bounds when the plan's set point left the bounds before its end.
enum class GraspOutcome { success, over_limit, outside_goal, out_of_bounds };

struct FreshTrace {
    CloudTrace cloud;
    std::vector<GraspOutcome> strict;       ///< per grasp: the paper's reading
    std::vector<GraspOutcome> as_executed;  ///< per grasp: the plan run to its end whatever the wrench
};

namespace view_detail {

// Sample k of a plan of `steps` steps of `dt` at `rate_hz`: the step nearest
// to k / rate, the last one included.
[[nodiscard]] inline std::vector<std::size_t> sampled_steps(std::size_t steps, double dt, double rate_hz) {
    std::vector<std::size_t> out;
    const double end_s = static_cast<double>(steps) * dt;
    for (std::size_t k = 0; static_cast<double>(k) / rate_hz <= end_s + 1e-9; ++k)
        out.push_back(std::min(steps, static_cast<std::size_t>(std::llround(static_cast<double>(k) / rate_hz / dt))));
    if (out.back() != steps) out.push_back(steps);
    return out;
}

}  // namespace view_detail

/// `belief` replayed through `controls` on `dynamics`; as executed, a
/// particle keeps moving past the wrench limit and `removed_at` marks where
/// the strict reading would have removed it. A segment that leaves the
/// bounds ends the trace with one last sample, at its start.
template <class Dynamics>
CloudTrace trace_cloud(const Dynamics& dynamics, ParticleBelief belief, const std::vector<SetPointRamp>& controls,
                       double rate_hz, bool as_executed) {
    const std::size_t n = belief.particle_count();
    const double dt = dynamics.time_step();
    std::size_t total = 0;
    for (const SetPointRamp& u : controls) total += dynamics.steps_of(u.duration_s);
    const std::vector<std::size_t> wanted = view_detail::sampled_steps(total, dt, rate_hz);
    const WrenchLimits& limits = dynamics.params().limits;

    CloudTrace trace;
    trace.removed_at.assign(n, std::nullopt);
    auto workspace = dynamics.make_workspace();
    workspace.trace_steps(true);
    if (as_executed) workspace.run_as_executed(n);
    ParticleBelief next;
    std::size_t step = 0;  // global step of the segment's first step
    std::size_t sample = 0;
    double work = 0.0;
    // The contact steps of a segment of `steps` from global step `first`: the
    // wanted ones within it, as steps of the segment.
    const auto contact_steps = [&](std::size_t first, std::size_t steps) {
        std::vector<std::size_t> local;
        for (const std::size_t w : wanted)
            if (w >= first && w <= first + steps && (local.empty() || local.back() != w - first)) local.push_back(w - first);
        return local;
    };
    // Step `global_step`, particle i's state there being `at(i)` and its
    // contacts `contacts_of(i)`: removals, and a sample where one is wanted
    // (or `always`); returns the mean spring-work rate of the particles still in.
    const auto take_step = [&](std::size_t global_step, const auto& at, const auto& contacts_of, bool always) {
        double force = 0.0;
        double rate = 0.0;
        std::size_t in = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const StepTrace t = at(i);
            const bool out = !t.alive || (as_executed && limits.exceeded(t.wrench));
            if (out && !trace.removed_at[i]) trace.removed_at[i] = sample;
            if (trace.removed_at[i]) continue;
            force += t.wrench.template head<3>().norm();
            rate += t.spring_rate_W;
            ++in;
        }
        const double share = in > 0 ? 1.0 / static_cast<double>(in) : 0.0;
        if (always || (sample < wanted.size() && wanted[sample] == global_step)) {
            std::vector<Pose> poses(n);
            for (std::size_t i = 0; i < n; ++i) poses[i] = at(i).pose;
            trace.times_s.push_back(static_cast<double>(global_step) * dt);
            trace.poses.push_back(std::move(poses));
            trace.mean_force_N.push_back(force * share);
            trace.spring_work_J.push_back(work);
            std::vector<std::vector<ContactPoint>> contacts(n);
            for (std::size_t i = 0; i < n; ++i) contacts[i] = contacts_of(i);
            trace.contacts.push_back(std::move(contacts));
            ++sample;
        }
        return rate * share;
    };
    const std::vector<ContactPoint> none;
    const auto no_contacts = [&](std::size_t) -> const std::vector<ContactPoint>& { return none; };
    // A knot's contacts are the segment's that ends there: the next one
    // starts from a reset, after which an engine that reports its last
    // step's contacts (Bullet) has none, though the part still touches.
    std::vector<std::vector<ContactPoint>> knot_contacts(n);
    for (std::size_t s = 0; s < controls.size(); ++s) {
        const std::vector<std::size_t> local = contact_steps(step, dynamics.steps_of(controls[s].duration_s));
        workspace.trace_contacts_at(local);
        if (!dynamics.propagate(belief, controls[s], next, workspace).in_bounds) {
            // Nothing moved: the trace ends at the segment's first step, the
            // belief as the dynamics evaluates it there.
            trace.left_bounds_segment = s;
            const auto at_start = [&](std::size_t i) {
                const Particle& p = belief.particles[i];
                if (!p.alive) return StepTrace{p.pose, Wrench::Zero(), 0.0, false};
                const ImpedanceEvaluation e = dynamics.impedance().evaluate(p, belief.grasp_error(i), belief.set_point);
                return StepTrace{p.pose, e.sample.wrench, dynamics.cost().particle_rate(e.sample), true};
            };
            take_step(step, at_start, no_contacts, /*always=*/true);
            break;
        }
        const std::size_t steps = dynamics.steps_of(controls[s].duration_s);
        const bool last_segment = s + 1 == controls.size();
        // A segment's end knot is the next one's first step.
        for (std::size_t k = 0; k < steps || (last_segment && k == steps); ++k) {
            const auto traced = [&](std::size_t i) { return workspace.trace()[i * (steps + 1) + k]; };
            const auto at_k = std::lower_bound(local.begin(), local.end(), k);
            const auto contacts_at_k = [&](std::size_t i) -> const std::vector<ContactPoint>& {
                if (k == 0 && s > 0) return knot_contacts[i];
                if (at_k == local.end() || *at_k != k) return none;
                return workspace.traced_contacts(i, static_cast<std::size_t>(at_k - local.begin()));
            };
            const double rate = take_step(step + k, traced, contacts_at_k, /*always=*/false);
            if (k < steps) work += dt * rate;
        }
        const bool knot_kept = !local.empty() && local.back() == steps;
        for (std::size_t i = 0; i < n; ++i)
            knot_contacts[i] = knot_kept ? workspace.traced_contacts(i, local.size() - 1) : none;
        step += steps;
        std::swap(belief, next);
    }
    trace.end = std::move(belief);
    return trace;
}

/// `fresh` grasps drawn as evaluate_plan draws them (the task's start
/// distribution, i.i.d., `seed`), traced as executed, with each grasp's
/// outcome under both readings.
template <class Dynamics>
FreshTrace trace_fresh_grasps(const Dynamics& dynamics, const AssemblyTask& task,
                              const std::vector<SetPointRamp>& controls, std::size_t fresh, std::uint64_t seed,
                              double rate_hz) {
    const StartDistribution start = task.start_distribution();
    Rng rng(seed);
    ParticleBelief belief = sample_start_belief(start.set_point, start.noise, start.dof, fresh, rng,
                                                BeliefSampling::independent, start.contact);
    FreshTrace out;
    out.cloud = trace_cloud(dynamics, std::move(belief), controls, rate_hz, /*as_executed=*/true);
    const ParticleGoalBall goal(task.goal);
    for (std::size_t i = 0; i < fresh; ++i) {
        if (out.cloud.left_bounds_segment) {
            out.as_executed.push_back(GraspOutcome::out_of_bounds);
            out.strict.push_back(GraspOutcome::out_of_bounds);
            continue;
        }
        const bool assembled = goal.reached(out.cloud.end.particles[i]);
        const bool within = !out.cloud.removed_at[i];
        out.as_executed.push_back(assembled ? GraspOutcome::success : GraspOutcome::outside_goal);
        out.strict.push_back(!within ? GraspOutcome::over_limit
                                     : assembled ? GraspOutcome::success : GraspOutcome::outside_goal);
    }
    return out;
}

/// What a page of a plan shows over time.
struct PlanReplay {
    std::vector<TrajectorySample> set_points;  ///< the commanded set point, at the same rate
    CloudTrace planning;                       ///< the planner's particles, as it modelled them
    FreshTrace fresh;                          ///< fresh grasps as executed (none when not asked for)
};

}  // namespace aobest::bench
