#pragma once
// Concept `ContactEngine`: a physics backend, the layer below the assembly
// adapter. It simulates rigid copies of one object under an applied wrench, in
// contact with static geometry, and nothing more: it knows no impedance, no
// belief, no planner.
//
// Shape (model/workspace split): the engine object is the immutable model
// (geometry, object, time step), shared by threads; `make_world(n)` makes a
// mutable world with `n` independent copies of the object (bodies), one per
// particle, which touch the environment but never each other. Each thread
// owns its worlds.
//
// Semantic contract:
//  - The object frame is at the object's centre of mass, along its principal
//    axes; `body_inertia()` gives mass (kg) and principal inertia (kg m²) of
//    the driven body (object plus the robot's apparent inertia, see
//    docs/design.md).
//  - `reset_body(k, pose, twist)` restores body k exactly (clearing contact
//    caches): what follows depends only on the values given, bit for bit.
//  - `apply_wrench(k, w)`: world-frame force and torque about the body origin,
//    held during the next `step()`.
//  - `step()` advances every enabled body by `time_step()` seconds. A body's
//    result does not depend on the other bodies in the world.
//  - Locked DoFs (the scene's projection) stay exactly at their reset values. The spin
//    locked in 5 DoF is about world z (Bullet's angular factor) or about the
//    object's own axis (Simbody's FreeLine); the two agree to first order in
//    the tilt, which stays small in assembly.
//  - `penetration_depth(k)`: the deepest overlap of body k with the
//    environment (m), 0 when apart.
//  - The assembly model takes the engine by value and keeps one world per
//    chunk of particles in a vector: both must be movable.

#include "aobest/assembly/particle_traits.hpp"
#include "aobest/geometry/pose.hpp"
#include "aobest/geometry/rigid_inertia.hpp"

#include <concepts>
#include <cstddef>
#include <string>
#include <vector>

namespace aobest {

template <class E>
concept ContactEngine = std::move_constructible<E> && std::movable<typename E::world_type> && requires(const E& engine, typename E::world_type& world, std::size_t body, const Pose& pose,
                                 const Twist& twist, const Wrench& wrench, bool enabled) {
    { engine.make_world(body) } -> std::same_as<typename E::world_type>;
    { engine.time_step() } -> std::convertible_to<double>;
    { engine.body_inertia() } -> std::convertible_to<RigidInertia>;
    { world.reset_body(body, pose, twist) } -> std::same_as<void>;
    { world.body_pose(body) } -> std::convertible_to<Pose>;
    { world.body_twist(body) } -> std::convertible_to<Twist>;
    { world.apply_wrench(body, wrench) } -> std::same_as<void>;
    { world.set_enabled(body, enabled) } -> std::same_as<void>;
    { world.step() } -> std::same_as<void>;
    { world.penetration_depth(body) } -> std::convertible_to<double>;
};

/// Refinement for model uncertainty: bodies with contact parameters of their
/// own (assembly/particle_traits.hpp). `world.set_material(k, m)` holds for
/// body k until the next call (a reset keeps it), with the scene's value for
/// each parameter m leaves unset. `engine.check_material(m, field)` refuses,
/// naming `field`, a material the engine cannot give (a negative friction; a
/// stiffness where the contact model has none).
template <class E>
concept MaterialEngine =
    ContactEngine<E> && requires(const E& engine, typename E::world_type& world, std::size_t body,
                                 const ContactMaterial& material, const std::string& field) {
        { world.set_material(body, material) } -> std::same_as<void>;
        { engine.check_material(material, field) } -> std::same_as<void>;
    };

/// One point where a body touches the environment, as the engine reports it
/// (`ContactReportingEngine`). World frame, metres.
struct ContactPoint {
    Vector3 position_m = Vector3::Zero();
    Vector3 normal = Vector3::UnitZ();  ///< unit, from the environment into the body: the way it pushes the body
    double normal_force_N = 0.0;        ///< >= 0, along `normal`
    double depth_m = 0.0;               ///< overlap there (or the compliant layer's compression), >= 0
};

/// Refinement for looking at contact (the plan page draws it; planning
/// never asks): `world.contacts(k, out)` replaces `out` with body k's
/// current contact points with the environment.
///
/// Semantic contract:
///  - "Current" is the engine's own: the contacts the last `step()` acted on
///    (Bullet: its manifolds, found at the step's start pose, and the
///    impulse its solver applied over the step divided by the step), or
///    those of the body's state as it is now (a compliant or penalty
///    contact: its force at the current pose and twist). After
///    `reset_body(k, …)`, an engine of the first kind reports none until
///    the next step.
///  - Only points where the body touches the environment in the engine's
///    sense (overlapping, or carrying a force); none when it is apart from
///    the environment, and none for a disabled body.
///  - A query: the simulation that follows is bit for bit the same whether
///    or not, and how often, contacts were asked for. The order of the
///    points is deterministic; how many there are per touching pair is the
///    engine's (Bullet: up to 4 per manifold; Simbody: one resultant per
///    pair of surfaces, at its centre of pressure; the analytic engine: one
///    per penetrating corner).
///  - `out`'s storage is reused: the call allocates only when a body has
///    more points than `out` ever held.
template <class E>
concept ContactReportingEngine =
    ContactEngine<E> &&
    requires(const typename E::world_type& world, std::size_t body, std::vector<ContactPoint>& out) {
        { world.contacts(body, out) } -> std::same_as<void>;
    };

}  // namespace aobest
