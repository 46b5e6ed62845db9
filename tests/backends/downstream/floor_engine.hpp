#pragma once
// A downstream engine: a ContactEngine written outside the library, as a user
// would write one (docs/extending.md), to show that the tools take a new
// engine with no change to aobest's headers or the harness. It is small on
// purpose: one box part over a flat floor, in the x-z plane (x, z and the
// rotation about y free), with a penalty spring-damper and regularised
// Coulomb friction at each corner below the floor, integrated in substeps.
// It passes the conformance suite (conformance.cpp).

#include <aobest/assembly/contact_engine.hpp>
#include <aobest/errors.hpp>
#include <aobest/geometry/dof.hpp>
#include <aobest/geometry/pose.hpp>
#include <aobest/geometry/rigid_inertia.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace downstream {

struct FloorContact {
    double stiffness_N_per_m = 1e5;  ///< per corner
    double damping_Ns_per_m = 300.0;  ///< per corner: near critical for a part of 1 kg, so an impact does not bounce
    double friction = 0.3;           ///< Coulomb μ
};

struct FloorScene {
    double half_width_m = 0.005;    ///< the part's half extent along x
    double half_height_m = 0.025;   ///< and along z
    double floor_top_m = 0.0;       ///< the floor's top face, z
    aobest::RigidInertia inertia;   ///< driven body: part plus robot's apparent inertia
    double time_step_s = 1e-3;
    FloorContact contact;

    void validate() const {
        aobest::require_positive("scene.half_width_m", half_width_m);
        aobest::require_positive("scene.half_height_m", half_height_m);
        inertia.validate("scene.inertia");
        aobest::require_positive("scene.time_step_s", time_step_s);
        aobest::require_positive("scene.contact.stiffness_N_per_m", contact.stiffness_N_per_m);
        aobest::require_non_negative("scene.contact.damping_Ns_per_m", contact.damping_Ns_per_m);
        aobest::require_non_negative("scene.contact.friction", contact.friction);
    }
};

class FloorWorld {
public:
    FloorWorld(std::shared_ptr<const FloorScene> scene, std::size_t bodies) : scene_(std::move(scene)), bodies_(bodies) {}

    void reset_body(std::size_t k, const aobest::Pose& pose, const aobest::Twist& twist) {
        Body& b = bodies_[k];
        b.x = pose.position.x();
        b.y = pose.position.y();
        b.z = pose.position.z();
        b.theta = aobest::rotation_log(pose.orientation).y();
        b.vx = twist[0];
        b.vz = twist[2];
        b.omega = twist[4];
        b.fx = b.fz = b.torque = 0.0;
    }

    [[nodiscard]] aobest::Pose body_pose(std::size_t k) const {
        const Body& b = bodies_[k];
        return {aobest::Vector3(b.x, b.y, b.z), aobest::rotation_about_y(b.theta)};
    }

    [[nodiscard]] aobest::Twist body_twist(std::size_t k) const {
        const Body& b = bodies_[k];
        aobest::Twist t = aobest::Twist::Zero();
        t[0] = b.vx;
        t[2] = b.vz;
        t[4] = b.omega;
        return t;
    }

    void apply_wrench(std::size_t k, const aobest::Wrench& w) {
        bodies_[k].fx = w[0];
        bodies_[k].fz = w[2];
        bodies_[k].torque = w[4];
    }

    void set_enabled(std::size_t k, bool enabled) { bodies_[k].enabled = enabled; }

    void step() {
        const double h = scene_->time_step_s / substeps;
        for (Body& b : bodies_) {
            if (!b.enabled) continue;
            for (int i = 0; i < substeps; ++i) substep(b, h);
            b.fx = b.fz = b.torque = 0.0;
        }
    }

    [[nodiscard]] double penetration_depth(std::size_t k) const {
        double deepest = 0.0;
        for_each_corner(bodies_[k], [&](double depth, double, double) { deepest = std::max(deepest, depth); });
        return deepest;
    }

private:
    // Enough that the stiffest contact the fixture asks for stays stable
    // (ω h < 2 at 1e5 N/m per corner over 0.1 kg).
    static constexpr int substeps = 10;
    // Slip speed below which friction is viscous: static friction without a
    // state to remember.
    static constexpr double slip_speed_mps = 1e-3;

    struct Body {
        double x = 0, y = 0, z = 0, theta = 0;
        double vx = 0, vz = 0, omega = 0;
        double fx = 0, fz = 0, torque = 0;
        bool enabled = false;
    };

    // Calls on_corner(depth, r_x, r_z) for each corner below the floor, with
    // its offset from the centre of mass in the x-z plane.
    template <class F>
    void for_each_corner(const Body& b, F&& on_corner) const {
        const FloorScene& s = *scene_;
        const double c = std::cos(b.theta), sn = std::sin(b.theta);
        for (int sx = -1; sx <= 1; sx += 2)
            for (int sz = -1; sz <= 1; sz += 2) {
                // rotation_about_y: local x goes to (c, -s), local z to (s, c).
                const double rx = sx * s.half_width_m * c + sz * s.half_height_m * sn;
                const double rz = -sx * s.half_width_m * sn + sz * s.half_height_m * c;
                const double depth = s.floor_top_m - (b.z + rz);
                if (depth > 0.0) on_corner(depth, rx, rz);
            }
    }

    void substep(Body& b, double h) const {
        const FloorContact& contact = scene_->contact;
        double fx = b.fx, fz = b.fz, torque = b.torque;
        for_each_corner(b, [&](double depth, double rx, double rz) {
            // The corner's velocity: v + ω × r, ω about y.
            const double vx = b.vx + b.omega * rz;
            const double vz = b.vz - b.omega * rx;
            const double normal = std::max(0.0, contact.stiffness_N_per_m * depth - contact.damping_Ns_per_m * vz);
            const double limit = contact.friction * normal;
            const double tangential = std::clamp(-vx / slip_speed_mps * limit, -limit, limit);
            fx += tangential;
            fz += normal;
            torque += rz * tangential - rx * normal;  // (r × f)_y
        });
        const aobest::RigidInertia& m = scene_->inertia;
        b.vx += h * fx / m.mass_kg;
        b.vz += h * fz / m.mass_kg;
        b.omega += h * torque / m.principal_inertia_kgm2.y();
        b.x += h * b.vx;
        b.z += h * b.vz;
        b.theta += h * b.omega;
    }

    std::shared_ptr<const FloorScene> scene_;
    std::vector<Body> bodies_;
};

class FloorEngine {
public:
    using world_type = FloorWorld;

    explicit FloorEngine(FloorScene scene) {
        scene.validate();
        scene_ = std::make_shared<const FloorScene>(std::move(scene));
    }

    [[nodiscard]] FloorWorld make_world(std::size_t bodies) const { return {scene_, bodies}; }
    [[nodiscard]] double time_step() const noexcept { return scene_->time_step_s; }
    [[nodiscard]] aobest::RigidInertia body_inertia() const noexcept { return scene_->inertia; }
    [[nodiscard]] static constexpr aobest::DofProjection dof() noexcept { return aobest::DofProjection::planar3; }
    [[nodiscard]] const FloorScene& scene() const noexcept { return *scene_; }

private:
    std::shared_ptr<const FloorScene> scene_;
};

static_assert(aobest::ContactEngine<FloorEngine>);

}  // namespace downstream
