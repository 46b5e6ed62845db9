// A cost of one's own: plan the toy peg (analytic backend, Eigen only) with
// AO-B-EST under the paper's spring work and under a cost that charges the
// contact force itself, and compare the peak force of the two plans.
//
// A cost is any type with `particle_rate(const aobest::ImpedanceSample&)`
// (one particle's rate at one instant, >= 0) and `time_rate()` (the floor
// l_min > 0 that AO-x needs); made from one number, the factories build it
// from the task's time floor (`planner.time_rate_W` of a scene file).
//
//   build/examples/aobest-custom-cost     # prints both plans, exits 0 when both are solved

#include <aobest/aobest.hpp>

#include <algorithm>
#include <cstdio>

namespace {

// ℓ = w |f|: the impedance's force magnitude, whatever the motion, so that a
// plan pays for pressing even where the spring does no work.
class ForceCost {
public:
    explicit ForceCost(double time_rate_W) : time_rate_W_(time_rate_W) {}

    [[nodiscard]] double particle_rate(const aobest::ImpedanceSample& s) const noexcept {
        return weight_W_per_N * s.wrench.head<3>().norm();
    }
    [[nodiscard]] double time_rate() const noexcept { return time_rate_W_; }

private:
    static constexpr double weight_W_per_N = 0.01;
    double time_rate_W_;
};

// The peak impedance force over the planning particles of a plan's beliefs.
template <class Problem, class Plan>
double peak_force_N(const Problem& problem, const Plan& plan) {
    auto workspace = problem.judged.make_workspace();
    workspace.run_as_executed(plan.beliefs.front().particle_count());
    aobest::ParticleBelief belief = plan.beliefs.front(), next;
    for (const auto& control : plan.controls) {
        (void)problem.judged.propagate(belief, control, next, workspace);
        std::swap(belief, next);
    }
    double peak = 0.0;
    for (const auto& p : workspace.peaks()) peak = std::max(peak, p.force_N);
    return peak;
}

template <class Problem>
bool plan_and_print(const char* name, const Problem& problem) {
    aobest::RobustOptions options;
    options.planner = aobest::PlannerKind::ao_best;
    options.budget = {.time_s = 60.0, .max_expansions = 20000};
    const auto result = aobest::plan_robust(problem, options, /*seed=*/3);
    if (!result.solved()) {
        std::printf("%-11s no plan\n", name);
        return false;
    }
    std::printf("%-11s cost %.4f, %zu segments, %.2f s of motion, peak force %.1f N\n", name, result.plan.cost,
                result.plan.controls.size(), result.plan.duration_s(), peak_force_N(problem, result.plan));
    return true;
}

}  // namespace

int main() {
    const auto toy = aobest::analytic::toy_peg();
    const aobest::analytic::PlanarBoxEngine engine(toy.scene);
    const auto spring_work = aobest::make_problem(engine, engine, toy.task);         // the paper's cost
    const auto force = aobest::make_problem<ForceCost>(engine, engine, toy.task);    // the cost above
    const bool both = plan_and_print("spring work", spring_work) && plan_and_print("force", force);
    return both ? 0 : 1;
}
