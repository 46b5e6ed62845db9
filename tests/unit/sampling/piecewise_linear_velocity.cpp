#include "aobest/sampling/piecewise_linear_velocity.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace aobest;

TEST_CASE("sampled ramps respect speed bounds, duration quanta and the DoF projection") {
    PiecewiseLinearVelocityParams params;
    params.max_linear_speed_mps = 0.04;
    params.max_angular_speed_radps = 0.2;
    params.min_duration_s = 0.05;
    params.max_duration_s = 0.3;
    params.stop_probability = 0.25;
    params.dof = DofProjection::planar3;
    const double dt = 0.001;
    const PiecewiseLinearVelocity sampler(params, dt);
    Rng rng(1);
    const ParticleBelief belief;
    int stops = 0;
    constexpr int n = 20000;
    double longest = 0.0, shortest = 1.0;
    for (int i = 0; i < n; ++i) {
        const SetPointRamp u = sampler.sample(belief, rng);
        REQUIRE(u.end_twist.head<3>().norm() <= params.max_linear_speed_mps + 1e-15);
        REQUIRE(u.end_twist.tail<3>().norm() <= params.max_angular_speed_radps + 1e-15);
        // Locked axes of the planar projection: y, rotation about x and z.
        REQUIRE(u.end_twist[1] == 0.0);
        REQUIRE(u.end_twist[3] == 0.0);
        REQUIRE(u.end_twist[5] == 0.0);
        const double steps = u.duration_s / dt;
        REQUIRE(std::abs(steps - std::round(steps)) < 1e-9);
        longest = std::max(longest, u.duration_s);
        shortest = std::min(shortest, u.duration_s);
        stops += u.end_twist.isZero(0.0) ? 1 : 0;
    }
    CHECK(shortest == doctest::Approx(0.05));
    CHECK(longest == doctest::Approx(0.3));
    CHECK(stops == doctest::Approx(n * 0.25).epsilon(0.05));
}

TEST_CASE("the sampler refuses bounds it cannot honour") {
    PiecewiseLinearVelocityParams params;
    params.max_duration_s = 0.01;
    params.min_duration_s = 0.02;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, 0.001), doctest::Contains("sampler.max_duration_s"),
                         InvalidInput);
    params = {};
    params.max_linear_speed_mps = -1.0;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, 0.001), doctest::Contains("-1"), InvalidInput);
}

TEST_CASE("steering draws targets inside the bounds and ramps the set point toward them") {
    PiecewiseLinearVelocityParams params;
    params.dof = DofProjection::planar3;
    params.max_linear_speed_mps = 0.05;
    SetPointBounds bounds;
    bounds.min_position_m = Vector3(-0.02, -1.0, 0.0);
    bounds.max_position_m = Vector3(0.02, 1.0, 0.04);
    bounds.max_rotation_rad = 0.2;
    const PiecewiseLinearVelocity sampler(params, 0.001, bounds);
    Rng rng(3);
    ParticleBelief belief;
    belief.particles.resize(1);
    for (int i = 0; i < 200; ++i) {
        const Vector6 target = sampler.sample_target(rng);
        CHECK(target[0] >= -0.02);
        CHECK(target[0] <= 0.02);
        CHECK(target[2] >= 0.0);
        CHECK(target[2] <= 0.04);
        CHECK(std::abs(target[4]) <= 0.2 + 1e-12);
        CHECK(sampler.distance(target, target) == 0.0);
        const SetPointRamp u = sampler.steer(belief, target, rng);
        CHECK(u.end_twist.head<3>().norm() <= 0.05 + 1e-12);
        // From rest, the ramp's set point travels half its end twist times
        // its duration: toward the target on every free axis.
        for (const int axis : {0, 2})
            if (std::abs(target[axis]) > 1e-6) CHECK(u.end_twist[axis] * target[axis] > 0.0);
        CHECK(u.end_twist[1] == 0.0);  // a locked axis
    }
    // A target within reach is reached exactly: 2 Δ / T from rest.
    Vector6 near = Vector6::Zero();
    near[0] = 0.001;
    const SetPointRamp u = sampler.steer(belief, near, rng);
    CHECK(0.5 * u.end_twist[0] * u.duration_s == doctest::Approx(0.001));
    // Without finite bounds there is nowhere to draw targets.
    const PiecewiseLinearVelocity unbounded(params, 0.001);
    CHECK_THROWS_WITH_AS((void)unbounded.sample_target(rng), doctest::Contains("bounds.min_position_m"),
                         InvalidInput);
}
