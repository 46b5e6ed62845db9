#pragma once
// The analytic toy backend: a rectangle moving in the x-z plane (x, z and
// rotation θ about y) among static axis-aligned rectangles, written with
// Eigen only. Models `ContactEngine`.
//
// Contact is a penalty model, evaluated on `substeps` sub-steps per time step
// with symplectic Euler (velocity first, then position):
//  - candidate contacts: each corner of the body inside an obstacle, and each
//    obstacle corner inside the body (together they cover vertex-face and,
//    through both end points, face-face contact);
//  - the normal is the exit direction of least depth d; normal force
//    f_n = max(0, k d - c v_n), with c set for the damping ratio ζ_c at the
//    contact's effective mass;
//  - Coulomb friction at the velocity level: the tangential forces that stop
//    the contact points' sliding at the sub-step's end, the applied wrench
//    and the normal forces included (projected Gauss-Seidel over the
//    contacts), each capped at μ f_n.
// The impedance wrench is held over the sub-steps of a step (it is soft on
// the time scale of a step; the contact is what needs the sub-steps).
// Everything is fixed-step and branch-deterministic: same inputs, same bits.
// Each body may take contact parameters of its own (`set_material`; models
// `MaterialEngine`): μ, and a penalty stiffness with a damping in N s/m.
// `contacts(k, out)` reports the penetrating corners (models
// `ContactReportingEngine`).

#include "aobest/assembly/contact_engine.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/geometry/pose.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aobest::analytic {

using Vector2 = Eigen::Vector2d;  // (x, z)

/// A static rectangle in the x-z plane.
struct PlanarBox {
    Vector2 center = Vector2::Zero();        ///< (x, z) in m
    Vector2 half_extents = Vector2::Zero();  ///< > 0, in m
};

struct PlanarContactParams {
    double stiffness_N_per_m = 1.0e6;  ///< penalty stiffness k: 30 µm of overlap at 30 N
    double damping_ratio = 0.7;        ///< ζ_c of the normal penalty spring
    double friction = 0.3;             ///< Coulomb coefficient μ (part against environment)
    int substeps = 4;                  ///< sub-steps per time step, >= 1
};

struct PlanarBoxScene {
    Vector2 object_half_extents = Vector2::Zero();  ///< the moving rectangle (m), > 0
    RigidInertia inertia;                            ///< driven body; only mass and I_y are used
    std::vector<PlanarBox> obstacles;                ///< the static environment, not empty
    double time_step_s = 1e-3;                       ///< > 0
    PlanarContactParams contact;

    void validate() const {
        require_finite_entries("scene.object_half_extents", object_half_extents);
        require_positive("scene.object_half_extents[0]", object_half_extents[0]);
        require_positive("scene.object_half_extents[1]", object_half_extents[1]);
        require_positive("scene.inertia.mass_kg", inertia.mass_kg);
        require_positive("scene.inertia.principal_inertia_kgm2[1]", inertia.principal_inertia_kgm2[1]);
        if (obstacles.empty()) detail::refuse("scene.obstacles", "[]", "must hold at least one box");
        for (std::size_t i = 0; i < obstacles.size(); ++i) {
            const std::string f = "scene.obstacles[" + std::to_string(i) + "]";
            require_finite_entries(f + ".center", obstacles[i].center);
            require_positive(f + ".half_extents[0]", obstacles[i].half_extents[0]);
            require_positive(f + ".half_extents[1]", obstacles[i].half_extents[1]);
        }
        require_positive("scene.time_step_s", time_step_s);
        require_positive("scene.contact.stiffness_N_per_m", contact.stiffness_N_per_m);
        require_non_negative("scene.contact.damping_ratio", contact.damping_ratio);
        require_non_negative("scene.contact.friction", contact.friction);
        if (contact.substeps < 1)
            detail::refuse("scene.contact.substeps", std::to_string(contact.substeps), "must be at least 1");
    }
};

class PlanarBoxWorld {
public:
    PlanarBoxWorld(std::shared_ptr<const PlanarBoxScene> scene, std::size_t bodies)
        : scene_(std::move(scene)), bodies_(bodies) {
        for (Body& b : bodies_) set_scene_material(b);
    }

    /// Body k's own contact parameters; unset ones are the scene's (the
    /// scene's damping is its damping ratio at each contact's effective mass).
    void set_material(std::size_t k, const ContactMaterial& m) {
        Body& b = bodies_[k];
        set_scene_material(b);
        if (m.friction) b.friction = *m.friction;
        if (m.stiffness_N_per_m) b.stiffness = *m.stiffness_N_per_m;
        b.damping_Ns_per_m = m.damping_Ns_per_m;
    }

    void reset_body(std::size_t k, const Pose& pose, const Twist& twist) {
        Body& b = bodies_[k];
        b.x = pose.position.x();
        b.y = pose.position.y();
        b.z = pose.position.z();
        b.theta = rotation_log(pose.orientation).y();
        b.vx = twist[0];
        b.vz = twist[2];
        b.omega = twist[4];
        b.fx = b.fz = b.torque = 0.0;
    }

    [[nodiscard]] Pose body_pose(std::size_t k) const {
        const Body& b = bodies_[k];
        return {Vector3(b.x, b.y, b.z), rotation_about_y(b.theta)};
    }

    [[nodiscard]] Twist body_twist(std::size_t k) const {
        const Body& b = bodies_[k];
        Twist t = Twist::Zero();
        t[0] = b.vx;
        t[2] = b.vz;
        t[4] = b.omega;
        return t;
    }

    void apply_wrench(std::size_t k, const Wrench& w) {
        Body& b = bodies_[k];
        b.fx = w[0];
        b.fz = w[2];
        b.torque = w[4];
    }

    void set_enabled(std::size_t k, bool enabled) { bodies_[k].enabled = enabled; }

    void step() {
        const PlanarBoxScene& s = *scene_;
        const double h = s.time_step_s / s.contact.substeps;
        for (Body& b : bodies_) {
            if (!b.enabled) continue;
            for (int sub = 0; sub < s.contact.substeps; ++sub) substep(b, h);
            b.fx = b.fz = b.torque = 0.0;
        }
    }

    [[nodiscard]] double penetration_depth(std::size_t k) const {
        double deepest = 0.0;
        for_each_contact(bodies_[k], [&](const Contact& c) { deepest = std::max(deepest, c.depth); });
        return deepest;
    }

    /// Body k's contacts at its current state (models
    /// `ContactReportingEngine`): each penetrating corner with its exit
    /// normal and the penalty's normal force there, in the body's plane.
    void contacts(std::size_t k, std::vector<ContactPoint>& out) const {
        out.clear();
        const Body& b = bodies_[k];
        if (!b.enabled) return;
        for_each_contact(b, [&](const Contact& c) {
            const Vector2 r(c.point.x() - b.x, c.point.y() - b.z);
            out.push_back({Vector3(c.point.x(), b.y, c.point.y()), Vector3(c.normal.x(), 0.0, c.normal.y()),
                           normal_force(b, c, r, point_velocity(b, r)), c.depth});
        });
    }

private:
    struct Body {
        double x = 0, y = 0, z = 0, theta = 0;
        double vx = 0, vz = 0, omega = 0;
        double fx = 0, fz = 0, torque = 0;
        bool enabled = false;
        double friction = 0, stiffness = 0;       // this body's contact parameters
        std::optional<double> damping_Ns_per_m;  // unset: the scene's damping ratio
    };

    void set_scene_material(Body& b) const {
        b.friction = scene_->contact.friction;
        b.stiffness = scene_->contact.stiffness_N_per_m;
        b.damping_Ns_per_m.reset();
    }

    struct Contact {
        Vector2 point;   // world (x, z)
        Vector2 normal;  // unit, pointing from the obstacle into the body
        double depth;
    };

    // Axis direction of the body's local x and z axes for rotation θ about y.
    static Vector2 local_x(double c, double s) { return {c, -s}; }
    static Vector2 local_z(double c, double s) { return {s, c}; }

    template <class F>
    void for_each_contact(const Body& b, F&& on_contact) const {
        const PlanarBoxScene& s = *scene_;
        const double c = std::cos(b.theta);
        const double sn = std::sin(b.theta);
        const Vector2 ex = local_x(c, sn);
        const Vector2 ez = local_z(c, sn);
        const Vector2 center(b.x, b.z);
        const Vector2 he = s.object_half_extents;
        // Axis-aligned bounds of the rotated body, for a cheap rejection test.
        const Vector2 reach(std::abs(c) * he.x() + std::abs(sn) * he.y(), std::abs(sn) * he.x() + std::abs(c) * he.y());
        for (const PlanarBox& box : s.obstacles) {
            const Vector2 gap = (center - box.center).cwiseAbs() - box.half_extents - reach;
            if (gap.x() >= 0.0 || gap.y() >= 0.0) continue;
            const Vector2 lo = box.center - box.half_extents;
            const Vector2 hi = box.center + box.half_extents;
            // Body corners inside the obstacle: exit through the nearest face.
            for (int sx = -1; sx <= 1; sx += 2) {
                for (int sz = -1; sz <= 1; sz += 2) {
                    const Vector2 p = center + (sx * he.x()) * ex + (sz * he.y()) * ez;
                    if (p.x() <= lo.x() || p.x() >= hi.x() || p.y() <= lo.y() || p.y() >= hi.y()) continue;
                    const double d[4] = {p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()};
                    const Vector2 n[4] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
                    const int f = static_cast<int>(std::min_element(d, d + 4) - d);
                    on_contact(Contact{p, n[f], d[f]});
                }
            }
            // Obstacle corners inside the body: push the body off the corner.
            for (int sx = -1; sx <= 1; sx += 2) {
                for (int sz = -1; sz <= 1; sz += 2) {
                    const Vector2 q = box.center + Vector2(sx * box.half_extents.x(), sz * box.half_extents.y());
                    const Vector2 r = q - center;
                    const double lx = r.dot(ex);
                    const double lz = r.dot(ez);
                    const double dx = he.x() - std::abs(lx);
                    const double dz = he.y() - std::abs(lz);
                    if (dx <= 0.0 || dz <= 0.0) continue;
                    // The body leaves the corner through its own nearest face,
                    // so the normal on the body is minus that face's normal.
                    const Vector2 normal = dx < dz ? Vector2(-(lx > 0 ? 1.0 : -1.0) * ex)
                                                   : Vector2(-(lz > 0 ? 1.0 : -1.0) * ez);
                    on_contact(Contact{q, normal, std::min(dx, dz)});
                }
            }
        }
    }

    // Velocity of the body's material point at arm r from its centre: v + ω ŷ × r.
    static Vector2 point_velocity(const Body& b, const Vector2& r) {
        return {b.vx + b.omega * r.y(), b.vz - b.omega * r.x()};
    }

    [[nodiscard]] double effective_mass(const Vector2& r, const Vector2& dir) const {
        const double arm = r.y() * dir.x() - r.x() * dir.y();  // (r × dir)_y
        return 1.0 / (1.0 / scene_->inertia.mass_kg + arm * arm / scene_->inertia.principal_inertia_kgm2[1]);
    }

    // The penalty's normal force at contact c, r from the centre, v its point's velocity.
    [[nodiscard]] double normal_force(const Body& b, const Contact& c, const Vector2& r, const Vector2& v) const {
        const double vn = v.dot(c.normal);
        const double damping = b.damping_Ns_per_m
                                   ? *b.damping_Ns_per_m
                                   : 2.0 * scene_->contact.damping_ratio * std::sqrt(b.stiffness * effective_mass(r, c.normal));
        return std::max(0.0, b.stiffness * c.depth - damping * vn);
    }

    // One contact's friction within a sub-step: where it acts, its
    // direction, its cone μ f_n, its effective mass and the force so far.
    struct FrictionRow {
        Vector2 r, t;
        double limit = 0, mass = 0, force = 0;
    };
    /// Two contacts that squeeze the part (a wedged peg) need some twenty
    /// sweeps to settle; most sub-steps stop after a few.
    static constexpr int friction_sweeps = 32;

    void substep(Body& b, double h) {
        const PlanarBoxScene& s = *scene_;
        const double m = s.inertia.mass_kg;
        const double inertia = s.inertia.principal_inertia_kgm2[1];
        double vx = b.vx, vz = b.vz, omega = b.omega;
        auto push = [&](const Vector2& r, const Vector2& f) {
            vx += h * f.x() / m;
            vz += h * f.y() / m;
            omega += h * (r.y() * f.x() - r.x() * f.y()) / inertia;
        };
        push(Vector2::Zero(), Vector2(b.fx, b.fz));
        omega += h * b.torque / inertia;
        // The applied wrench and the penalty's normal forces give the
        // velocities the sub-step would end with; friction then takes, by
        // projected Gauss-Seidel over the contacts, the forces that stop the
        // contact points' sliding at the sub-step's end, each within its cone
        // |f_t| <= μ f_n (Coulomb). Stopping only the slip a sub-step starts
        // with let the load slide a held part on (the known-answer suite's
        // stick and jamming cases).
        contacts_.clear();
        for_each_contact(b, [&](const Contact& c) { contacts_.push_back(c); });
        rows_.clear();
        double largest_limit = 0.0;
        for (const Contact& c : contacts_) {
            const Vector2 r(c.point.x() - b.x, c.point.y() - b.z);
            const double fn = normal_force(b, c, r, point_velocity(b, r));
            push(r, fn * c.normal);
            const Vector2 t(-c.normal.y(), c.normal.x());
            rows_.push_back({r, t, b.friction * fn, effective_mass(r, t), 0.0});
            largest_limit = std::max(largest_limit, b.friction * fn);
        }
        for (int sweep = 0; sweep < friction_sweeps && !rows_.empty(); ++sweep) {
            double largest_change = 0.0;
            for (FrictionRow& row : rows_) {
                const double vt = Vector2(vx + omega * row.r.y(), vz - omega * row.r.x()).dot(row.t);
                const double total = std::clamp(row.force - row.mass * vt / h, -row.limit, row.limit);
                push(row.r, (total - row.force) * row.t);
                largest_change = std::max(largest_change, std::abs(total - row.force));
                row.force = total;
            }
            if (largest_change <= 1e-9 * largest_limit) break;
        }
        b.vx = vx;
        b.vz = vz;
        b.omega = omega;
        b.x += h * b.vx;
        b.z += h * b.vz;
        b.theta += h * b.omega;
    }

    std::shared_ptr<const PlanarBoxScene> scene_;
    std::vector<Body> bodies_;
    std::vector<Contact> contacts_;  // scratch of one sub-step, reused
    std::vector<FrictionRow> rows_;  // likewise
};

class PlanarBoxEngine {
public:
    using world_type = PlanarBoxWorld;

    explicit PlanarBoxEngine(PlanarBoxScene scene) {
        scene.validate();
        scene_ = std::make_shared<const PlanarBoxScene>(std::move(scene));
    }

    [[nodiscard]] PlanarBoxWorld make_world(std::size_t bodies) const { return {scene_, bodies}; }
    [[nodiscard]] double time_step() const noexcept { return scene_->time_step_s; }
    [[nodiscard]] RigidInertia body_inertia() const noexcept { return scene_->inertia; }
    [[nodiscard]] static constexpr DofProjection dof() noexcept { return DofProjection::planar3; }
    [[nodiscard]] const PlanarBoxScene& scene() const noexcept { return *scene_; }

    /// Refuses, under `field`, contact parameters a body cannot take (models
    /// `MaterialEngine`).
    static void check_material(const ContactMaterial& m, const std::string& field) {
        if (m.friction) require_non_negative(field + ".friction", *m.friction);
        if (m.stiffness_N_per_m) require_positive(field + ".stiffness_N_per_m", *m.stiffness_N_per_m);
        if (m.damping_Ns_per_m) require_non_negative(field + ".damping_Ns_per_m", *m.damping_Ns_per_m);
    }

private:
    std::shared_ptr<const PlanarBoxScene> scene_;
};

}  // namespace aobest::analytic
