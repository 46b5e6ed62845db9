#pragma once
// The conformance suite every physics backend passes (doctest template
// tests). A backend's test file defines a fixture type with
//   using engine_type = ...;                         // a ContactEngine
//   static engine_type engine(double floor_top_m);   // a 10 x 10 x 50 mm,
//       0.1 kg peg (its axis along z, driven-body inertia of
//       `driven_body(solid_box(...), ApparentInertia{})`) over one wide floor
//       whose top face is at z = floor_top_m
//   static constexpr bool spin_locked_about_object_axis = ...;  // 5 DoF: the
//       locked spin is about the object's axis (true) or world z (false)
// and its engine reports the axes it leaves free, `engine.dof()` (the
// locked-DoF checks need it; the planners do not, so ContactEngine does not
// ask for it)
// and applies the suite with TEST_CASE_TEMPLATE_APPLY(aobest_conformance, ...).

#include "aobest/aobest.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace aobest::conformance {

inline constexpr double peg_half_length = 0.025;

template <class Fixture>
using DynamicsOf = AssemblyDynamics<typename Fixture::engine_type>;

template <class Fixture>
DynamicsOf<Fixture> dynamics(double floor_top_m, std::size_t threads = 1) {
    AssemblyParams params;
    params.threads = threads;
    return {Fixture::engine(floor_top_m), params};
}

inline ParticleBelief one_particle(const Pose& object, const SetPoint& set_point) {
    ParticleBelief b;
    b.set_point = set_point;
    Particle p;
    p.pose = object;
    b.particles.push_back(p);
    return b;
}

/// Critically damped step response: e(t) = e0 (1 + ω t) exp(-ω t).
inline double critical_response(double e0, double omega, double t) {
    return e0 * (1.0 + omega * t) * std::exp(-omega * t);
}

}  // namespace aobest::conformance

TEST_CASE_TEMPLATE_DEFINE("backend conformance", Fixture, aobest_conformance) {
    using namespace aobest;
    using namespace aobest::conformance;
    const double dt_knot = 0.01;

    SUBCASE("propagate overwrites every field of a child that held another belief") {
        // B-EST reuses its children: a stale particle count, traits, time or
        // set point must not survive into the next one.
        const auto dyn = dynamics<Fixture>(-peg_half_length - 0.002);
        const ParticleBelief from = one_particle({Vector3(0.0, 0.0, 0.0), rotation_about_y(0.0)}, SetPoint{});
        ParticleBelief stale;
        for (int k = 0; k < 3; ++k) {
            Particle p;
            p.pose.position = Vector3(0.1 * k, -0.2, 0.3);
            p.twist = Twist::Constant(1.0 + k);
            p.alive = k != 1;
            stale.particles.push_back(p);
        }
        stale.traits = std::make_shared<const std::vector<ParticleTraits>>(
            3, ParticleTraits{{Vector3(0.001, 0.0, 0.0), rotation_about_y(0.01)}, {}});
        stale.set_point.pose.position = Vector3(1.0, 2.0, 3.0);
        stale.set_point.twist = Twist::Constant(0.5);
        stale.time_s = 7.0;
        Twist down = Twist::Zero();
        down[2] = -0.1;
        auto ws = dyn.make_workspace();
        ParticleBelief fresh;
        const SegmentOutcome a = dyn.propagate(from, SetPointRamp{down, 0.05}, fresh, ws);
        const SegmentOutcome b = dyn.propagate(from, SetPointRamp{down, 0.05}, stale, ws);
        CHECK(bitwise_equal(fresh, stale));
        CHECK(a.cost == b.cost);
        CHECK(a.removed == b.removed);
    }

    SUBCASE("free-space spring-damper response matches the closed form") {
        const auto dyn = dynamics<Fixture>(-1.0);
        const RigidInertia inertia = dyn.engine().body_inertia();
        const double wt = std::sqrt(1000.0 / inertia.mass_kg);
        const double wr = std::sqrt(60.0 / inertia.principal_inertia_kgm2[1]);
        const double e0 = 0.005, a0 = 0.02;
        ParticleBelief b = one_particle({Vector3(e0, 0.0, 0.0), rotation_about_y(a0)}, SetPoint{});
        auto ws = dyn.make_workspace();
        ParticleBelief next;
        double worst_translation = 0.0, worst_rotation = 0.0;
        for (int k = 1; k <= 60; ++k) {
            dyn.propagate(b, SetPointRamp{Twist::Zero(), dt_knot}, next, ws);
            std::swap(b, next);
            const double t = k * dt_knot;
            worst_translation = std::max(
                worst_translation, std::abs(b.particles[0].pose.position.x() - critical_response(e0, wt, t)));
            worst_rotation = std::max(worst_rotation, std::abs(rotation_log(b.particles[0].pose.orientation).y() -
                                                                critical_response(a0, wr, t)));
        }
        MESSAGE("largest deviation from the closed form: translation ", worst_translation / e0 * 100,
                " % of the step, rotation ", worst_rotation / a0 * 100, " %");
        CHECK(worst_translation < 0.01 * e0);
        CHECK(worst_rotation < 0.03 * a0);
    }

    SUBCASE("a restored state gives the same bits whatever ran before") {
        const auto dyn = dynamics<Fixture>(-0.03);
        Rng rng(3);
        const ParticleBelief start =
            sample_start_belief(Pose{}, GraspNoise{}, dyn.engine().dof(), 5, rng);
        Twist down = Twist::Zero();
        down[2] = -0.06;
        down[0] = 0.01;
        const SetPointRamp u{down, 0.25};
        auto ws = dyn.make_workspace();
        ParticleBelief first, other, again;
        dyn.propagate(start, u, first, ws);
        dyn.propagate(first, u, other, ws);  // unrelated history in between
        dyn.propagate(start, u, again, ws);
        CHECK(bitwise_equal(first, again));
        auto fresh = dyn.make_workspace();
        dyn.propagate(start, u, again, fresh);
        CHECK(bitwise_equal(first, again));
        // And with two threads.
        const auto dyn2 = dynamics<Fixture>(-0.03, 2);
        auto ws2 = dyn2.make_workspace();
        dyn2.propagate(start, u, again, ws2);
        CHECK(bitwise_equal(first, again));
    }

    SUBCASE("contact keeps the object out of the environment") {
        const double floor = -0.03;  // the peg's bottom hangs 5 mm above it
        const auto dyn = dynamics<Fixture>(floor);
        SetPoint sp;
        sp.pose.position.z() = -0.02;  // 15 mm below contact: ~15 N onto the floor
        ParticleBelief b = one_particle(Pose{}, sp);
        auto ws = dyn.make_workspace();
        ParticleBelief next;
        auto world = dyn.engine().make_world(1);
        world.set_enabled(0, true);
        double deepest = 0.0;
        for (int k = 0; k < 50; ++k) {
            dyn.propagate(b, SetPointRamp{Twist::Zero(), dt_knot}, next, ws);
            std::swap(b, next);
            REQUIRE(b.particles[0].alive);
            world.reset_body(0, b.particles[0].pose, b.particles[0].twist);
            deepest = std::max(deepest, world.penetration_depth(0));
        }
        MESSAGE("deepest overlap with the floor: ", deepest * 1e3, " mm");
        CHECK(deepest < 2e-4);
        CHECK(std::abs(b.particles[0].pose.position.z() - (floor + peg_half_length)) < 2e-4);
        // At rest as the goal test counts rest (Bullet's contact solver keeps
        // a rocking of ~0.02 rad/s, sub-micrometre at the corners).
        MESSAGE("twist at rest on the floor: ", b.particles[0].twist.transpose());
        const GoalBallParams rest;
        CHECK(b.particles[0].twist.head<3>().norm() < rest.rest_speed_mps);
        CHECK(b.particles[0].twist.tail<3>().norm() < rest.rest_angular_speed_radps);
    }

    SUBCASE("the wrench limit removes a particle pressed too hard") {
        const double floor = -0.03;
        const auto dyn = dynamics<Fixture>(floor);
        SetPoint sp;
        sp.pose.position.z() = -0.045;  // 40 mm below contact: ~40 N > 30 N
        const ParticleBelief b = one_particle(Pose{}, sp);
        auto ws = dyn.make_workspace();
        ParticleBelief next;
        const SegmentOutcome o = dyn.propagate(b, SetPointRamp{Twist::Zero(), 0.5}, next, ws);
        CHECK(o.removed == 1);
        CHECK(next.alive_count() == 0);
        // 20 mm below contact (~20 N at rest) is within the limit.
        ParticleBelief gentle = b;
        gentle.set_point.pose.position.z() = -0.025;
        CHECK(dyn.propagate(gentle, SetPointRamp{Twist::Zero(), 0.5}, next, ws).removed == 0);
    }

    if constexpr (MaterialEngine<typename Fixture::engine_type>) {
        SUBCASE("each body takes its particle's own friction and contact softness") {
            // Three parts hang 10 mm above the floor; the set point sinks
            // 20 mm (about 10 N of press), slides 20 mm along x and holds.
            const auto dyn = dynamics<Fixture>(-(peg_half_length + 0.01));
            ContactMaterial slippery, sticky, soft;
            slippery.friction = 0.1;
            sticky.friction = 0.9;
            soft.stiffness_N_per_m = 1e4;
            soft.damping_Ns_per_m = 150.0;
            ParticleBelief b = one_particle(Pose{}, SetPoint{});
            b.particles.assign(4, b.particles[0]);
            b.traits = std::make_shared<const std::vector<ParticleTraits>>(std::vector<ParticleTraits>{
                {Pose{}, slippery}, {Pose{}, {}}, {Pose{}, sticky}, {Pose{}, soft}});
            Twist down = Twist::Zero();
            down[2] = -0.1;
            Twist along = Twist::Zero();
            along[0] = 0.1;
            auto ws = dyn.make_workspace();
            ParticleBelief next;
            double pressed_z[4] = {};
            int segment = 0;
            for (const SetPointRamp& u : {SetPointRamp{down, 0.2}, SetPointRamp{Twist::Zero(), 0.2},
                                          SetPointRamp{Twist::Zero(), 0.3}, SetPointRamp{along, 0.2},
                                          SetPointRamp{Twist::Zero(), 0.2}, SetPointRamp{Twist::Zero(), 0.3}}) {
                dyn.propagate(b, u, next, ws);
                std::swap(b, next);
                if (++segment == 3)
                    for (int i = 0; i < 4; ++i) pressed_z[i] = b.particles[static_cast<std::size_t>(i)].pose.position.z();
            }
            for (const auto& p : b.particles) REQUIRE(p.alive);
            // The spring drags each part until it pulls μ N: lags of about 1, 3 and 9 mm.
            CHECK(b.particles[0].pose.position.x() > b.particles[1].pose.position.x() + 1e-3);
            CHECK(b.particles[1].pose.position.x() > b.particles[2].pose.position.x() + 3e-3);
            // Pressed with the same force (10 N), the soft contact yields at
            // least ten times the rigid one's 10 µm (the analytic engine's
            // penalty spring: F / k = 1 mm; Bullet's ERP and CFM: 0.24 mm).
            CHECK(pressed_z[1] - pressed_z[3] > 1e-4);
        }
    }

    if constexpr (ContactReportingEngine<typename Fixture::engine_type>) {
        SUBCASE("a pressed peg reports its contact with the floor, up, at the pressing force; one apart, none") {
            constexpr double press_N = 10.0;
            const auto engine = Fixture::engine(0.0);
            auto world = engine.make_world(2);
            auto unasked = engine.make_world(2);  // the same run, never asked for contacts
            const Pose resting{Vector3(0.0, 0.0, peg_half_length), Eigen::Quaterniond::Identity()};
            const Pose apart{Vector3(0.0, 0.0, peg_half_length + 0.02), Eigen::Quaterniond::Identity()};
            Wrench press = Wrench::Zero();
            press[2] = -press_N;
            std::vector<ContactPoint> points;
            for (auto* w : {&world, &unasked}) {
                w->set_enabled(0, true);
                w->set_enabled(1, true);
                w->reset_body(0, resting, Twist::Zero());
                w->reset_body(1, apart, Twist::Zero());
            }
            for (int k = 0; k < 400; ++k) {  // 0.4 s: the press settles
                for (auto* w : {&world, &unasked}) {
                    w->apply_wrench(0, press);
                    w->step();
                }
                world.contacts(0, points);
                world.contacts(1, points);
            }
            CHECK(world.body_pose(0).position == unasked.body_pose(0).position);
            CHECK(world.body_pose(0).orientation.coeffs() == unasked.body_pose(0).orientation.coeffs());
            CHECK(world.body_twist(0) == unasked.body_twist(0));

            world.contacts(0, points);
            REQUIRE(!points.empty());
            double total_N = 0.0;
            for (const ContactPoint& c : points) {
                CHECK(c.normal.dot(Vector3::UnitZ()) > 0.99);
                CHECK(std::abs(c.position_m.z()) < 1e-3);  // on the floor's top face
                CHECK(std::abs(c.position_m.x()) < 0.006);  // under the 10 x 10 mm peg
                CHECK(std::abs(c.position_m.y()) < 0.006);
                CHECK(c.normal_force_N >= 0.0);
                CHECK(c.depth_m >= 0.0);
                total_N += c.normal_force_N;
            }
            MESSAGE(points.size(), " contact points carrying ", total_N, " N against a press of ", press_N, " N");
            CHECK(total_N == doctest::Approx(press_N).epsilon(0.05));
            world.contacts(1, points);
            CHECK(points.empty());
            world.set_enabled(0, false);
            world.contacts(0, points);
            CHECK(points.empty());
        }

        SUBCASE("tracing contacts changes no bit of a segment and keeps them at the steps asked for") {
            const auto dyn = dynamics<Fixture>(0.0);
            // The set point 10 mm into the floor: the impedance presses the peg on it.
            SetPoint below;
            below.pose.position.z() = peg_half_length - 0.01;
            const ParticleBelief from =
                one_particle({Vector3(0.0, 0.0, peg_half_length), Eigen::Quaterniond::Identity()}, below);
            const SetPointRamp hold{Twist::Zero(), 0.1};
            auto plain = dyn.make_workspace();
            auto traced = dyn.make_workspace();
            traced.trace_contacts_at({0, 50, 100});
            ParticleBelief a, b;
            const SegmentOutcome oa = dyn.propagate(from, hold, a, plain);
            const SegmentOutcome ob = dyn.propagate(from, hold, b, traced);
            CHECK(bitwise_equal(a, b));
            CHECK(oa.cost == ob.cost);
            REQUIRE(a.particles[0].alive);
            CHECK(!traced.traced_contacts(0, 1).empty());
            CHECK(!traced.traced_contacts(0, 2).empty());
            for (const ContactPoint& c : traced.traced_contacts(0, 2)) CHECK(c.normal.dot(Vector3::UnitZ()) > 0.99);
            CHECK_THROWS_WITH_AS(traced.trace_contacts_at({0, 50, 50}),
                                 "aobest: contact_steps[2]: value 50 must be greater than the step before it, 50",
                                 InvalidInput);
        }
    }

    SUBCASE("locked DoFs stay exactly where they started") {
        const auto dyn = dynamics<Fixture>(-1.0);
        SetPoint sp;
        sp.pose = {Vector3(0.003, 0.004, -0.002), rotation_exp(Vector3(0.01, 0.01, 0.01))};
        const Pose start{Vector3(0.0, 0.001, 0.0), Eigen::Quaterniond::Identity()};
        ParticleBelief b = one_particle(start, sp);
        auto ws = dyn.make_workspace();
        ParticleBelief next;
        dyn.propagate(b, SetPointRamp{Twist::Zero(), 0.2}, next, ws);
        REQUIRE(next.particles[0].alive);
        const AxisMask free = free_axes(dyn.engine().dof());
        const Particle& p = next.particles[0];
        const Vector3 r = rotation_log(p.pose.orientation);
        const int free_rotations = int(free[3]) + int(free[4]) + int(free[5]);
        for (int a = 0; a < 3; ++a) {
            if (free[a]) CHECK(p.pose.position[a] != start.position[a]);
            if (!free[a]) CHECK(p.pose.position[a] == start.position[a]);
            if (!free[a + 3]) {
                if constexpr (Fixture::spin_locked_about_object_axis) {
                    // FreeLine-like: no spin about the object's own axis,
                    // which agrees with a locked world axis to first order
                    // in the tilt.
                    const Vector3 own = p.pose.orientation.conjugate() * p.twist.tail<3>();
                    CHECK(std::abs(own[a]) < 1e-12);
                } else {
                    CHECK(p.twist[a + 3] == 0.0);
                }
            }
            // About one free axis rotations commute: the locked components of
            // the rotation vector stay zero too.
            if (!free[a + 3] && free_rotations == 1) CHECK(r[a] == 0.0);
        }
    }
}
