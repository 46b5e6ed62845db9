// Planning over dynamics of one's own: B-EST and AO-x need only the
// concepts (docs/concepts.md), not aobest's particle or assembly types.
//
// A point robot in a corridor that ends in a wall. It does not know where
// it starts (±30 mm), so a belief is a set of hypotheses of its position
// moved by one shared velocity command. Driving into the wall funnels them
// together: the wall is what localises the robot, as the hole's walls
// localise a grasped part. The goal wants every hypothesis within 5 mm of a
// spot 20 mm before the wall, which no motion without contact can reach for
// all of them: the plan must press into the wall, then back off.
//
//   build/examples/aobest-custom-dynamics     # prints the plan, exits 0 when solved

#include <aobest/aobest.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace {

constexpr double wall_m = 0.2;  // the corridor ends here
constexpr double goal_m = 0.18;
constexpr double goal_radius_m = 0.005;
constexpr std::size_t hypotheses = 8;

// The belief: where each hypothesis is. A plain value (std::semiregular).
struct CorridorBelief {
    using projection_type = Eigen::Matrix<double, 1, 1>;  // what the cells discretise: the mean
    std::array<double, hypotheses> x{};

    [[nodiscard]] std::size_t particle_count() const { return hypotheses; }
    [[nodiscard]] std::size_t alive_count() const { return hypotheses; }
    [[nodiscard]] projection_type projection() const {
        double mean = 0.0;
        for (const double xi : x) mean += xi / hypotheses;
        return projection_type::Constant(mean);
    }
};

// A control: drive at `speed_mps` for `duration_s`.
struct Drive {
    double speed_mps = 0.0;
    double duration_s = 0.0;
};

// The dynamics: every hypothesis moves with the command and stops at the
// wall. The cost of a segment is its duration (a shortest-time plan).
struct CorridorDynamics {
    using belief_type = CorridorBelief;
    using control_type = Drive;
    struct workspace_type {};  // no scratch: propagation is closed-form

    [[nodiscard]] workspace_type make_workspace() const { return {}; }
    [[nodiscard]] double duration(const Drive& u) const { return u.duration_s; }
    aobest::SegmentOutcome propagate(const CorridorBelief& from, const Drive& u, CorridorBelief& to,
                                     workspace_type&) const {
        for (std::size_t i = 0; i < hypotheses; ++i) to.x[i] = std::min(wall_m, from.x[i] + u.speed_mps * u.duration_s);
        aobest::SegmentOutcome outcome;
        outcome.cost = u.duration_s;
        outcome.in_bounds = std::all_of(to.x.begin(), to.x.end(), [](double xi) { return xi > -0.5; });
        return outcome;
    }
};

struct NearSpot {
    [[nodiscard]] bool contains(const CorridorBelief& b) const {
        return std::all_of(b.x.begin(), b.x.end(), [](double xi) { return std::abs(xi - goal_m) < goal_radius_m; });
    }
};

struct RandomDrive {
    [[nodiscard]] Drive sample(const CorridorBelief&, aobest::Rng& rng) const {
        return {rng.uniform(-0.1, 0.1), rng.uniform(0.1, 1.0)};
    }
};

static_assert(aobest::DynamicsBackend<CorridorDynamics>);

}  // namespace

int main() {
    CorridorBelief start;
    for (std::size_t i = 0; i < hypotheses; ++i)
        start.x[i] = -0.03 + 0.06 * static_cast<double>(i) / static_cast<double>(hypotheses - 1);
    aobest::BestParams params;
    params.max_plan_duration_s = 20.0;
    params.threads = 1;
    auto planner = aobest::make_best(CorridorDynamics{}, NearSpot{}, RandomDrive{},
                                     aobest::GridCellMap<1>(Eigen::Matrix<double, 1, 1>::Constant(0.01)), start,
                                     params, /*seed=*/1);
    aobest::Termination stop(/*seconds=*/10.0, /*max_iterations=*/20000);
    const auto result = aobest::ao_x(planner, stop);
    if (!result.solved()) {
        std::printf("custom dynamics: no plan in %zu expansions\n", planner.iterations());
        return 1;
    }
    const auto& plan = result.best;
    std::printf("custom dynamics: plan of %zu segments, cost %.2f s, after %zu AO-x round(s)\n", plan.controls.size(),
                plan.cost, result.rounds);
    for (const Drive& u : plan.controls) std::printf("  drive %+.3f m/s for %.2f s\n", u.speed_mps, u.duration_s);
    const CorridorBelief& end = plan.beliefs.back();
    const auto [lo, hi] = std::minmax_element(end.x.begin(), end.x.end());
    std::printf("hypotheses end within [%.4f, %.4f] m of the corridor, goal %.3f ± %.3f m\n", *lo, *hi, goal_m,
                goal_radius_m);
    return NearSpot{}.contains(end) ? 0 : 1;
}
