// The predictions of the known-answer suite against Whitney's closed forms
// (support/whitney.hpp): the two-point geometry, the wedging depth μ d and
// the jamming diagram's two-point line, to first order in the tilt.
#include "support/whitney.hpp"

#include <doctest/doctest.h>

using namespace aobest::known_answer;

TEST_CASE("two-point contact: the corner on the wall, the face through the edge, l ≈ (D - d) / φ") {
    const PegInSlot g;
    for (const double tilt : {0.01, 0.05, 0.1}) {
        const TwoPointContact t = two_point_contact(g, tilt);
        CHECK(t.wall_point.x() == doctest::Approx(-g.slot_half_width_m).epsilon(1e-12));
        // The edge lies on the peg's right face: r from its axis.
        const Vector2 axis(std::sin(tilt), std::cos(tilt));
        const Vector2 off = t.edge_point - t.centre;
        CHECK(std::abs(off.x() * axis.y() - off.y() * axis.x()) == doctest::Approx(g.peg_half_width_m).epsilon(1e-12));
        const double clearance = 2.0 * (g.slot_half_width_m - g.peg_half_width_m);
        CHECK(t.insertion_depth_m == doctest::Approx(clearance / tilt).epsilon(3.0 * tilt));
        CHECK(two_point_contact_at_depth(g, t.insertion_depth_m).tilt_rad == doctest::Approx(tilt).epsilon(1e-9));
    }
}

TEST_CASE("wedging: two-point contact below l = mu d holds itself, above it does not") {
    // A close slot (0.1 mm) keeps the tilt small, where l < μ d is exact to first order.
    PegInSlot g;
    g.slot_half_width_m = 0.00505;
    for (const double mu : {0.2, 0.5, 1.0}) {
        const double mu_d = mu * 2.0 * g.peg_half_width_m;
        CHECK(wedges(two_point_contact_at_depth(g, 0.8 * mu_d), mu));
        CHECK_FALSE(wedges(two_point_contact_at_depth(g, 1.25 * mu_d), mu));
    }
    CHECK_FALSE(wedges(two_point_contact_at_depth(g, 0.003), 0.0));  // no friction, no wedging
}

TEST_CASE("two-point contact shallower than the slot's diagonal allows is refused") {
    const PegInSlot g;  // 10 mm in 10.5 mm: no two-point contact above √(D² − d²) = 3.2 mm
    CHECK_THROWS_AS((void)two_point_contact_at_depth(g, 0.003), std::invalid_argument);
    CHECK(two_point_contact_at_depth(g, 0.0033).insertion_depth_m == doctest::Approx(0.0033).epsilon(1e-9));
}

TEST_CASE("jamming: the torque that holds a pushed peg is Whitney's two-point line") {
    // A long peg in a close slot keeps the tilt small, where the line
    // M / (r F_z) = λ + μ f (1 + λ) (M about the tip, λ = l / (μ d),
    // f = F_x / F_z) is exact to first order.
    PegInSlot g;
    g.peg_half_length_m = 0.5;
    g.slot_half_width_m = 0.00501;
    const double r = g.peg_half_width_m, push = 10.0;
    for (const double mu : {0.2, 0.5})
        for (const double depth : {0.02, 0.05})
            for (const double f : {-0.2, 0.0, 0.2}) {
                const TwoPointContact t = two_point_contact_at_depth(g, depth);
                const Vector2 force(f * push, -push);
                const auto held = held_torques(t, mu, force);
                REQUIRE(held);
                // Held from the line on (a larger torque squeezes harder), never below.
                CHECK(held->hi == std::numeric_limits<double>::infinity());
                const Vector2 tip = t.centre - g.peg_half_length_m * Vector2(std::sin(t.tilt_rad), std::cos(t.tilt_rad));
                const double at_tip = held->lo + moment_y(t.centre - tip, force);
                const double lambda = depth / (mu * 2.0 * r);
                CHECK(at_tip / (r * push) == doctest::Approx(lambda + mu * f * (1.0 + lambda)).epsilon(0.01));
            }
}

TEST_CASE("a pure push slides a peg in two-point contact in, unless it wedges") {
    PegInSlot g;
    g.slot_half_width_m = 0.00505;
    const auto held = held_torques(two_point_contact_at_depth(g, 0.01), 0.3, Vector2(0.0, -10.0));
    REQUIRE(held);
    CHECK_FALSE(held->holds(0.0));
    const auto wedged = held_torques(two_point_contact_at_depth(g, 0.0025), 0.5, Vector2(0.0, -10.0));
    REQUIRE(wedged);
    CHECK(wedged->holds(0.0));
}
