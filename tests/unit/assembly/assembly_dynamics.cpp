#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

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
    for (std::size_t i = 0; i < end.particle_count(); ++i) {
        // Every particle rests at set point ∘ E_i, i.e. keeps its offset.
        CHECK(pose_distance(end.particles[i].pose, compose(end.set_point.pose, end.grasp_error(i)), 0.02) < 1e-4);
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
    // The second object sits 100 mm higher in its grasp: its grasp error
    // lifts it, so it meets no floor within the segment.
    b.particles[1].pose.position.z() += 0.1;
    ParticleTraits higher = b.traits_of(0);
    higher.grasp_error.position.z() += 0.1;
    b.traits = std::make_shared<const std::vector<ParticleTraits>>(std::vector{b.traits_of(0), higher});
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

TEST_CASE("a traced segment keeps every step, and tracing changes nothing it traces") {
    // Pressing onto a floor, so that the wrench and the spring work are not zero.
    const AnalyticDynamics dyn = peg_dynamics(-0.035);
    const ParticleBelief start = noisy_start(3, 0.0);
    Twist down = Twist::Zero();
    down[2] = -0.05;
    const SetPointRamp press{down, 0.6};  // the set point sinks 15 mm, 5 mm into the floor
    auto plain = dyn.make_workspace();
    AnalyticDynamics::workspace_type traced(std::size_t{2});  // on two threads: each writes its own particles
    traced.trace_steps(true);
    ParticleBelief untraced_end;
    ParticleBelief traced_end;
    const SegmentOutcome untraced = dyn.propagate(start, press, untraced_end, plain);
    const SegmentOutcome outcome = dyn.propagate(start, press, traced_end, traced);
    CHECK(plain.trace().empty());
    const std::size_t steps = dyn.steps_of(press.duration_s);
    REQUIRE(traced.trace().size() == start.particle_count() * (steps + 1));
    CHECK(outcome.cost == untraced.cost);
    double cost = 0.0;
    for (std::size_t k = 0; k < steps; ++k) {
        double rates = 0.0;
        for (std::size_t i = 0; i < start.particle_count(); ++i) rates += traced.trace()[i * (steps + 1) + k].spring_rate_W;
        cost += dyn.time_step() * (dyn.cost().time_rate() + rates / static_cast<double>(start.particle_count()));
    }
    CHECK(cost == doctest::Approx(outcome.cost).epsilon(1e-12));
    for (std::size_t i = 0; i < start.particle_count(); ++i) {
        const StepTrace& first = traced.trace()[i * (steps + 1)];
        const StepTrace& last = traced.trace()[i * (steps + 1) + steps];
        CHECK(first.pose.position == start.particles[i].pose.position);
        CHECK(last.pose.position == untraced_end.particles[i].pose.position);
        CHECK(last.pose.position == traced_end.particles[i].pose.position);
        CHECK(last.alive);
        CHECK(last.wrench.head<3>().norm() > 1.0);  // pressed onto the floor
    }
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
    ThreadPool pool(3);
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

namespace {

// Three particles with the nominal grasp, resting 10 mm above a floor, each
// with the contact parameters given (unset: the scene's).
ParticleBelief with_materials(const std::vector<ContactMaterial>& materials) {
    ParticleBelief b;
    auto traits = std::make_shared<std::vector<ParticleTraits>>();
    for (const ContactMaterial& m : materials) {
        b.particles.push_back(Particle{});
        traits->push_back({Pose{}, m});
    }
    b.traits = std::move(traits);
    return b;
}

// The set point sinks 20 mm (the part meets the floor after 10 mm and is
// pressed with about 10 N), then slides 20 mm along x and holds.
std::vector<SetPointRamp> press_and_slide() {
    Twist down = Twist::Zero();
    down[2] = -0.1;
    Twist along = Twist::Zero();
    along[0] = 0.1;
    return {{down, 0.2}, hold(0.2), {along, 0.2}, hold(0.2), hold(0.3)};
}

}  // namespace

TEST_CASE("model uncertainty: each particle slides with its own friction") {
    const AnalyticDynamics dyn = peg_dynamics(-0.035);
    ContactMaterial slippery, sticky;
    slippery.friction = 0.1;
    sticky.friction = 0.9;
    const ParticleBelief end = run(dyn, with_materials({slippery, {}, sticky}), press_and_slide());
    for (const auto& p : end.particles) REQUIRE(p.alive);
    const double slippery_x = end.particles[0].pose.position.x();
    const double nominal_x = end.particles[1].pose.position.x();
    const double sticky_x = end.particles[2].pose.position.x();
    // The spring drags each part until it pulls μ N: a lag of μ N / K.
    CHECK(slippery_x > nominal_x + 1e-3);
    CHECK(nominal_x > sticky_x + 3e-3);
    CHECK(slippery_x == doctest::Approx(0.02 - 0.1 * 10.0 / 1000.0).epsilon(0.1));
    // A particle without its own material moves as one in a belief without traits.
    ParticleBelief plain;
    plain.particles.push_back(Particle{});
    const ParticleBelief plain_end = run(dyn, plain, press_and_slide());
    CHECK(plain_end.particles[0].pose.position.x() == nominal_x);
}

TEST_CASE("model uncertainty: a softer contact lets the part sink deeper under the same press") {
    const AnalyticDynamics dyn = peg_dynamics(-0.035);
    ContactMaterial soft;
    soft.stiffness_N_per_m = 1e4;
    soft.damping_Ns_per_m = 150.0;
    Twist down = Twist::Zero();
    down[2] = -0.1;
    const ParticleBelief end = run(dyn, with_materials({{}, soft}), {{down, 0.2}, hold(0.2), hold(0.5)});
    // 10 N over 1e4 N/m is 1 mm of overlap; over the scene's 1e6 N/m, 10 µm.
    const double sink = end.particles[0].pose.position.z() - end.particles[1].pose.position.z();
    CHECK(sink == doctest::Approx(1e-3 - 1e-5).epsilon(0.15));
}

TEST_CASE("model uncertainty: a body keeps no material of the particle it simulated before") {
    const AnalyticDynamics dyn = peg_dynamics(-0.035);
    ContactMaterial sticky;
    sticky.friction = 0.9;
    auto ws = dyn.make_workspace();
    ParticleBelief next;
    const auto controls = press_and_slide();
    ParticleBelief b = with_materials({sticky});
    for (const auto& u : controls) {
        dyn.propagate(b, u, next, ws);
        std::swap(b, next);
    }
    // The same workspace (and world) now runs a particle of the scene's contact.
    ParticleBelief plain;
    plain.particles.push_back(Particle{});
    for (const auto& u : controls) {
        dyn.propagate(plain, u, next, ws);
        std::swap(plain, next);
    }
    CHECK(plain.particles[0].pose.position.x() == run(dyn, with_materials({{}}), controls).particles[0].pose.position.x());
}

TEST_CASE("model uncertainty: a table of traits that does not match the particles is refused") {
    const AnalyticDynamics dyn = peg_dynamics();
    ParticleBelief b = with_materials({{}, {}});
    b.particles.push_back(Particle{});
    auto ws = dyn.make_workspace();
    ParticleBelief next;
    CHECK_THROWS_WITH(dyn.propagate(b, hold(0.1), next, ws), doctest::Contains("belief.traits"));
    ContactMaterial bad;
    bad.friction = -0.2;
    CHECK_THROWS_WITH(dyn.propagate(with_materials({bad}), hold(0.1), next, ws),
                      doctest::Contains("belief.traits[0].material.friction"));
}
