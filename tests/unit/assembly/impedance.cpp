#include "aobest/assembly/impedance.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace aobest;

namespace {
const RigidInertia body{2.0, Vector3(0.01, 0.02, 0.04)};
}

TEST_CASE("damping is aperiodic (critical) for the driven body") {
    const Impedance imp(ImpedanceParams{}, body);
    CHECK(imp.translational_damping() == doctest::Approx(2.0 * std::sqrt(1000.0 * 2.0)));
    CHECK(imp.rotational_damping_body()[1] == doctest::Approx(2.0 * std::sqrt(60.0 * 0.02)));
}

TEST_CASE("h is Eq. 1: stiffness times pose error plus damping times twist error") {
    const Impedance imp(ImpedanceParams{}, body);
    Particle p;
    p.pose = {Vector3(0.01, 0.0, -0.002), rotation_about_y(0.05)};
    p.twist << 0.1, 0, 0, 0, 0.2, 0;
    SetPoint sp;
    const ImpedanceEvaluation e = imp.evaluate(p, Pose{}, sp);
    CHECK(e.sample.wrench[0] == doctest::Approx(1000.0 * 0.01 + imp.translational_damping() * 0.1));
    CHECK(e.sample.wrench[2] == doctest::Approx(1000.0 * -0.002));
    CHECK(e.sample.wrench[4] == doctest::Approx(60.0 * 0.05 + imp.rotational_damping_body()[1] * 0.2));
    // No grasp error: the controlled frame is the body frame, the body gets -h.
    const Wrench w = Impedance::body_wrench(e);
    CHECK((w + e.sample.wrench).norm() < 1e-12);
}

TEST_CASE("the spring acts through the particle's own grasp") {
    const Impedance imp(ImpedanceParams{}, body);
    Particle p;
    const Pose grasp_error{Vector3(0.003, 0.0, 0.0), rotation_about_y(0.02)};
    SetPoint sp;
    // The object at set point ∘ E: the controlled frame sits on the set point.
    p.pose = compose(sp.pose, grasp_error);
    CHECK(imp.evaluate(p, grasp_error, sp).sample.wrench.norm() < 1e-12);
    // The object on the set point itself is displaced by E⁻¹ and gets pulled.
    p.pose = sp.pose;
    const ImpedanceEvaluation e = imp.evaluate(p, grasp_error, sp);
    CHECK(e.sample.wrench.head<3>().norm() > 1.0);
    CHECK(e.lever.norm() == doctest::Approx(0.003));
    // Torque about the body origin includes the lever of the force at F.
    const Wrench w = Impedance::body_wrench(e);
    const Vector3 expected = -e.sample.wrench.tail<3>() + e.lever.cross(Vector3(-e.sample.wrench.head<3>()));
    CHECK((w.tail<3>() - expected).norm() < 1e-12);
}

TEST_CASE("the rotational spring is linear in the angle about one axis") {
    const Impedance imp(ImpedanceParams{}, body);
    Particle p;
    SetPoint sp;
    for (const double angle : {0.01, 0.5, 1.5}) {
        p.pose.orientation = rotation_about_y(angle);
        CHECK(imp.evaluate(p, Pose{}, sp).sample.wrench[4] == doctest::Approx(60.0 * angle));
    }
}

TEST_CASE("the wrench limit checks force and torque norms separately") {
    const WrenchLimits limits;
    Wrench h = Wrench::Zero();
    h.head<3>() = Vector3(20.0, 0.0, 22.0);  // |f| = 29.7 N
    CHECK_FALSE(limits.exceeded(h));
    h[1] = 5.0;  // |f| = 30.1 N
    CHECK(limits.exceeded(h));
    h.head<3>().setZero();
    h.tail<3>() = Vector3(0.0, 3.01, 0.0);
    CHECK(limits.exceeded(h));
}
