// Bad input is refused with an error naming the field and the value.
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace aobest;
using namespace aobest::test;

namespace {

const double not_a_number = std::numeric_limits<double>::quiet_NaN();

// Checks that `f` throws InvalidInput whose message names `field` and `value`.
template <class F>
void refused(F&& f, const char* field, const char* value) {
    try {
        f();
        FAIL("no error for " << field);
    } catch (const InvalidInput& e) {
        const std::string what = e.what();
        CHECK_MESSAGE(what.find(field) != std::string::npos, what);
        CHECK_MESSAGE(what.find(value) != std::string::npos, what);
    }
}

}  // namespace

TEST_CASE("negative sigma") {
    auto toy = analytic::toy_peg();
    toy.task.noise.translation_sigma_m = -0.001;
    refused([&] { (void)toy.task.start_belief(10, 1); }, "noise.translation_sigma_m", "-0.001");
}

TEST_CASE("zero particles") {
    const auto toy = analytic::toy_peg();
    refused([&] { (void)toy.task.start_belief(0, 1); }, "particles", "0");
}

TEST_CASE("gamma outside the left-open unit interval") {
    for (const double gamma : {0.0, 1.5, -0.2}) {
        GoalBallParams params;
        params.fraction = gamma;
        refused([&] { ParticleGoalBall{params}; }, "goal.fraction", detail::describe(gamma).c_str());
    }
}

TEST_CASE("goal bias of 1 or more, negative or NaN, and no guide nodes") {
    for (const double bias : {1.0, -0.1, not_a_number}) {
        BestParams params;
        params.goal_bias = bias;
        refused([&] { params.validate(); }, "planner.goal_bias", detail::describe(bias).c_str());
    }
    BestParams params;
    params.guide_nodes = 0;
    refused([&] { params.validate(); }, "planner.guide_nodes", "0");
}

TEST_CASE("a goal hold negative, NaN, or as long as T_max") {
    for (const double hold : {-0.1, not_a_number, 30.0, 45.0}) {
        BestParams params;
        params.goal_hold_s = hold;
        refused([&] { params.validate(); }, "planner.goal_hold_s", detail::describe(hold).c_str());
    }
}

TEST_CASE("NaN in a pose") {
    Pose start;
    start.position.z() = not_a_number;
    Rng rng(1);
    refused([&] { (void)sample_start_belief(start, GraspNoise{}, DofProjection::planar3, 3, rng); },
            "start.position[2]", "nan");
    GoalBallParams params;
    params.goal.orientation.coeffs()[0] = not_a_number;
    refused([&] { ParticleGoalBall{params}; }, "goal.pose.orientation[0]", "nan");
}

TEST_CASE("NaN in a gain") {
    AssemblyParams params;
    params.impedance.rotational_stiffness_Nm_per_rad = not_a_number;
    refused([&] { AnalyticDynamics(analytic::PlanarBoxEngine(peg_scene()), params); },
            "impedance.rotational_stiffness_Nm_per_rad", "nan");
    params = {};
    params.impedance.translational_stiffness_N_per_m = -5.0;
    refused([&] { AnalyticDynamics(analytic::PlanarBoxEngine(peg_scene()), params); },
            "impedance.translational_stiffness_N_per_m", "-5");
}

TEST_CASE("empty geometry") {
    analytic::PlanarBoxScene scene = peg_scene();
    scene.obstacles.clear();
    refused([&] { analytic::PlanarBoxEngine{scene}; }, "scene.obstacles", "[]");
    scene = peg_scene();
    scene.obstacles[0].half_extents.y() = 0.0;
    refused([&] { analytic::PlanarBoxEngine{scene}; }, "scene.obstacles[0].half_extents[1]", "0");
}

TEST_CASE("start in collision") {
    auto toy = analytic::toy_peg();
    toy.task.start.position = Vector3(0.02, 0.0, 0.02);  // peg bottom 5 mm inside the top face
    const auto dyn = make_planning_dynamics(analytic::PlanarBoxEngine(toy.scene), toy.task);
    const ParticleBelief start = toy.task.start_belief(1, 1, true);
    refused([&] { (void)make_best(dyn, toy.task, start, 1); }, "start.particles[0]", "collision");
}

TEST_CASE("zero time budget") {
    refused([] { (void)Termination(0.0); }, "time_budget_s", "0");
    refused([] { (void)Termination(not_a_number); }, "time_budget_s", "nan");
    refused([] { (void)Termination::after_iterations(0); }, "max_iterations", "0");
}

TEST_CASE("more threads than a pool may have, in the planner, the dynamics and the pool itself") {
    BestParams params;
    params.threads = 100000;
    refused([&] { params.validate(); }, "planner.threads", "100000");
    AssemblyParams assembly;
    assembly.threads = 100000;
    refused([&] { assembly.validate(); }, "threads", "100000");
    refused([] { ThreadPool pool(max_threads + 1); }, "threads", "257");
}
