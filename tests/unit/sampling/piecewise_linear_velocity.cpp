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
