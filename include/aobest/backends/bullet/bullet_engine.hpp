#pragma once
// The Bullet backend (Debian's Bullet 3.24, double precision). Models
// `ContactEngine`.
//
// One Bullet world per `make_world(n)`: the static environment plus n copies
// of the object, in collision groups that meet the environment only. Facts
// this relies on (measured on Debian's Bullet 3.24, re-measured by the conformance
// suite):
//  - `stepSimulation(h, 0)` takes exactly one step of h;
//  - with `m_deterministicOverlappingPairs` and each body's contacts solved
//    in an order of its own (ordered_contact_world.hpp), each body's result
//    is the same as if it were alone in the world;
//  - a pair's narrow phase adds nothing while the two are farther apart
//    than the contact breaking threshold and hold no point, so it is skipped
//    (far_pair_culling.hpp);
//  - a restore is bit-repeatable once velocities, the centre-of-mass
//    transform and the forces are set and the body's cached contact pairs are
//    cleaned from the broadphase;
//  - `setLinearFactor` / `setAngularFactor` hold locked DoFs exactly.
// Double precision: the beliefs are doubles, and millimetre clearances over
// metre-scale coordinates keep their digits; float was measured at
// ~2.5 M particle-steps/s, our benchmark measures double.
//
// Build: link `aobest::bullet` (it adds Bullet's double-precision libraries
// and -DBT_USE_DOUBLE_PRECISION).

#include "aobest/assembly/contact_engine.hpp"
#include "aobest/backends/bullet/environment_mesh.hpp"
#include "aobest/backends/bullet/far_pair_culling.hpp"
#include "aobest/backends/bullet/ordered_contact_world.hpp"
#include "aobest/backends/bullet/shapes.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/box.hpp"
#include "aobest/geometry/convex_piece.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/geometry/pose.hpp"
#include "aobest/geometry/triangle_mesh.hpp"

#include <Eigen/SVD>
#include <btBulletCollisionCommon.h>
#include <btBulletDynamicsCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#ifndef BT_USE_DOUBLE_PRECISION
#error "aobest's Bullet backend needs Bullet's double precision build: link aobest::bullet"
#endif

namespace aobest::bullet {

struct ContactParams {
    double margin_m = 1e-4;           ///< collision margin (Bullet's default of 4 cm breaks mm parts)
    double object_friction = 0.3;     ///< Bullet multiplies both bodies' values ...
    double environment_friction = 1.0;  ///< ... so μ = 0.3 by default
    int solver_iterations = 10;
    /// A convex piece whose points are a box or a right circular cylinder
    /// within `primitive_tolerance_m` becomes Bullet's btBoxShape or
    /// btCylinderShape (`fit_primitive`, shapes.hpp): a hull pair costs GJK
    /// with a scan of every vertex per iteration, a box pair Bullet's
    /// box-box test. Off keeps every piece a hull.
    bool detect_primitives = true;
    double primitive_tolerance_m = 5e-5;  ///< half the default margin; >= 0
    /// Hull vertices whose removal moves a piece's surface by less than this
    /// are dropped (`simplified_hull`); 0 keeps them all.
    double hull_simplification_m = 0.0;
    /// Triangle meshes' internal-edge correction (off only to show what it
    /// removes: a part sliding across a meshed face bumps on its edges).
    bool correct_internal_edges = true;
    /// Skip the narrow phase of a body and an environment body whose boxes
    /// are farther apart than Bullet's contact breaking threshold and whose
    /// contact manifolds are empty (far_pair_culling.hpp): Bullet would find
    /// nothing there, and every result is bit for bit the same. Off only to
    /// measure what it saves.
    bool cull_far_pairs = true;
};

struct BulletScene {
    std::vector<Box> object;          ///< the moving part, boxes in its CoM frame (compound if several)
    std::vector<ConvexPiece> object_pieces;  ///< and convex pieces, in the same frame
    RigidInertia inertia;             ///< driven body: part plus robot's apparent inertia
    std::vector<Box> environment;     ///< the static geometry (boxes and pieces), not empty
    std::vector<ConvexPiece> environment_pieces;
    /// Closed surfaces of the environment, each one static triangle mesh
    /// (btBvhTriangleMeshShape) instead of convex pieces: a pair per part and
    /// mesh, against only the triangles near the part, internal edges corrected.
    std::vector<TriangleMesh> environment_meshes;
    DofProjection dof = DofProjection::spatial6;
    double time_step_s = 1e-3;
    ContactParams contact;

    void validate() const {
        auto check_boxes = [](const std::vector<Box>& boxes, const std::vector<ConvexPiece>& pieces,
                              const std::string& name) {
            for (std::size_t i = 0; i < pieces.size(); ++i) check_piece(pieces[i], name + "_pieces[" + std::to_string(i) + "]");
            validate_boxes(boxes, name);
        };
        if (object.empty() && object_pieces.empty())
            detail::refuse("scene.object", "[]", "must hold at least one box or piece");
        if (environment.empty() && environment_pieces.empty() && environment_meshes.empty())
            detail::refuse("scene.environment", "[]", "must hold at least one box, piece or mesh");
        check_boxes(object, object_pieces, "scene.object");
        check_boxes(environment, environment_pieces, "scene.environment");
        for (std::size_t i = 0; i < environment_meshes.size(); ++i)
            check_triangle_mesh(environment_meshes[i], "scene.environment_meshes[" + std::to_string(i) + "]");
        inertia.validate("scene.inertia");
        require_positive("scene.time_step_s", time_step_s);
        require_positive("scene.contact.margin_m", contact.margin_m);
        require_non_negative("scene.contact.object_friction", contact.object_friction);
        require_non_negative("scene.contact.environment_friction", contact.environment_friction);
        require_non_negative("scene.contact.primitive_tolerance_m", contact.primitive_tolerance_m);
        require_non_negative("scene.contact.hull_simplification_m", contact.hull_simplification_m);
        if (contact.solver_iterations < 1)
            detail::refuse("scene.contact.solver_iterations", std::to_string(contact.solver_iterations),
                           "must be at least 1");
    }

private:
    // A piece must be finite and span a volume: its points' spread has no
    // (numerically) zero direction.
    static void check_piece(const ConvexPiece& piece, const std::string& field) {
        require_finite_entries(field + ".pose.position", piece.pose.position);
        require_finite_entries(field + ".pose.orientation", piece.pose.orientation.coeffs());
        if (piece.vertices.size() < 4)
            detail::refuse(field + ".vertices", std::to_string(piece.vertices.size()) + " points", "must be at least 4");
        Eigen::Matrix<double, 3, Eigen::Dynamic> points(3, static_cast<Eigen::Index>(piece.vertices.size()));
        for (std::size_t i = 0; i < piece.vertices.size(); ++i) {
            require_finite_entries(field + ".vertices[" + std::to_string(i) + "]", piece.vertices[i]);
            points.col(static_cast<Eigen::Index>(i)) = piece.vertices[i];
        }
        points.colwise() -= points.rowwise().mean();
        const Vector3 spread = Eigen::JacobiSVD<Eigen::Matrix3d>(points * points.transpose()).singularValues();
        if (!(spread[2] > 1e-12 * spread[0]))
            detail::refuse(field + ".vertices", std::to_string(piece.vertices.size()) + " points",
                           "are flat: a convex piece must span a volume");
    }
};

/// Adds the environment's mesh files to `scene` as `how` says: `meshes`
/// (each file's closed surface) as triangle meshes, or `pieces` (the same
/// files' convex decomposition) as convex pieces; the other is not used.
inline void add_environment_meshes(BulletScene& scene, EnvironmentMesh how, std::vector<TriangleMesh> meshes,
                                   std::vector<ConvexPiece> pieces) {
    if (how == EnvironmentMesh::triangles)
        for (TriangleMesh& m : meshes) scene.environment_meshes.push_back(std::move(m));
    else
        for (ConvexPiece& p : pieces) scene.environment_pieces.push_back(std::move(p));
}

namespace internal {

/// A convex hull shape for a piece's `vertices`. Bullet puts a hull's margin outside its
/// points (a box's inside its extents), so the hull is first shrunk by the
/// margin: a piece's surface is where its points say, as a box's is.
inline std::unique_ptr<btCollisionShape> hull_shape(const std::vector<Vector3>& vertices, double margin) {
    std::vector<double> coords;
    coords.reserve(3 * vertices.size());
    for (const Vector3& v : vertices) coords.insert(coords.end(), {v.x(), v.y(), v.z()});
    btConvexHullComputer hull;
    const double shrunk = hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)),
                                       static_cast<int>(vertices.size()), margin, 0.0);
    if (!(shrunk >= margin) || hull.vertices.size() < 4)
        detail::refuse("piece", std::to_string(vertices.size()) + " points",
                       "span less than the collision margin " + detail::describe(margin) + " m");
    auto shape = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < hull.vertices.size(); ++i) shape->addPoint(hull.vertices[i], false);
    // The margin first: the cached AABB takes the margin of the moment, and
    // Bullet's default (4 cm) would grow it by 4 cm on every side, pairing
    // the part with every piece of the scene in the broadphase.
    shape->setMargin(margin);
    shape->recalcLocalAabb();
    return shape;
}

/// Bullet's box or cylinder for a fitted primitive; both keep their margin
/// inside the extents given, so the surface is where the fit says.
inline std::unique_ptr<btCollisionShape> primitive_shape(const PrimitiveFit& fit, double margin) {
    std::unique_ptr<btConvexInternalShape> shape;
    if (fit.kind == PrimitiveFit::Kind::box)
        shape = std::make_unique<btBoxShape>(to_bt(fit.half_extents));
    else
        shape = std::make_unique<btCylinderShapeZ>(to_bt(fit.half_extents));
    shape->setMargin(margin);
    return shape;
}

/// A convex piece's shape and where it sits in the piece's frame: Bullet's
/// primitive if the piece is one within the scene's tolerance, else its hull
/// (simplified within the scene's tolerance) at the identity.
struct PieceShape {
    std::unique_ptr<btCollisionShape> shape;
    Pose offset;
};

inline PieceShape piece_shape(const ConvexPiece& piece, const ContactParams& contact) {
    if (contact.detect_primitives)
        if (const auto fit = fit_primitive(piece.vertices, contact.primitive_tolerance_m))
            return {primitive_shape(*fit, contact.margin_m), fit->pose};
    if (contact.hull_simplification_m > 0.0)
        return {hull_shape(simplified_hull(piece.vertices, contact.hull_simplification_m), contact.margin_m), Pose{}};
    return {hull_shape(piece.vertices, contact.margin_m), Pose{}};
}

inline bool is_identity(const Pose& p) {
    return p.position.isZero(0.0) && p.orientation.coeffs() == Eigen::Quaterniond::Identity().coeffs();
}

/// The shape of a list of boxes and convex pieces: one box, primitive or
/// hull at the identity directly (a compound's child pairs cost more), a
/// single hull moved there with its points, anything else as a compound
/// whose children `children` keeps alive.
inline std::unique_ptr<btCollisionShape> make_shape(const std::vector<Box>& boxes,
                                                    const std::vector<ConvexPiece>& pieces,
                                                    const ContactParams& contact,
                                                    std::vector<std::unique_ptr<btCollisionShape>>& children) {
    const double margin = contact.margin_m;
    auto box_shape = [&](const Box& b) {
        auto s = std::make_unique<btBoxShape>(to_bt(b.half_extents));
        s->setMargin(margin);
        return s;
    };
    if (pieces.empty() && boxes.size() == 1 && is_identity(boxes[0].pose)) return box_shape(boxes[0]);
    if (boxes.empty() && pieces.size() == 1) {
        ConvexPiece placed{Pose{}, {}};
        for (const Vector3& v : pieces[0].vertices)
            placed.vertices.push_back(pieces[0].pose.position + pieces[0].pose.orientation * v);
        if (PieceShape one = piece_shape(placed, contact); is_identity(one.offset)) return std::move(one.shape);
    }
    auto compound = std::make_unique<btCompoundShape>(false, static_cast<int>(boxes.size() + pieces.size()));
    for (const Box& b : boxes) {
        children.push_back(box_shape(b));
        compound->addChildShape(to_bt(b.pose), children.back().get());
    }
    for (const ConvexPiece& p : pieces) {
        PieceShape child = piece_shape(p, contact);
        children.push_back(std::move(child.shape));
        compound->addChildShape(to_bt(p.pose) * to_bt(child.offset), children.back().get());
    }
    compound->setMargin(margin);
    return compound;
}

constexpr int environment_group = 1;
constexpr int object_group = 2;

}  // namespace internal

class BulletWorld {
public:
    BulletWorld(std::shared_ptr<const BulletScene> scene, std::size_t bodies) : scene_(std::move(scene)) {
        const BulletScene& s = *scene_;
        configuration_ = std::make_unique<btDefaultCollisionConfiguration>();
        dispatcher_ = std::make_unique<internal::FarPairCullingDispatcher>(configuration_.get());
        dispatcher_->set_enabled(s.contact.cull_far_pairs);
        broadphase_ = std::make_unique<btDbvtBroadphase>();
        solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
        world_ = std::make_unique<internal::OrderedContactWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                                 configuration_.get());
        world_->setGravity(btVector3(0, 0, 0));
        world_->getDispatchInfo().m_deterministicOverlappingPairs = true;
        world_->getSolverInfo().m_numIterations = s.contact.solver_iterations;

        // One static body per environment box: each pair takes Bullet's
        // box-box algorithm (a single compound measured slower). At
        // millimetre scale the broadphase culls none of them (Bullet grows
        // AABBs by 2 cm, its tree's by 5 cm: docs/design.md). Convex pieces
        // likewise, one static body each, as Bullet's primitive if they are one.
        auto add_static = [&](std::unique_ptr<btCollisionShape> shape, const Pose& pose) {
            environment_shapes_.push_back(std::move(shape));
            btRigidBody::btRigidBodyConstructionInfo env_info(0.0, nullptr, environment_shapes_.back().get());
            env_info.m_friction = s.contact.environment_friction;
            env_info.m_startWorldTransform = internal::to_bt(pose);
            environment_.push_back(std::make_unique<btRigidBody>(env_info));
            dispatcher_->add_environment(*environment_.back());
            world_->addRigidBody(environment_.back().get(), internal::environment_group, internal::object_group);
        };
        for (const Box& box : s.environment)
            add_static(internal::make_shape({Box{Pose{}, box.half_extents}}, {}, s.contact, children_), box.pose);
        for (const ConvexPiece& piece : s.environment_pieces) {
            internal::PieceShape shape = internal::piece_shape(piece, s.contact);
            add_static(std::move(shape.shape), compose(piece.pose, shape.offset));
        }
        // Each mesh one static body whose contacts Bullet hands to the
        // internal-edge callback (CF_CUSTOM_MATERIAL_CALLBACK).
        if (!s.environment_meshes.empty() && s.contact.correct_internal_edges)
            internal::install_internal_edge_callback();
        for (const TriangleMesh& mesh : s.environment_meshes) {
            meshes_.emplace_back(mesh);
            btRigidBody::btRigidBodyConstructionInfo env_info(0.0, nullptr, meshes_.back().shape.get());
            env_info.m_friction = s.contact.environment_friction;
            env_info.m_startWorldTransform = internal::to_bt(mesh.pose);
            environment_.push_back(std::make_unique<btRigidBody>(env_info));
            dispatcher_->add_environment(*environment_.back());
            if (s.contact.correct_internal_edges)
                environment_.back()->setCollisionFlags(environment_.back()->getCollisionFlags() |
                                                       btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
            world_->addRigidBody(environment_.back().get(), internal::environment_group, internal::object_group);
        }

        object_shape_ = internal::make_shape(s.object, s.object_pieces, s.contact, children_);
        dispatcher_->set_object(*object_shape_, bodies, s.contact.margin_m);
        const AxisMask free = free_axes(s.dof);
        bodies_.reserve(bodies);
        for (std::size_t k = 0; k < bodies; ++k) {
            btRigidBody::btRigidBodyConstructionInfo info(s.inertia.mass_kg, nullptr, object_shape_.get(),
                                                          internal::to_bt(s.inertia.principal_inertia_kgm2));
            info.m_friction = s.contact.object_friction;
            info.m_linearDamping = 0.0;
            info.m_angularDamping = 0.0;
            auto body = std::make_unique<btRigidBody>(info);
            body->setActivationState(DISABLE_DEACTIVATION);
            // No gyroscopic term: for the part on the robot the controller,
            // not free-body precession, sets the rotation.
            body->setFlags(0);
            body->setLinearFactor(btVector3(free[0], free[1], free[2]));
            body->setAngularFactor(btVector3(free[3], free[4], free[5]));
            body->setUserIndex2(static_cast<int>(k));  // its place in the culling's cache
            bodies_.push_back(Body{std::move(body), false});
        }
    }

    BulletWorld(BulletWorld&&) noexcept = default;
    BulletWorld& operator=(BulletWorld&&) noexcept = default;

    ~BulletWorld() {
        if (!world_) return;  // moved from
        for (auto& b : bodies_)
            if (b.in_world) world_->removeRigidBody(b.body.get());
        for (auto& e : environment_) world_->removeRigidBody(e.get());
    }

    void reset_body(std::size_t k, const Pose& pose, const Twist& twist) {
        btRigidBody& body = *bodies_[k].body;
        body.setLinearVelocity(internal::to_bt(twist.head<3>()));
        body.setAngularVelocity(internal::to_bt(twist.tail<3>()));
        body.setCenterOfMassTransform(internal::to_bt(pose));
        body.clearForces();
        bodies_[k].wrench.setZero();
        if (bodies_[k].in_world)
            broadphase_->getOverlappingPairCache()->cleanProxyFromPairs(body.getBroadphaseHandle(), dispatcher_.get());
    }

    [[nodiscard]] Pose body_pose(std::size_t k) const {
        const btTransform& t = bodies_[k].body->getCenterOfMassTransform();
        const btQuaternion q = t.getRotation();
        return {internal::from_bt(t.getOrigin()), Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z())};
    }

    [[nodiscard]] Twist body_twist(std::size_t k) const {
        const btRigidBody& body = *bodies_[k].body;
        Twist t;
        t << internal::from_bt(body.getLinearVelocity()), internal::from_bt(body.getAngularVelocity());
        return t;
    }

    /// Held for the next step. Applied as the velocity change it causes over
    /// the step (what Bullet's force integration would do) with the locked
    /// components masked: Bullet multiplies a torque by the angular factor
    /// before the world-frame inverse inertia, which lets a tilted body leak
    /// ~1e-11 rad/s into a locked spin.
    void apply_wrench(std::size_t k, const Wrench& w) { bodies_[k].wrench = w; }

    /// Body k's own contact parameters (models `MaterialEngine`). Bullet
    /// multiplies the two bodies' friction values, so the body takes the
    /// particle's μ over the environment's. A stiffness and damping make the
    /// body's contacts compliant: Bullet turns them into each contact's ERP
    /// and CFM (the environment adds its default damping of 0.1 N s/m). Unset
    /// values are the scene's: its friction, and rigid contact.
    void set_material(std::size_t k, const ContactMaterial& m) {
        btRigidBody& body = *bodies_[k].body;
        const ContactParams& c = scene_->contact;
        body.setFriction(m.friction ? *m.friction / c.environment_friction : c.object_friction);
        if (m.stiffness_N_per_m) {
            body.setContactStiffnessAndDamping(*m.stiffness_N_per_m, m.damping_Ns_per_m.value_or(0.0));
        } else {
            body.setCollisionFlags(body.getCollisionFlags() & ~btCollisionObject::CF_HAS_CONTACT_STIFFNESS_DAMPING);
        }
    }

    void set_enabled(std::size_t k, bool enabled) {
        Body& b = bodies_[k];
        if (b.in_world == enabled) return;
        if (enabled)
            world_->addRigidBody(b.body.get(), internal::object_group, internal::environment_group);
        else
            world_->removeRigidBody(b.body.get());
        b.in_world = enabled;
    }

    void step() {
        const double h = scene_->time_step_s;
        const double inverse_mass = 1.0 / scene_->inertia.mass_kg;
        for (Body& b : bodies_) {
            if (!b.in_world) continue;
            btRigidBody& body = *b.body;
            const btVector3 dv = internal::to_bt(b.wrench.head<3>()) * (h * inverse_mass);
            const btVector3 dw = body.getInvInertiaTensorWorld() * internal::to_bt(b.wrench.tail<3>()) * h;
            body.setLinearVelocity(body.getLinearVelocity() + dv * body.getLinearFactor());
            body.setAngularVelocity(body.getAngularVelocity() + dw * body.getAngularFactor());
            b.wrench.setZero();
        }
        dispatcher_->begin_step();
        world_->stepSimulation(h, 0, h);
    }

    /// The narrow phase's pairs so far and those culled (`cull_far_pairs`).
    [[nodiscard]] PairCounts pair_counts() const noexcept { return dispatcher_->counts(); }

    [[nodiscard]] double penetration_depth(std::size_t k) const {
        struct Deepest : btCollisionWorld::ContactResultCallback {
            double depth = 0.0;
            btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                                     const btCollisionObjectWrapper*, int, int) override {
                depth = std::max(depth, static_cast<double>(-point.getDistance()));
                return 0;
            }
        } deepest;
        for (const auto& e : environment_) world_->contactPairTest(bodies_[k].body.get(), e.get(), deepest);
        return deepest.depth;
    }

    /// Body k's contact points as the last step left them (models
    /// `ContactReportingEngine`): the points of its manifolds with the
    /// environment that touch or carried an impulse, found at the step's
    /// start pose, with the normal impulse the solver applied over the step
    /// divided by the step as the force. Reading the manifolds changes
    /// nothing; a reset clears them, so a reset body reports none until it steps.
    void contacts(std::size_t k, std::vector<ContactPoint>& out) const {
        out.clear();
        if (!bodies_[k].in_world) return;
        const btCollisionObject* body = bodies_[k].body.get();
        const double h = scene_->time_step_s;
        // In the solver's order (ordered_contact_world.hpp), not the
        // dispatcher's, which the other bodies' history shuffles.
        touching_.clear();
        for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) {
            const btPersistentManifold* manifold = dispatcher_->getManifoldByIndexInternal(m);
            if (manifold->getNumContacts() > 0 && (manifold->getBody0() == body || manifold->getBody1() == body))
                touching_.push_back(manifold);
        }
        std::sort(touching_.begin(), touching_.end(), internal::solved_before);
        for (const btPersistentManifold* manifold : touching_) {
            const bool on_a = manifold->getBody0() == body;
            for (int c = 0; c < manifold->getNumContacts(); ++c) {
                const btManifoldPoint& point = manifold->getContactPoint(c);
                const double depth = -static_cast<double>(point.getDistance());
                const double force = static_cast<double>(point.getAppliedImpulse()) / h;
                if (depth < 0.0 && !(force > 0.0)) continue;
                // Bullet's normal points from body B to body A.
                const Vector3 normal = internal::from_bt(point.m_normalWorldOnB) * (on_a ? 1.0 : -1.0);
                const Vector3 middle =
                    0.5 * (internal::from_bt(point.getPositionWorldOnA()) + internal::from_bt(point.getPositionWorldOnB()));
                out.push_back({middle, normal, std::max(0.0, force), std::max(0.0, depth)});
            }
        }
    }

private:
    struct Body {
        std::unique_ptr<btRigidBody> body;
        bool in_world = false;
        Wrench wrench = Wrench::Zero();
    };

    std::shared_ptr<const BulletScene> scene_;
    std::unique_ptr<btDefaultCollisionConfiguration> configuration_;
    std::unique_ptr<internal::FarPairCullingDispatcher> dispatcher_;
    std::unique_ptr<btBroadphaseInterface> broadphase_;
    std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
    std::unique_ptr<internal::OrderedContactWorld> world_;
    std::vector<std::unique_ptr<btCollisionShape>> children_;
    std::vector<std::unique_ptr<btCollisionShape>> environment_shapes_;
    std::vector<internal::TriangleMeshShape> meshes_;
    std::unique_ptr<btCollisionShape> object_shape_;
    std::vector<std::unique_ptr<btRigidBody>> environment_;
    std::vector<Body> bodies_;
    mutable std::vector<const btPersistentManifold*> touching_;  // scratch of `contacts`
};

class BulletEngine {
public:
    using world_type = BulletWorld;

    explicit BulletEngine(BulletScene scene) {
        scene.validate();
        scene_ = std::make_shared<const BulletScene>(std::move(scene));
    }

    [[nodiscard]] BulletWorld make_world(std::size_t bodies) const { return {scene_, bodies}; }
    [[nodiscard]] double time_step() const noexcept { return scene_->time_step_s; }
    [[nodiscard]] RigidInertia body_inertia() const noexcept { return scene_->inertia; }
    [[nodiscard]] DofProjection dof() const noexcept { return scene_->dof; }
    [[nodiscard]] const BulletScene& scene() const noexcept { return *scene_; }

    /// Refuses, under `field`, contact parameters a body cannot take (models
    /// `MaterialEngine`).
    void check_material(const ContactMaterial& m, const std::string& field) const {
        if (m.friction) {
            require_non_negative(field + ".friction", *m.friction);
            if (!(scene_->contact.environment_friction > 0.0))
                detail::refuse(field + ".friction", detail::describe(*m.friction),
                               "needs scene.contact.environment_friction > 0: Bullet multiplies the two");
        }
        if (m.stiffness_N_per_m.has_value() != m.damping_Ns_per_m.has_value())
            detail::refuse(field + (m.stiffness_N_per_m ? ".damping_Ns_per_m" : ".stiffness_N_per_m"), "missing",
                           "Bullet's compliant contact takes a stiffness and a damping together");
        if (m.stiffness_N_per_m) {
            require_positive(field + ".stiffness_N_per_m", *m.stiffness_N_per_m);
            require_non_negative(field + ".damping_Ns_per_m", *m.damping_Ns_per_m);
        }
    }

private:
    std::shared_ptr<const BulletScene> scene_;
};

}  // namespace aobest::bullet
