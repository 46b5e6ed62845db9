#include "aobest/assembly/goal_play.hpp"
#include "aobest/backends/analytic/planar_box_engine.hpp"
#include "aobest/geometry/box_overlap.hpp"
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace aobest;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// A 10 x 50 mm peg (x-z) in a hole `hole_m` wide whose walls stand 60 mm
// tall around the goal, over a floor `floor_gap_m` below the peg's bottom
// at the goal (the origin).
analytic::PlanarBoxEngine peg_in_hole(double hole_m, double floor_gap_m = 0.0) {
    analytic::PlanarBoxScene scene = test::peg_scene();
    const double floor_top = -0.025 - floor_gap_m;
    const double wall = hole_m / 2.0 + 0.02;  // the walls' centres: 20 mm half-thickness
    scene.obstacles = {{{0.0, floor_top - 0.01}, {0.1, 0.01}},
                       {{-wall, 0.0}, {0.02, 0.03}},
                       {{+wall, 0.0}, {0.02, 0.03}}};
    return analytic::PlanarBoxEngine(scene);
}

GoalBallParams ball(double radius_m, double approach_radius_m = 0.005) {
    GoalBallParams goal;
    goal.radius_m = radius_m;
    goal.approach_radius_m = approach_radius_m;
    return goal;
}

const AxisPlay& along(const std::vector<AxisPlay>& play, int axis) {
    for (const AxisPlay& p : play)
        if (p.axis == axis) return p;
    FAIL("no axis " << axis);
    return play.front();
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("the play at the goal: each free axis each way, to the resolution; an unbounded way is open") {
    // A 10 mm peg on the floor of a 12 mm hole: 1 mm each side, the floor
    // right under it, nothing above.
    const auto play = measure_goal_play(peg_in_hole(0.012), ball(0.001), DofProjection::planar3);
    REQUIRE(play.size() == 3);  // x, z, rotation about y
    CHECK(along(play, 0).minus == doctest::Approx(0.001).epsilon(3e-3));
    CHECK(along(play, 0).plus == doctest::Approx(0.001).epsilon(3e-3));
    CHECK(along(play, 2).minus < 3e-6);
    CHECK(std::isinf(along(play, 2).plus));
    // Turning about its centre of mass drives a bottom corner into the floor.
    CHECK(along(play, 4).minus < 5e-4);
    CHECK(along(play, 4).plus < 5e-4);
}

TEST_CASE("the play about an axis is the angle at which the part meets the walls") {
    // Lifted off the floor in a tall 12 mm hole, the peg turns until its
    // corners (5 mm, 25 mm from its centre) reach the walls 6 mm from it:
    // 5 cos θ + 25 sin θ = 6.
    const auto play = measure_goal_play(peg_in_hole(0.012, 0.01), ball(0.001), DofProjection::planar3);
    double theta = 0.04;
    for (int i = 0; i < 20; ++i)
        theta -= (5.0 * std::cos(theta) + 25.0 * std::sin(theta) - 6.0) / (25.0 * std::cos(theta) - 5.0 * std::sin(theta));
    CHECK(along(play, 4).minus == doctest::Approx(theta).epsilon(5e-3));
    CHECK(along(play, 4).plus == doctest::Approx(theta).epsilon(5e-3));
}

TEST_CASE("a fit looser than the goal ball warns with its figures and what to change") {
    const GoalPlay check = check_goal_play(peg_in_hole(0.012), ball(0.001), DofProjection::planar3);
    REQUIRE(check.warnings.size() == 1);
    const std::string& warning = check.warnings[0];
    CAPTURE(warning);
    CHECK(contains(warning, "the part has 2.00 mm of play at the goal along x (-1.00 mm/+1.00 mm)"));
    CHECK(contains(warning, "the goal ball is 1.00 mm: particles at rest against either wall lie outside it"));
    CHECK(contains(warning, "make goal.radius_m larger than 1.00 mm or the fit tighter"));
}

TEST_CASE("a fit within the goal ball, or a ball larger than the play, gives no warning") {
    CHECK(check_goal_play(peg_in_hole(0.011), ball(0.001), DofProjection::planar3).warnings.empty());
    CHECK(check_goal_play(peg_in_hole(0.012), ball(0.00101), DofProjection::planar3).warnings.empty());
}

TEST_CASE("a wall beyond the approach radius: particles at rest on it are not even near the goal") {
    const GoalPlay check = check_goal_play(peg_in_hole(0.03), ball(0.001, 0.005), DofProjection::planar3);
    REQUIRE(check.warnings.size() == 1);
    CAPTURE(check.warnings[0]);
    CHECK(contains(check.warnings[0], "(-10.00 mm/+10.00 mm)"));
    CHECK(contains(check.warnings[0], "the approach radius 5.00 mm"));
    CHECK(contains(check.warnings[0], "make goal.radius_m and goal.approach_radius_m larger than 10.00 mm"));
}

TEST_CASE("a goal above its seat, farther than the ball: particles resting on the seat cannot be in it") {
    // The hole's walls are 0.4 mm from the peg; the floor 3 mm below it.
    const GoalPlay check = check_goal_play(peg_in_hole(0.0108, 0.003), ball(0.001), DofProjection::planar3);
    REQUIRE(check.warnings.size() == 1);
    CAPTURE(check.warnings[0]);
    CHECK(contains(check.warnings[0], "the part meets a wall 3.00 mm from the goal along z towards - and is free "
                                      "towards +"));
    CHECK(contains(check.warnings[0], "move goal.position_m onto the wall"));
    // 0.8 mm above its seat (the rail's goal) is within the ball.
    CHECK(check_goal_play(peg_in_hole(0.0108, 0.0008), ball(0.001), DofProjection::planar3).warnings.empty());
}

TEST_CASE("the rule: an axis warns when its nearer wall is at the radius or beyond, to the resolution") {
    const GoalBallParams goal = ball(0.001);
    auto warns = [&](double minus, double plus, int axis = 0) {
        return !goal_play_warnings({{axis, minus, plus}}, goal).empty();
    };
    CHECK(warns(0.001, 0.001));         // a 10 mm peg in a 12 mm hole
    CHECK(warns(0.0009995, 0.0012));    // within 1 µm of the radius: the measure cannot tell
    CHECK_FALSE(warns(0.000998, 0.000998));
    CHECK_FALSE(warns(0.0005, 0.0005));  // the wide pegs: ±0.5 mm
    CHECK_FALSE(warns(0.0002, 0.003));   // off centre: the nearer wall is within the ball
    CHECK_FALSE(warns(0.0, 0.001));      // Rail-3D's seat, 1 mm below its hook
    CHECK_FALSE(warns(0.0, 0.0065));     // Puzzle's pocket, 6.5 mm below the plate
    CHECK_FALSE(warns(inf, 0.0008));     // one wall, within the ball
    CHECK(warns(inf, 0.0012));
    CHECK_FALSE(warns(inf, inf));        // open both ways: nothing to rest on
    // A rotation counts through rotation_length_m (0.02 m): 0.05 rad is 1 mm.
    CHECK(warns(0.05, 0.06, 4));
    CHECK_FALSE(warns(0.049, 0.049, 4));
    CHECK_FALSE(warns(0.01, 0.06, 4));
    GoalBallParams unturned = goal;
    unturned.rotation_length_m = 0.0;  // rotations are not in the distance
    CHECK(goal_play_warnings({{4, 1.0, 1.0}}, unturned).empty());
}

TEST_CASE("a rotation's warning gives its angle, its pose distance and the rotation length to change") {
    GoalBallParams goal = ball(0.001);
    goal.rotation_length_m = 0.05;
    const auto warnings = goal_play_warnings({{4, 0.04, 0.04}}, goal);
    REQUIRE(warnings.size() == 1);
    CAPTURE(warnings[0]);
    CHECK(contains(warnings[0], "0.0800 rad of play at the goal about y (-0.0400 rad/+0.0400 rad)"));
    CHECK(contains(warnings[0], "2.00 mm of pose distance at goal.rotation_length_m = 0.05 m"));
    CHECK(contains(warnings[0], "goal.rotation_length_m smaller than 0.025 m"));
}

TEST_CASE("the play by an overlap measure of one's own: a square peg in a 12 mm square hole, in 5D") {
    // The boxes' exact overlap: the peg 10 mm square, the hole's four walls
    // 1 mm from it, its floor under the peg's bottom.
    const std::vector<Box> peg{{Pose{}, Vector3(0.005, 0.005, 0.025)}};
    std::vector<Box> hole;
    for (const Vector3& at : {Vector3(-0.026, 0, 0), Vector3(0.026, 0, 0), Vector3(0, -0.026, 0), Vector3(0, 0.026, 0)})
        hole.push_back({Pose{at, Eigen::Quaterniond::Identity()}, Vector3(0.02, 0.02, 0.03)});
    hole.push_back({Pose{Vector3(0, 0, -0.035), Eigen::Quaterniond::Identity()}, Vector3(0.1, 0.1, 0.01)});
    const GoalPlay check = check_goal_play([&](const Pose& pose) { return part_overlap_depth(peg, pose, hole); },
                                           ball(0.001), DofProjection::spatial5);
    REQUIRE(check.axes.size() == 5);
    for (int axis : {0, 1}) {
        CHECK(along(check.axes, axis).minus == doctest::Approx(0.001).epsilon(3e-3));
        CHECK(along(check.axes, axis).plus == doctest::Approx(0.001).epsilon(3e-3));
    }
    REQUIRE(check.warnings.size() == 2);
    CHECK(contains(check.warnings[0], "along x (-1.00 mm/+1.00 mm)"));
    CHECK(contains(check.warnings[1], "along y (-1.00 mm/+1.00 mm)"));
}
