#include "aobest/assembly/piecewise_linear_velocity.hpp"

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
    const double dt = 0.001;
    const PiecewiseLinearVelocity sampler(params, DofProjection::planar3, dt);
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

TEST_CASE("slides keep a pressed belief's press: the linear twist loses its component along it") {
    PiecewiseLinearVelocityParams params;
    params.stop_probability = 0.0;
    const double dt = 0.001;
    const PiecewiseLinearVelocity paper(params, DofProjection::planar3, dt);
    params.slide_probability = 1.0;
    params.slide_press_m = 0.002;
    const PiecewiseLinearVelocity sliding(params, DofProjection::planar3, dt);
    // One particle with the nominal grasp, the set point 4 mm below it and
    // 3 mm to +x (a press into a face tilted from the floor); y is locked
    // in the planar projection, so its offset is not part of the press.
    ParticleBelief pressed;
    pressed.particles.resize(1);
    pressed.set_point.pose.position = Vector3(0.003, 0.05, -0.004);
    const Vector3 press = sliding.free_press(pressed);
    CHECK(press.isApprox(Vector3(0.003, 0.0, -0.004)));
    Rng a(3), b(3);
    for (int i = 0; i < 200; ++i) {
        const SetPointRamp drawn = paper.sample(pressed, a);
        (void)a.uniform();  // the slide's own draw, so that both streams stay aligned
        const SetPointRamp slide = sliding.sample(pressed, b);
        CHECK(slide.duration_s == drawn.duration_s);
        CHECK(std::abs(slide.end_twist.head<3>().dot(press.normalized())) < 1e-15);
        const Vector3 normal = press.normalized();
        const Vector3 tangent = drawn.end_twist.head<3>() - normal.dot(drawn.end_twist.head<3>()) * normal;
        CHECK((slide.end_twist.head<3>() - tangent).norm() < 1e-15);
        CHECK(slide.end_twist.tail<3>() == drawn.end_twist.tail<3>());
    }
    // Less stretch than slide_press_m is not a press: the draw stands.
    ParticleBelief touching = pressed;
    touching.set_point.pose.position = Vector3(0.0, 0.0, -0.001);
    Rng c(4), d(4);
    const SetPointRamp free_draw = paper.sample(touching, c);
    CHECK(sliding.sample(touching, d).end_twist == free_draw.end_twist);
    CHECK(paper_controls(params).slide_probability == 0.0);
}

TEST_CASE("fine moves scale a share of the drawn twists down") {
    PiecewiseLinearVelocityParams params;
    const PiecewiseLinearVelocity paper(params, DofProjection::planar3, 0.001);
    params.fine_probability = 0.25;
    params.fine_scale = 0.1;
    const PiecewiseLinearVelocity fine(params, DofProjection::planar3, 0.001);
    const ParticleBelief belief;
    Rng a(5), b(5);
    int scaled = 0;
    constexpr int n = 4000;
    for (int i = 0; i < n; ++i) {
        const SetPointRamp drawn = paper.sample(belief, a);
        // The fine move's own draw, after every draw but a stop's.
        const bool chosen = !drawn.end_twist.isZero(0.0) && a.uniform() < params.fine_probability;
        const SetPointRamp u = fine.sample(belief, b);
        REQUIRE(u.duration_s == drawn.duration_s);
        REQUIRE(u.end_twist == (chosen ? (drawn.end_twist * 0.1).eval() : drawn.end_twist));
        scaled += chosen ? 1 : 0;
    }
    CHECK(scaled == doctest::Approx(n * 0.8 * 0.25).epsilon(0.1));  // of the 80 % that are not stops
    CHECK(paper_controls(params).fine_probability == 0.0);
}

TEST_CASE("the sampler refuses bounds it cannot honour") {
    PiecewiseLinearVelocityParams params;
    params.max_duration_s = 0.01;
    params.min_duration_s = 0.02;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, DofProjection::planar3, 0.001), doctest::Contains("sampler.max_duration_s"),
                         InvalidInput);
    params = {};
    params.max_linear_speed_mps = -1.0;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, DofProjection::planar3, 0.001), doctest::Contains("-1"), InvalidInput);
    params = {};
    params.slide_probability = 1.5;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, DofProjection::planar3, 0.001),
                         doctest::Contains("sampler.slide_probability"), InvalidInput);
    params = {};
    params.fine_scale = 1.5;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, DofProjection::planar3, 0.001),
                         doctest::Contains("sampler.fine_scale"), InvalidInput);
    params = {};
    params.slide_press_m = 0.0;
    CHECK_THROWS_WITH_AS(PiecewiseLinearVelocity(params, DofProjection::planar3, 0.001),
                         doctest::Contains("sampler.slide_press_m"), InvalidInput);
}

TEST_CASE("a hold keeps the set point still for whole time steps, and refuses a duration it cannot take") {
    const PiecewiseLinearVelocity sampler({}, DofProjection::planar3, 0.002);
    const SetPointRamp hold = sampler.hold(0.8013);
    CHECK(hold.end_twist.isZero(0.0));
    CHECK(hold.duration_s == doctest::Approx(0.802));
    CHECK(sampler.hold(0.0001).duration_s == doctest::Approx(0.002));  // at least one step
    for (const double bad : {0.0, -1.0, std::nan("")})
        CHECK_THROWS_WITH_AS((void)sampler.hold(bad), doctest::Contains("hold.duration_s"), InvalidInput);
    CHECK_THROWS_WITH_AS((void)sampler.hold(1e5), doctest::Contains("steps"), InvalidInput);
}

TEST_CASE("steering draws targets inside the bounds and ramps the set point toward them") {
    PiecewiseLinearVelocityParams params;
    params.max_linear_speed_mps = 0.05;
    SetPointBounds bounds;
    bounds.min_position_m = Vector3(-0.02, -1.0, 0.0);
    bounds.max_position_m = Vector3(0.02, 1.0, 0.04);
    bounds.max_rotation_rad = 0.2;
    const PiecewiseLinearVelocity sampler(params, DofProjection::planar3, 0.001, bounds);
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
    const PiecewiseLinearVelocity unbounded(params, DofProjection::planar3, 0.001);
    CHECK_THROWS_WITH_AS((void)unbounded.sample_target(rng), doctest::Contains("bounds.min_position_m"),
                         InvalidInput);
}

namespace {

// The set point after `run` from `start`, integrated as the dynamics does.
SetPoint after(const SetPoint& start, const std::vector<SetPointRamp>& run, double dt) {
    SetPoint sp = start;
    std::vector<SetPoint> steps;
    for (const SetPointRamp& u : run) {
        ramp_set_points(sp, u, static_cast<std::size_t>(std::lround(u.duration_s / dt)), dt, steps);
        sp = steps.back();
    }
    return sp;
}

}  // namespace

TEST_CASE("a shortcut drops the holds and straightens the run: same end pose and twist, same speed limits") {
    PiecewiseLinearVelocityParams params;
    params.max_linear_speed_mps = 0.05;
    params.max_angular_speed_radps = 0.5;
    const double dt = 0.001;
    const PiecewiseLinearVelocity sampler(params, DofProjection::planar3, dt);
    ParticleBelief belief;
    belief.set_point.twist << 0.01, 0.0, -0.02, 0.0, 0.1, 0.0;
    auto twist = [](double x, double z, double pitch) { return (Twist() << x, 0.0, z, 0.0, pitch, 0.0).finished(); };
    const std::vector<SetPointRamp> run{{twist(0.04, 0.01, 0.3), 0.2},
                                        {twist(-0.03, -0.02, -0.2), 0.3},
                                        {Twist::Zero(), 0.1},
                                        {Twist::Zero(), 0.25},  // a hold: starts and ends at rest
                                        {twist(0.02, -0.01, 0.1), 0.15}};
    const auto shortcut = sampler.shortcut(belief, run);
    REQUIRE(shortcut);
    REQUIRE(shortcut->size() == 4);  // the hold went
    double before = 0.0, now = 0.0;
    for (const auto& u : run) before += u.duration_s;
    for (const auto& u : *shortcut) now += u.duration_s;
    CHECK(now == doctest::Approx(before - 0.25));
    for (std::size_t m = 0; m + 1 < shortcut->size(); ++m) {
        CHECK((*shortcut)[m].end_twist.isApprox((*shortcut)[0].end_twist));
        CHECK((*shortcut)[m].end_twist.head<3>().norm() <= params.max_linear_speed_mps);
    }
    CHECK(shortcut->back().end_twist == run.back().end_twist);
    const SetPoint a = after(belief.set_point, run, dt);
    const SetPoint b = after(belief.set_point, *shortcut, dt);
    // Rotation about one axis: the straightened run ends exactly where the run did.
    CHECK((a.pose.position - b.pose.position).norm() < 1e-12);
    CHECK(a.pose.orientation.angularDistance(b.pose.orientation) < 1e-12);
    CHECK(a.twist == b.twist);
}

TEST_CASE("a shortcut is refused when nothing would change; a run of holds shortcuts to nothing") {
    PiecewiseLinearVelocityParams params;
    const PiecewiseLinearVelocity sampler(params, DofProjection::planar3, 0.001);
    const ParticleBelief at_rest;
    const Twist v = (Twist() << 0.03, 0.0, 0.0, 0.0, 0.0, 0.0).finished();
    // Already straight: ramp up to v, keep v.
    const std::vector<SetPointRamp> straight{{v, 0.2}, {v, 0.3}};
    CHECK_FALSE(sampler.shortcut(at_rest, straight));
    const std::vector<SetPointRamp> waiting{{Twist::Zero(), 0.2}, {Twist::Zero(), 0.3}};
    const auto nothing = sampler.shortcut(at_rest, waiting);
    REQUIRE(nothing);
    CHECK(nothing->empty());
    // Moving at the start, the first ramp to rest is no hold.
    ParticleBelief moving = at_rest;
    moving.set_point.twist = v;
    const auto stop_only = sampler.shortcut(moving, waiting);
    REQUIRE(stop_only);
    REQUIRE(stop_only->size() == 1);
    CHECK(stop_only->front().duration_s == 0.2);
}
