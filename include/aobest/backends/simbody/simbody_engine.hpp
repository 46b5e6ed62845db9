#pragma once
// The Simbody backend (Debian's Simbody 3.7). Models `ContactEngine` and
// `ContactReportingEngine`.
//
// One Simbody system per `make_world(n)`: n mobilized bodies on Ground, one
// per particle, the mobilizer giving the DoF projection (`Free` 6-DoF,
// `FreeLine` 5-DoF, `Planar` 3-DoF in the x-z plane), all in one contact
// clique so that they touch the environment only. Contact is Simbody's own
// `CompliantContactSubsystem`: every box becomes a triangle mesh, and
// mesh-mesh pairs take the elastic-foundation model.
//
// Integration: a fixed-step semi-implicit (symplectic) Euler step written
// here over Simbody's realized accelerations, the scheme of Simbody's
// `SemiExplicitEulerIntegrator` and of Bullet. The state's time stays 0
// (no force depends on time), so a step's bits cannot depend on how long
// the world has run, and no integrator has to be re-initialized after a
// restore or a change of the applied wrench. Rotations use Euler angles
// (Simbody's `setUseEulerAngles`): no quaternion to renormalize, and the
// singularity at 90° of tilt is far from any assembly motion.
//
// Build: link `aobest::simbody`, which also puts the C++20 compatibility
// header first on the include path (cmake/aobest-simbody.cmake).

#include "aobest/assembly/contact_engine.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/box.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/geometry/pose.hpp"

#include <Simbody.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace aobest::simbody {

/// The compliant contact (Hunt-Crossley dissipation, Stribeck friction). The
/// contact force is explicit in the step, so the defaults are chosen for a
/// driven body of about 1 kg at 1 ms: the elastic foundation's normal
/// stiffness over a 1 cm² face is E A / t = 3e5 N/m (h ω ≈ 0.5; stiffer
/// contact rebounds off an impact within one step), it sinks 0.05 mm under
/// 15 N, the dissipation stops a 0.2 m/s impact with a rebound of under
/// 0.1 m/s, and the friction's regularizing slope μ N / v_t stays below
/// 2 m / h.
struct ContactParams {
    double stiffness_Pa = 3e6;              ///< elastic-foundation modulus E
    double layer_thickness_m = 1e-3;        ///< elastic layer t on each surface
    double dissipation_s_per_m = 7.0;       ///< Hunt-Crossley c: large, so that an impact does not bounce
    double friction = 0.3;                  ///< μ, static = dynamic
    double transition_velocity_mps = 5e-3;  ///< v_t: slip speed below which friction is viscous
    /// Mesh densities, by Simbody's own recipe (`PolygonalMesh::createBrickMesh`):
    /// a box gets round(largest half-extent / this) extra vertices on its
    /// longest edge, so its edges come out near twice this (the 50 mm peg at
    /// 5 mm: six edges of 8.3 mm along its length). The elastic foundation puts
    /// its springs at the faces of either mesh lying inside the other, so the
    /// part needs fine faces and the environment far coarser ones; the cost
    /// grows with both.
    double object_facet_edge_m = 0.005;
    double environment_facet_edge_m = 0.01;
};

struct SimbodyScene {
    std::vector<Box> object;       ///< the moving part, boxes in its CoM frame
    RigidInertia inertia;          ///< driven body: part plus robot's apparent inertia
    std::vector<Box> environment;  ///< the static geometry, not empty
    DofProjection dof = DofProjection::spatial6;
    double time_step_s = 1e-3;
    ContactParams contact;

    void validate() const {
        auto check_boxes = [](const std::vector<Box>& boxes, const std::string& name) {
            if (boxes.empty()) detail::refuse(name, "[]", "must hold at least one box");
            validate_boxes(boxes, name);
        };
        check_boxes(object, "scene.object");
        check_boxes(environment, "scene.environment");
        inertia.validate("scene.inertia");
        require_positive("scene.time_step_s", time_step_s);
        require_positive("scene.contact.stiffness_Pa", contact.stiffness_Pa);
        require_positive("scene.contact.layer_thickness_m", contact.layer_thickness_m);
        require_non_negative("scene.contact.dissipation_s_per_m", contact.dissipation_s_per_m);
        require_non_negative("scene.contact.friction", contact.friction);
        require_positive("scene.contact.transition_velocity_mps", contact.transition_velocity_mps);
        require_positive("scene.contact.object_facet_edge_m", contact.object_facet_edge_m);
        require_positive("scene.contact.environment_facet_edge_m", contact.environment_facet_edge_m);
    }
};

namespace internal {

inline SimTK::Vec3 to_simtk(const Vector3& v) { return {v.x(), v.y(), v.z()}; }
inline Vector3 from_simtk(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

inline SimTK::Transform to_simtk(const Pose& p) {
    const Eigen::Quaterniond& q = p.orientation;
    return {SimTK::Rotation(SimTK::Quaternion(q.w(), q.x(), q.y(), q.z())), to_simtk(p.position)};
}

inline Pose from_simtk(const SimTK::Transform& x) {
    const SimTK::Quaternion q = x.R().convertRotationToQuaternion();
    return {from_simtk(x.p()), Eigen::Quaterniond(q[0], q[1], q[2], q[3])};
}

/// A box's faces as a closed triangle mesh, `edge` read as in `ContactParams`.
inline SimTK::ContactGeometry::TriangleMesh box_mesh(const Vector3& half_extents, double edge) {
    const int resolution = std::max(1, static_cast<int>(std::lround(half_extents.maxCoeff() / edge)));
    return SimTK::ContactGeometry::TriangleMesh(
        SimTK::PolygonalMesh::createBrickMesh(to_simtk(half_extents), resolution));
}

/// Planar bodies: the mobilizer's F and M frames carry the plane. Their z
/// axis is world y (the rotation axis), their x axis world x, their y axis
/// world -z; the entries are exact, so the locked y stays exact.
inline SimTK::Rotation plane_frame() {
    return SimTK::Rotation(SimTK::Mat33(1, 0, 0,  //
                                        0, 0, 1,  //
                                        0, -1, 0),
                           true);
}

/// The applied wrenches, one per body, held for the next step.
class HeldWrenches : public SimTK::Force::Custom::Implementation {
public:
    std::vector<SimTK::MobilizedBody> bodies;
    std::vector<SimTK::SpatialVec> wrenches;  ///< [torque, force], world frame, about the CoM

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
        for (std::size_t k = 0; k < bodies.size(); ++k) bodies[k].applyBodyForce(state, wrenches[k], body_forces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
};

}  // namespace internal

class SimbodyWorld {
public:
    SimbodyWorld(std::shared_ptr<const SimbodyScene> scene, std::size_t bodies)
        : scene_(std::move(scene)), model_(std::make_unique<Model>(*scene_, bodies)) {}

    void reset_body(std::size_t k, const Pose& pose, const Twist& twist) {
        Model& m = *model_;
        const SimTK::MobilizedBody& body = m.bodies[k];
        if (scene_->dof == DofProjection::planar3) {
            set_plane(k, pose);
            // q = (rotation about world y, x, -z); u their rates.
            const Eigen::Matrix3d r = pose.orientation.toRotationMatrix();
            body.setOneQ(m.state, 0, std::atan2(r(0, 2), r(0, 0)));
            body.setOneQ(m.state, 1, pose.position.x());
            body.setOneQ(m.state, 2, -pose.position.z());
            body.setOneU(m.state, 0, twist[4]);
            body.setOneU(m.state, 1, twist[0]);
            body.setOneU(m.state, 2, -twist[2]);
        } else {
            body.setQToFitTransform(m.state, internal::to_simtk(pose));
            body.setUToFitVelocity(m.state, SimTK::SpatialVec(internal::to_simtk(twist.tail<3>()),
                                                              internal::to_simtk(twist.head<3>())));
        }
        m.held->wrenches[k] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    }

    [[nodiscard]] Pose body_pose(std::size_t k) const {
        model_->system.realize(model_->state, SimTK::Stage::Position);
        return internal::from_simtk(model_->bodies[k].getBodyTransform(model_->state));
    }

    [[nodiscard]] Twist body_twist(std::size_t k) const {
        model_->system.realize(model_->state, SimTK::Stage::Velocity);
        const SimTK::SpatialVec& v = model_->bodies[k].getBodyVelocity(model_->state);
        Twist t;
        t << internal::from_simtk(v[1]), internal::from_simtk(v[0]);
        return t;
    }

    void apply_wrench(std::size_t k, const Wrench& w) {
        model_->held->wrenches[k] =
            SimTK::SpatialVec(internal::to_simtk(w.tail<3>()), internal::to_simtk(w.head<3>()));
    }

    /// A disabled body is parked far from everything, at rest and unloaded:
    /// its u̇ and q̇ are then exactly 0, so the step leaves it where it is.
    void set_enabled(std::size_t k, bool enabled) {
        Model& m = *model_;
        if (m.enabled[k] == enabled) return;
        m.enabled[k] = enabled;
        if (!enabled) m.park(k);
    }

    /// u += h u̇(q, u); q += h q̇(q, u⁺).
    void step() {
        Model& m = *model_;
        const double h = scene_->time_step_s;
        m.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);  // the held wrenches changed
        m.system.realize(m.state, SimTK::Stage::Acceleration);
        m.rates = m.state.getUDot();
        m.state.updU() += h * m.rates;
        m.system.realize(m.state, SimTK::Stage::Velocity);
        m.rates = m.state.getQDot();
        m.state.updQ() += h * m.rates;
        for (auto& w : m.held->wrenches) w = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    }

    /// The deepest point of body k's boxes inside an environment box (m),
    /// 0 when apart. Corners and edge midpoints are probed: the contact is
    /// compliant, so this is the elastic layer's compression.
    [[nodiscard]] double penetration_depth(std::size_t k) const {
        const Pose body = body_pose(k);
        double deepest = 0.0;
        for (const Box& part : scene_->object) {
            const Pose piece = compose(body, part.pose);
            for (int corner = 0; corner < 27; ++corner) {
                const Vector3 unit(corner % 3 - 1.0, (corner / 3) % 3 - 1.0, corner / 9 - 1.0);
                if (unit.isZero()) continue;
                const Vector3 point = piece.position + piece.orientation * unit.cwiseProduct(part.half_extents);
                for (const Box& e : scene_->environment) {
                    const Vector3 local = e.pose.orientation.conjugate() * (point - e.pose.position);
                    const double depth = (e.half_extents - local.cwiseAbs()).minCoeff();
                    deepest = std::max(deepest, depth);
                }
            }
        }
        return deepest;
    }

    /// Body k's contacts at its current state (models
    /// `ContactReportingEngine`): one per pair of a part box and an
    /// environment box that presses, at the pair's centre of pressure, with the
    /// elastic foundation's normal forces summed over the patch (their sum's
    /// direction is the normal) and the deepest compression of its layers.
    /// Realizing the state's forces for this is a cache computation: every
    /// step recomputes them from q and u.
    void contacts(std::size_t k, std::vector<ContactPoint>& out) const {
        out.clear();
        Model& m = *model_;
        if (!m.enabled[k]) return;
        m.system.realize(m.state, SimTK::Stage::Velocity);
        const SimTK::MobilizedBodyIndex body = m.bodies[k].getMobilizedBodyIndex();
        const SimTK::ContactSnapshot& active = m.tracker.getActiveContacts(m.state);
        SimTK::ContactPatch patch;
        for (int c = 0; c < m.contact.getNumContactForces(m.state); ++c) {
            const SimTK::ContactForce& force = m.contact.getContactForce(m.state, c);
            const SimTK::Contact& contact = active.getContactById(force.getContactId());
            const bool body_is_second = m.tracker.getMobilizedBody(contact.getSurface2()).getMobilizedBodyIndex() == body;
            if (!body_is_second && m.tracker.getMobilizedBody(contact.getSurface1()).getMobilizedBodyIndex() != body)
                continue;
            if (!m.contact.calcContactPatchDetailsById(m.state, force.getContactId(), patch)) continue;
            // Details' normals point into surface 2; the normal force on the
            // body is their normal components, turned for a first surface.
            Vector3 normal_force = Vector3::Zero();
            double depth = 0.0;
            for (int d = 0; d < patch.getNumDetails(); ++d) {
                const SimTK::ContactDetail& detail = patch.getContactDetail(d);
                const SimTK::Vec3 n = detail.getContactNormal().asVec3();
                normal_force += internal::from_simtk(SimTK::dot(detail.getForceOnSurface2(), n) * n);
                depth = std::max(depth, detail.getDeformation());
            }
            if (!body_is_second) normal_force = -normal_force;
            const double magnitude = normal_force.norm();
            if (!(magnitude > 0.0)) continue;  // a patch separating faster than it presses
            out.push_back({internal::from_simtk(force.getContactPoint()), Vector3(normal_force / magnitude), magnitude,
                           depth});
        }
    }

private:
    // The Simbody system of one world. Simbody's subsystems refer to their
    // system, so it lives at a fixed address behind a pointer.
    struct Model {
        SimTK::MultibodySystem system;
        SimTK::SimbodyMatterSubsystem matter{system};
        SimTK::GeneralForceSubsystem forces{system};
        SimTK::ContactTrackerSubsystem tracker{system};
        SimTK::CompliantContactSubsystem contact{system, tracker};
        std::vector<SimTK::MobilizedBody> bodies;
        std::vector<double> plane_y;  ///< planar bodies: the y of their plane
        std::vector<bool> enabled;  ///< only to make set_enabled idempotent
        internal::HeldWrenches* held = nullptr;  ///< owned by its Force::Custom in `forces`
        SimTK::State state;
        SimTK::Vector rates;  ///< u̇, then q̇, of the step being taken

        Model(const SimbodyScene& s, std::size_t n) {
            const ContactParams& c = s.contact;
            contact.setTransitionVelocity(c.transition_velocity_mps);
            const SimTK::ContactMaterial material(c.stiffness_Pa, c.dissipation_s_per_m, c.friction, c.friction,
                                                  0.0);
            for (const Box& e : s.environment)
                matter.Ground().updBody().addContactSurface(
                    internal::to_simtk(e.pose),
                    SimTK::ContactSurface(internal::box_mesh(e.half_extents, c.environment_facet_edge_m), material,
                                          c.layer_thickness_m));
            const SimTK::ContactCliqueId particles = SimTK::ContactSurface::createNewContactClique();
            const Vector3& inertia = s.inertia.principal_inertia_kgm2;
            SimTK::Body::Rigid body(SimTK::MassProperties(
                s.inertia.mass_kg, SimTK::Vec3(0), SimTK::Inertia(inertia.x(), inertia.y(), inertia.z())));
            for (const Box& part : s.object)
                body.addContactSurface(internal::to_simtk(part.pose),
                                       SimTK::ContactSurface(internal::box_mesh(part.half_extents, c.object_facet_edge_m),
                                                             material, c.layer_thickness_m)
                                           .joinClique(particles));
            held = new internal::HeldWrenches;
            const SimTK::Transform plane(internal::plane_frame(), SimTK::Vec3(0));
            for (std::size_t k = 0; k < n; ++k) {
                switch (s.dof) {
                    case DofProjection::planar3:
                        bodies.push_back(SimTK::MobilizedBody::Planar(matter.Ground(), plane, body, plane));
                        break;
                    case DofProjection::spatial5:
                        bodies.push_back(SimTK::MobilizedBody::FreeLine(matter.Ground(), SimTK::Transform(), body,
                                                                        SimTK::Transform()));
                        break;
                    case DofProjection::spatial6:
                        bodies.push_back(SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body,
                                                                    SimTK::Transform()));
                        break;
                }
            }
            held->bodies = bodies;
            held->wrenches.assign(n, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
            SimTK::Force::Custom(forces, held);
            plane_y.assign(n, 0.0);
            enabled.assign(n, false);
            build_state();
            for (std::size_t k = 0; k < n; ++k) park(k);
        }

        void build_state() {
            system.realizeTopology();
            SimTK::State fresh = system.getDefaultState();
            matter.setUseEulerAngles(fresh, true);
            system.realizeModel(fresh);
            if (state.getSystemStage() >= SimTK::Stage::Model) {  // a rebuilt plane keeps every body's q and u
                fresh.updQ() = state.getQ();
                fresh.updU() = state.getU();
            }
            state = fresh;
        }

        /// Far from the environment and from every other body, at rest.
        void park(std::size_t k) {
            bodies[k].setQToFitTranslation(state, SimTK::Vec3(0.0, 0.0, 1e3 * (1.0 + static_cast<double>(k))));
            bodies[k].setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
            held->wrenches[k] = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
        }
    };

    // A planar body moves in the plane through its reset pose's y. Moving
    // the plane is a change of Simbody's topology: rare (the planner keeps
    // y), so it is paid for when it happens.
    void set_plane(std::size_t k, const Pose& pose) {
        const Vector3 tilt = rotation_log(pose.orientation);
        if (tilt.x() != 0.0 || tilt.z() != 0.0)
            detail::refuse("pose.orientation", detail::describe(tilt.x()) + ", " + detail::describe(tilt.z()),
                           "(rotation about x, z) must be 0 for a planar Simbody body: it turns about y only");
        Model& m = *model_;
        if (m.plane_y[k] == pose.position.y()) return;
        m.plane_y[k] = pose.position.y();
        m.bodies[k].setDefaultInboardFrame(
            SimTK::Transform(internal::plane_frame(), SimTK::Vec3(0.0, pose.position.y(), 0.0)));
        m.build_state();
    }

    std::shared_ptr<const SimbodyScene> scene_;
    std::unique_ptr<Model> model_;
};

class SimbodyEngine {
public:
    using world_type = SimbodyWorld;

    explicit SimbodyEngine(SimbodyScene scene) {
        scene.validate();
        scene_ = std::make_shared<const SimbodyScene>(std::move(scene));
    }

    [[nodiscard]] SimbodyWorld make_world(std::size_t bodies) const { return {scene_, bodies}; }
    [[nodiscard]] double time_step() const noexcept { return scene_->time_step_s; }
    [[nodiscard]] RigidInertia body_inertia() const noexcept { return scene_->inertia; }
    [[nodiscard]] DofProjection dof() const noexcept { return scene_->dof; }
    [[nodiscard]] const SimbodyScene& scene() const noexcept { return *scene_; }

private:
    std::shared_ptr<const SimbodyScene> scene_;
};

}  // namespace aobest::simbody
