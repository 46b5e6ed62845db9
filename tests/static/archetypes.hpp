#pragma once
// Minimal archetypes: the smallest types that model each concept, and copies
// each missing exactly one requirement. Used by the static checks and the
// compile-fail tests.

#include "aobest/aobest.hpp"

namespace aobest::archetype {

struct Belief {
    using projection_type = Eigen::Matrix<double, 2, 1>;
    [[nodiscard]] std::size_t particle_count() const { return 1; }
    [[nodiscard]] std::size_t alive_count() const { return 1; }
    [[nodiscard]] projection_type projection() const { return projection_type::Zero(); }
};

struct BeliefWithoutProjection {
    using projection_type = Eigen::Matrix<double, 2, 1>;
    [[nodiscard]] std::size_t particle_count() const { return 1; }
    [[nodiscard]] std::size_t alive_count() const { return 1; }
};

/// A belief the planner could not make a child in.
struct BeliefWithoutDefault : Belief {
    explicit BeliefWithoutDefault(int) {}
};

struct Control {};

struct Dynamics {
    using belief_type = Belief;
    using control_type = Control;
    struct workspace_type {};
    [[nodiscard]] workspace_type make_workspace() const { return {}; }
    SegmentOutcome propagate(const Belief&, const Control&, Belief&, workspace_type&) const { return {}; }
    [[nodiscard]] double duration(const Control&) const { return 0.1; }
};

/// Everything of `Dynamics` but `propagate`.
struct DynamicsWithoutPropagate {
    using belief_type = Belief;
    using control_type = Control;
    struct workspace_type {};
    [[nodiscard]] workspace_type make_workspace() const { return {}; }
    [[nodiscard]] double duration(const Control&) const { return 0.1; }
};

/// A workspace that cannot be moved into the planner's vector.
struct DynamicsWithImmovableWorkspace : Dynamics {
    struct workspace_type {
        workspace_type() = default;
        workspace_type(workspace_type&&) = delete;
    };
    [[nodiscard]] workspace_type make_workspace() const { return {}; }
    SegmentOutcome propagate(const Belief&, const Control&, Belief&, workspace_type&) const { return {}; }
};

/// `propagate` returning the wrong type.
struct DynamicsWithWrongPropagate : Dynamics {
    double propagate(const Belief&, const Control&, Belief&, workspace_type&) const { return 0.0; }
};

struct Goal {
    [[nodiscard]] bool contains(const Belief&) const { return false; }
};

struct Sampler {
    [[nodiscard]] Control sample(const Belief&, Rng&) const { return {}; }
};

struct SamplerReturningWrongControl {
    [[nodiscard]] int sample(const Belief&, Rng&) const { return 0; }
};

struct Cells {
    void insert(std::size_t, const Belief::projection_type&, double) {}
    [[nodiscard]] std::size_t sample(Rng&) const { return 0; }
    void clear() {}
    void set_cost_cell_size(double) {}
};

struct CellsWithoutCostAxis {
    void insert(std::size_t, const Belief::projection_type&, double) {}
    [[nodiscard]] std::size_t sample(Rng&) const { return 0; }
    void clear() {}
};

struct Sample {};

struct Cost {
    [[nodiscard]] double particle_rate(const Sample&) const { return 0.0; }
    [[nodiscard]] double time_rate() const { return 1.0; }
};

struct CostWithoutTimeRate {
    [[nodiscard]] double particle_rate(const Sample&) const { return 0.0; }
};

struct World {
    void reset_body(std::size_t, const Pose&, const Twist&) {}
    [[nodiscard]] Pose body_pose(std::size_t) const { return {}; }
    [[nodiscard]] Twist body_twist(std::size_t) const { return Twist::Zero(); }
    void apply_wrench(std::size_t, const Wrench&) {}
    void set_enabled(std::size_t, bool) {}
    void step() {}
    [[nodiscard]] double penetration_depth(std::size_t) const { return 0.0; }
};

/// A world that reports its bodies' contact points (ContactReportingEngine).
struct WorldWithContacts : World {
    void contacts(std::size_t, std::vector<ContactPoint>& out) const { out.clear(); }
};

/// Contacts returned by value: the refinement fills the caller's storage instead.
struct WorldReturningContacts : World {
    [[nodiscard]] std::vector<ContactPoint> contacts(std::size_t) const { return {}; }
};

/// Contacts that only a mutable world reports: the refinement is a query.
struct WorldWithMutatingContacts : World {
    void contacts(std::size_t, std::vector<ContactPoint>& out) { out.clear(); }
};

/// A world that cannot be moved into the model's vector of worlds.
struct ImmovableWorld : World {
    ImmovableWorld() = default;
    ImmovableWorld(ImmovableWorld&&) = delete;
};

struct WorldWithoutStep {
    void reset_body(std::size_t, const Pose&, const Twist&) {}
    [[nodiscard]] Pose body_pose(std::size_t) const { return {}; }
    [[nodiscard]] Twist body_twist(std::size_t) const { return Twist::Zero(); }
    void apply_wrench(std::size_t, const Wrench&) {}
    void set_enabled(std::size_t, bool) {}
    [[nodiscard]] double penetration_depth(std::size_t) const { return 0.0; }
};

/// Contacts without the rest of a world: not an engine's at all.
struct ContactsWithoutStep : WorldWithoutStep {
    void contacts(std::size_t, std::vector<ContactPoint>& out) const { out.clear(); }
};

template <class W>
struct EngineOf {
    using world_type = W;
    [[nodiscard]] W make_world(std::size_t) const { return {}; }
    [[nodiscard]] double time_step() const { return 0.001; }
    [[nodiscard]] RigidInertia body_inertia() const { return {}; }
};

/// An engine that cannot be moved into the assembly model.
struct ImmovableEngine : EngineOf<World> {
    ImmovableEngine() = default;
    ImmovableEngine(ImmovableEngine&&) = delete;
};

/// What AO-x reads of a plan, and a plan without its timing.
struct Plan {
    [[nodiscard]] bool solved() const { return false; }
    double cost = 0.0;
    double elapsed_s = 0.0;
    std::size_t iterations = 0;
    std::size_t nodes = 0;
};
struct PlanWithoutTiming {
    [[nodiscard]] bool solved() const { return false; }
    double cost = 0.0;
};

template <class PlanT>
struct PlannerOf {
    using plan_type = PlanT;
    PlanT plan(Termination&, double) { return {}; }
    void prune_above(double) {}
    void restart() {}
    [[nodiscard]] std::size_t iterations() const { return 0; }
};

}  // namespace aobest::archetype
