#include "aobest/assembly/assembly_task.hpp"
#include "aobest/assembly/particle_goal_ball.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace aobest;

namespace {

ParticleBelief cloud(int inside, int outside) {
    ParticleBelief b;
    Particle p;
    for (int i = 0; i < inside; ++i) {
        p.pose.position = Vector3(0.0001 * i, 0.0, 0.0);
        b.particles.push_back(p);
    }
    for (int i = 0; i < outside; ++i) {
        p.pose.position = Vector3(0.0, 0.0, 0.01);
        b.particles.push_back(p);
    }
    return b;
}

}  // namespace

TEST_CASE("the goal needs at least a gamma fraction of all N particles in the ball") {
    GoalBallParams params;
    params.radius_m = 0.001;
    params.fraction = 0.8;
    const ParticleGoalBall goal(params);
    CHECK(goal.contains(cloud(8, 2)));
    CHECK_FALSE(goal.contains(cloud(7, 3)));
    ParticleBelief b = cloud(8, 2);
    b.particles[0].alive = false;  // removed particles count as outside
    CHECK_FALSE(goal.contains(b));
    CHECK(goal.required(10) == 8);
    CHECK(goal.required(3) == 3);  // ceil(2.4)
}

TEST_CASE("the goal needs rest: a moving set point or a moving particle does not count") {
    const ParticleGoalBall goal(GoalBallParams{});
    ParticleBelief b = cloud(3, 0);
    CHECK(goal.contains(b));
    b.set_point.twist[0] = 0.01;
    CHECK_FALSE(goal.contains(b));
    b.set_point.twist.setZero();
    b.particles[1].twist[5] = 0.2;
    CHECK_FALSE(goal.contains(b));
}

TEST_CASE("rotation counts through the rotation length") {
    GoalBallParams params;
    params.radius_m = 0.001;
    params.rotation_length_m = 0.02;
    const ParticleGoalBall goal(params);
    Particle p;
    p.pose.orientation = rotation_about_y(0.04);  // 0.8 mm
    CHECK(goal.reached(p));
    p.pose.orientation = rotation_about_y(0.06);  // 1.2 mm
    CHECK_FALSE(goal.reached(p));
}

TEST_CASE("the goal distance is the distance within which the required share of the particles lies") {
    GoalBallParams params;
    params.fraction = 0.5;
    const ParticleGoalBall goal(params);
    ParticleBelief b;
    Particle p;
    for (const double z : {0.004, 0.001, 0.003, 0.002}) {
        p.pose.position = Vector3(0.0, 0.0, z);
        b.particles.push_back(p);
    }
    CHECK(goal.distance(b) == doctest::Approx(0.002));  // 2 of 4 within 2 mm
    b.particles[1].alive = false;                       // removed: infinitely far
    CHECK(goal.distance(b) == doctest::Approx(0.003));
    b.particles[3].alive = false;
    b.particles[2].alive = false;
    CHECK(std::isinf(goal.distance(b)));
}

TEST_CASE("the steering target lies past the goal: pressed along the way there and turned on past its orientation") {
    AssemblyTask task;
    task.start = Pose{Vector3(0.012, 0.0, 0.055), rotation_about_y(0.1)};
    task.goal.goal = Pose{Vector3(0.0, 0.0, 0.04), rotation_about_y(0.0)};
    task.goal.steer_press_m = 0.004;
    task.goal.steer_press_rad = 0.03;
    const GoalBallParams planning = task.planning_goal();
    CHECK(planning.approach_rotation.isApprox(Vector3(0.0, -1.0, 0.0)));
    const Vector6 target = ParticleGoalBall(planning).target();
    const Vector3 way = (task.goal.goal.position - task.start.position).normalized();
    CHECK(target.head<3>().isApprox(task.goal.goal.position + 0.004 * way));
    // The start turns by -0.1 about y to the goal; the target 0.03 further.
    CHECK(target.tail<3>().isApprox(Vector3(0.0, -0.03, 0.0)));
    // No press in rotation (the default): the goal's own orientation.
    task.goal.steer_press_rad = 0.0;
    CHECK(ParticleGoalBall(task.planning_goal()).target().tail<3>().isZero(1e-15));
}
