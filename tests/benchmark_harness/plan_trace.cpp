// The replay a plan's page shows (examples/benchmark_harness/plan_trace.hpp) is the
// planner's and the evaluation's own: the planning particles end where
// replay() puts them (which also shows that keeping their contact points
// changes none of the motion: replay() keeps none), and each fresh grasp
// ends as evaluate_plan says; the page's data carries their contact points.
#include "html_view.hpp"
#include "plan_trace.hpp"

#include "plan_file.hpp"

#include <aobest/backends/analytic/from_scene_file.hpp>
#ifdef AOBEST_BENCH_WITH_BULLET
#include <aobest/backends/bullet/from_scene_file.hpp>
#endif

#include <aobest/backends/analytic/toy_peg.hpp>

#include <doctest/doctest.h>

using namespace aobest;
using namespace aobest::bench;

namespace {

// Down onto the toy's hole block and a rest: some grasps pass the wrench limit on its top face.
std::vector<SetPointRamp> press_down() {
    Twist down = Twist::Zero();
    down[2] = -0.04;
    return {{down, 0.6}, {down, 0.6}, {Twist::Zero(), 0.4}, {Twist::Zero(), 0.3}};
}

}  // namespace

TEST_CASE("the planning cloud is traced as replay() propagates it, sampled at the rate, the end included") {
    const analytic::ToyPeg toy = analytic::toy_peg();
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const auto controls = press_down();
    const ParticleBelief start = toy.task.start_belief(6, /*seed=*/3);
    auto workspace = dynamics.make_workspace();
    const auto knots = replay(dynamics, start, controls, workspace).beliefs;
    const CloudTrace trace = trace_cloud(dynamics, start, controls, 200.0, /*as_executed=*/false);
    REQUIRE(trace.poses.size() == 381);  // 1.9 s at 200 Hz, both ends included
    CHECK(trace.times_s.back() == doctest::Approx(1.9));
    for (std::size_t i = 0; i < start.particle_count(); ++i) {
        CHECK(trace.poses.front()[i].position == start.particles[i].pose.position);
        CHECK(trace.poses.back()[i].position == knots.back().particles[i].pose.position);
        CHECK(trace.end.particles[i].alive == knots.back().particles[i].alive);
        CHECK(trace.removed_at[i].has_value() == !knots.back().particles[i].alive);
    }
    CHECK(trace.spring_work_J.front() == 0.0);
    CHECK(trace.spring_work_J.back() > 0.0);
}

TEST_CASE("fresh grasps end, under both readings, as evaluate_plan says") {
    const analytic::ToyPeg toy = analytic::toy_peg();
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const auto controls = press_down();
    constexpr std::size_t grasps = 30;
    auto workspace = dynamics.make_workspace();
    const EvaluationResult evaluation = evaluate_plan(dynamics, controls, toy.task.start_distribution(),
                                                      ParticleGoalBall(toy.task.goal), grasps, 11, workspace);
    const FreshTrace fresh = trace_fresh_grasps(dynamics, toy.task, controls, grasps, 11, 200.0);
    REQUIRE(fresh.strict.size() == grasps);
    std::size_t over_limit = 0;
    for (std::size_t i = 0; i < grasps; ++i) {
        const RolloutRecord& r = evaluation.records[i];
        CHECK((fresh.strict[i] == GraspOutcome::over_limit) == r.over_limit_segment.has_value());
        CHECK((fresh.strict[i] == GraspOutcome::success) == (r.assembled && !r.over_limit_segment));
        CHECK((fresh.as_executed[i] == GraspOutcome::success) == r.assembled);
        over_limit += r.over_limit_segment ? 1U : 0U;
    }
    CHECK(over_limit > 0);           // the press shows the strict reading,
    CHECK(over_limit < grasps);      // and not only it
}

TEST_CASE("a plan that leaves the bounds is traced up to that segment, and its fresh grasps fail there") {
    analytic::ToyPeg toy = analytic::toy_peg();
    // The press takes the set point from 40 mm to 28 mm, then to 4 mm: below
    // this floor of the bounds in its second segment.
    toy.task.assembly.bounds.min_position_m.z() = 0.02;
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const auto controls = press_down();
    constexpr std::size_t grasps = 10;
    auto workspace = dynamics.make_workspace();
    const EvaluationResult evaluation = evaluate_plan(dynamics, controls, toy.task.start_distribution(),
                                                      ParticleGoalBall(toy.task.goal), grasps, 11, workspace);
    const FreshTrace fresh = trace_fresh_grasps(dynamics, toy.task, controls, grasps, 11, 200.0);
    CHECK(fresh.cloud.left_bounds_segment == std::optional<std::size_t>(1));
    // The first segment's 0.6 s at 200 Hz, and its end, where the second starts and stops.
    REQUIRE(fresh.cloud.poses.size() == 121);
    CHECK(fresh.cloud.times_s.back() == doctest::Approx(0.6));
    for (std::size_t i = 0; i < grasps; ++i)
        CHECK(fresh.cloud.poses.back()[i].position == fresh.cloud.end.particles[i].pose.position);
    REQUIRE(fresh.strict.size() == grasps);
    for (std::size_t i = 0; i < grasps; ++i) {
        CHECK(fresh.strict[i] == GraspOutcome::out_of_bounds);
        CHECK(fresh.as_executed[i] == GraspOutcome::out_of_bounds);
        CHECK(evaluation.records[i].out_of_bounds_segment == fresh.cloud.left_bounds_segment);
    }
}

TEST_CASE("the page's data carries the particles' contact points where they touch, a few per particle, none apart") {
    const SceneFile file = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/toy-peg.json");
    const auto dynamics = make_dynamics(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task);
    const auto controls = press_down();
    PlanReplay replay;
    replay.set_points = resample_set_points(SetPoint{file.task.start, Twist::Zero()}, controls, dynamics.time_step(), 200.0);
    const ParticleBelief start = file.task.start_belief(6, /*seed=*/3);
    replay.planning = trace_cloud(dynamics, start, controls, 200.0, /*as_executed=*/false);
    REQUIRE(replay.planning.contacts.size() == replay.planning.poses.size());
    // At the start the grasps hang above the hole block: nothing touches.
    for (const auto& points : replay.planning.contacts.front()) CHECK(points.empty());

    const Json data = page_data(file, replay, {}, 200.0, "--html");
    const Json& samples = data["planning"]["contacts"];
    REQUIRE(samples.size() == replay.planning.poses.size());
    std::size_t touching_samples = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const Json& flat = samples[k];
        REQUIRE(flat.size() % 8 == 0);
        std::vector<std::size_t> per_particle(start.particle_count(), 0);
        for (std::size_t at = 0; at < flat.size(); at += 8) {
            const auto i = flat[at].get<std::size_t>();
            REQUIRE(i < start.particle_count());
            ++per_particle[i];
            const double force_N = flat[at + 7].get<double>() * page_force_unit_N;
            const Vector3 normal(flat[at + 4].get<double>(), flat[at + 5].get<double>(), flat[at + 6].get<double>());
            CHECK(force_N >= 0.0);
            CHECK(normal.norm() * page_normal_unit == doctest::Approx(1.0).epsilon(0.01));
            CHECK(normal.y() == 0.0);  // the toy is planar, in x-z
            // Where the particle is: within its reach of its centre.
            const Pose& pose = replay.planning.poses[k][i];
            const Vector3 position(flat[at + 1].get<double>(), flat[at + 2].get<double>(), flat[at + 3].get<double>());
            CHECK((position * page_position_unit_m - pose.position).norm() < 0.05);
        }
        for (const std::size_t count : per_particle) CHECK(count <= page_contacts_per_particle);
        touching_samples += flat.empty() ? 0U : 1U;
    }
    MESSAGE(touching_samples, " of ", samples.size(), " samples with contact points");
    CHECK(touching_samples > samples.size() / 4);  // the press holds them on the block
}

#ifdef AOBEST_BENCH_WITH_BULLET
TEST_CASE("Bullet's contact points hold across a knot, where the next segment restarts from a reset") {
    // Bullet reports the contacts its last step solved, and a segment starts
    // by resetting its bodies: a knot must show the contacts of the segment
    // that ends there, not the none of a fresh reset. At 1000 Hz every step,
    // knots included, is a sample of the stored Peg-3D plan.
    const SceneFile file = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json");
    const PlanFile plan = read_plan_file(std::string(AOBEST_SCENE_DIR) + "/../../tests/viewer/peg-3d-plan.json");
    auto problem = make_problem(bullet::BulletEngine(bullet::scene_from(file)),
                                bullet::BulletEngine(bullet::scene_from(file.planning_scene())), file.task);
    const ParticleBelief start = file.task.start_belief(10, /*seed=*/1);
    const CloudTrace trace = trace_cloud(problem.planning, start, plan.controls, 1000.0, /*as_executed=*/false);
    std::size_t knots_touching = 0;
    std::size_t step = 0;
    for (std::size_t s = 0; s + 1 < plan.controls.size(); ++s) {
        step += problem.planning.steps_of(plan.controls[s].duration_s);
        const double knot_s = static_cast<double>(step) * problem.planning.time_step();
        const auto k = static_cast<std::size_t>(std::llround(knot_s * 1000.0));
        REQUIRE(k + 1 < trace.contacts.size());
        for (std::size_t i = 0; i < start.particle_count(); ++i) {
            const bool before = !trace.contacts[k - 1][i].empty();
            const bool after = !trace.contacts[k + 1][i].empty();
            if (before && after) {
                CHECK(!trace.contacts[k][i].empty());
                ++knots_touching;
            }
        }
    }
    MESSAGE(knots_touching, " knots of a particle touching on both sides");
    CHECK(knots_touching > 0);
}
#endif
