#include "aobest/assembly/spring_work.hpp"

#include <doctest/doctest.h>

using namespace aobest;

TEST_CASE("spring work counts the positive power the impedance delivers (-hᵀẋ), per the paper's formula") {
    const SpringWork cost(0.02);
    ImpedanceSample s;
    // Object lagging behind a set point that moves in +x: h_x < 0 (x - x_d < 0),
    // object moving in +x: the spring pulls it along, -hᵀẋ > 0.
    s.wrench << -5.0, 0, 0, 0, 0, 0;
    s.frame_twist << 0.1, 0, 0, 0, 0, 0;
    CHECK(cost.particle_rate(s) == doctest::Approx(0.5));
    // Paper form: -½(1 - sgn(hᵀẋ)) hᵀẋ.
    const double p = s.wrench.dot(s.frame_twist);
    CHECK(cost.particle_rate(s) == doctest::Approx(-0.5 * (1.0 - (p > 0 ? 1.0 : -1.0)) * p));
    // The spring braking the motion costs nothing.
    s.frame_twist *= -1.0;
    CHECK(cost.particle_rate(s) == 0.0);
    // Torque and angular velocity count in the same watts.
    s.wrench << 0, 0, 0, 0, -2.0, 0;
    s.frame_twist << 0, 0, 0, 0, 0.5, 0;
    CHECK(cost.particle_rate(s) == doctest::Approx(1.0));
    CHECK(cost.time_rate() == 0.02);
}

TEST_CASE("the time floor must be positive") {
    CHECK_THROWS_WITH_AS(SpringWork(0.0), doctest::Contains("cost.time_rate_W"), InvalidInput);
}
