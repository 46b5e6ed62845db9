#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace aobest;
using namespace aobest::test;

namespace {

ParticleBelief noisy_start(std::size_t n, double z, std::uint64_t seed = 4) {
    Rng rng(seed);
    return sample_start_belief({Vector3(0.0, 0.0, z), Eigen::Quaterniond::Identity()}, GraspNoise{},
                               DofProjection::planar3, n, rng);
}

double spread(const ParticleBelief& b, int axis) {
    double mean = 0.0;
    for (const auto& p : b.particles) mean += p.pose.position[axis];
    mean /= static_cast<double>(b.particle_count());
    double var = 0.0;
    for (const auto& p : b.particles) var += std::pow(p.pose.position[axis] - mean, 2);
    return std::sqrt(var / static_cast<double>(b.particle_count()));
}

ParticleBelief run(const AnalyticDynamics& dyn, ParticleBelief b, const std::vector<SetPointRamp>& controls,
                   double* cost = nullptr) {
    auto ws = dyn.make_workspace();
    ParticleBelief next;
    for (const auto& u : controls) {
        const SegmentOutcome o = dyn.propagate(b, u, next, ws);
        if (cost != nullptr) *cost += o.cost;
        std::swap(b, next);
    }
    return b;
}

}  // namespace

TEST_CASE("in free space the grasp spread persists: each object follows the set point through its own grasp") {
    const AnalyticDynamics dyn = peg_dynamics();
    const ParticleBelief start = noisy_start(10, 0.0);
    Twist v = Twist::Zero();
    v[0] = 0.03;
    v[2] = -0.02;
    const ParticleBelief end = run(dyn, start, {{v, 0.4}, {v, 0.4}, hold(0.3), hold(1.0)});
    CHECK(spread(end, 0) == doctest::Approx(spread(start, 0)).epsilon(0.01));
    CHECK(spread(end, 2) == doctest::Approx(spread(start, 2)).epsilon(0.01));
    for (const auto& p : end.particles) {
        // Every particle rests at set point ∘ E_i, i.e. keeps its offset.
        CHECK(pose_distance(p.pose, compose(end.set_point.pose, p.grasp_error), 0.02) < 1e-4);
    }
    CHECK(end.set_point.pose.position.x() > 0.015);
}

TEST_CASE("contact collapses the spread: pressing onto a floor aligns the particles in z") {
    // Particles hang 10 mm above a floor (peg half-length 25 mm), set point pushed 5 mm into it.
    const double floor = -0.035;
    const AnalyticDynamics dyn = peg_dynamics(floor);
    const ParticleBelief start = noisy_start(10, 0.0);
    Twist down = Twist::Zero();
    down[2] = -0.05;
    const ParticleBelief end = run(dyn, start, {{down, 0.3}, hold(0.3), hold(0.5)});
    REQUIRE(end.alive_count() == 10);
    CHECK(spread(start, 2) > 0.001);
    CHECK(spread(end, 2) < 0.1 * spread(start, 2));
}

TEST_CASE("the set point follows the velocity ramp exactly") {
    const AnalyticDynamics dyn = peg_dynamics();
    auto ws = dyn.make_workspace();
    ParticleBelief b = noisy_start(2, 0.0);
    Twist v = Twist::Zero();
    v[0] = 0.04;
    v[4] = 0.2;
    ParticleBelief next;
    dyn.propagate(b, {v, 0.25}, next, ws);
    CHECK(next.set_point.pose.position.x() == doctest::Approx(0.5 * 0.04 * 0.25).epsilon(1e-12));
    CHECK(rotation_log(next.set_point.pose.orientation).y() == doctest::Approx(0.5 * 0.2 * 0.25).epsilon(1e-12));
    CHECK(next.set_point.twist == v);
    CHECK(next.time_s == doctest::Approx(0.25));
}

TEST_CASE("holding still in equilibrium costs exactly the time floor; moving costs more") {
    const AnalyticDynamics dyn = peg_dynamics();
    const ParticleBelief start = noisy_start(4, 0.0);
    double hold_cost = 0.0;
    run(dyn, start, {hold(0.5)}, &hold_cost);
    CHECK(hold_cost == doctest::Approx(0.5 * dyn.cost().time_rate()).epsilon(1e-9));
    Twist v = Twist::Zero();
    v[0] = 0.05;
    double move_cost = 0.0;
    run(dyn, start, {{v, 0.5}}, &move_cost);
    CHECK(move_cost > hold_cost);
}

TEST_CASE("a particle over the wrench limit is removed, the others go on") {
    const double floor = -0.03;
    const AnalyticDynamics dyn = peg_dynamics(floor);
    ParticleBelief b = noisy_start(1, 0.0);
    b.particles.push_back(b.particles[0]);
    // The second object hangs 100 mm lower in its grasp... higher: its grasp
    // error lifts it, so it meets no floor within the segment.
    b.particles[1].pose.position.z() += 0.1;
    b.particles[1].grasp_error.position.z() += 0.1;
    Twist down = Twist::Zero();
    down[2] = -0.2;
    // The set point sinks 50 mm, 45 mm below where the floor stops the first
    // particle: about 45 N > 30 N.
    auto ws = dyn.make_workspace();
    ParticleBelief next;
    const SegmentOutcome o = dyn.propagate(b, {down, 0.5}, next, ws);
    CHECK(o.removed == 1);
    CHECK_FALSE(next.particles[0].alive);
    CHECK(next.particles[1].alive);
}

TEST_CASE("results do not depend on the number of threads") {
    const ParticleBelief start = noisy_start(7, -0.02);
    Twist v = Twist::Zero();
    v[0] = 0.02;
    v[2] = -0.05;
    v[4] = 0.1;
    const std::vector<SetPointRamp> controls{{v, 0.3}, hold(0.2)};
    double c1 = 0.0, c2 = 0.0;
    const ParticleBelief one = run(peg_dynamics(-0.06, 1), start, controls, &c1);
    const ParticleBelief two = run(peg_dynamics(-0.06, 2), start, controls, &c2);
    CHECK(bitwise_equal(one, two));
    CHECK(std::memcmp(&c1, &c2, sizeof c1) == 0);
}

TEST_CASE("a workspace runs its particles on a pool it is given, or on the caller alone") {
    const AnalyticDynamics dynamics = peg_dynamics(-0.06, 2);
    detail::ThreadPool pool(3);
    CHECK(dynamics.make_workspace().threads() == 2);
    CHECK(dynamics.make_workspace(&pool).threads() == 3);
    CHECK(dynamics.make_workspace(nullptr).threads() == 1);
    const ParticleBelief start = noisy_start(7, -0.02);
    Twist v = Twist::Zero();
    v[2] = -0.05;
    const SetPointRamp down{v, 0.3};
    auto own = dynamics.make_workspace();
    auto shared = dynamics.make_workspace(&pool);
    auto alone = dynamics.make_workspace(nullptr);
    ParticleBelief a, b, c;
    (void)dynamics.propagate(start, down, a, own);
    (void)dynamics.propagate(start, down, b, shared);
    (void)dynamics.propagate(start, down, c, alone);
    CHECK(bitwise_equal(a, b));
    CHECK(bitwise_equal(a, c));
}

TEST_CASE("durations must be whole time steps, set points must stay in bounds") {
    AssemblyParams params;
    params.bounds.max_position_m = Vector3(0.01, 1.0, 1.0);
    const AnalyticDynamics dyn(analytic::PlanarBoxEngine(peg_scene()), params);
    auto ws = dyn.make_workspace();
    const ParticleBelief b = noisy_start(1, 0.0);
    ParticleBelief next;
    CHECK_THROWS_WITH_AS(dyn.propagate(b, hold(0.0105), next, ws), doctest::Contains("control.duration_s"),
                         InvalidInput);
    Twist v = Twist::Zero();
    v[0] = 0.05;
    CHECK_FALSE(dyn.propagate(b, {v, 0.5}, next, ws).in_bounds);  // ends at x = 12.5 mm
    CHECK(dyn.propagate(b, {v, 0.2}, next, ws).in_bounds);        // ends at x = 5 mm
}
