#pragma once
// The known-answer suite: contact experiments whose outcome physics gives,
// run on every backend (doctest template tests, ctest label `known-answer`).
// Each experiment states its value, the tolerance the physics gives and its
// source; an engine's known miss is a figure its fixture declares
// (`Fixture::known_miss`), which the experiment then checks it still
// misses by (so that a fixed engine, or a worse one, fails the test).
//
// Rail's clip (the part of several boxes, from the shipped rail-3d.json) is
// its own template, `aobest_known_answer_rail`, for the engines that take
// the scene; its fixture adds
//   static engine_type from_scene(const SceneFile& file);
//
// A backend's test file defines a fixture type with
//   using engine_type = ...;                        // a ContactEngine
//   static constexpr const char* name = "...";
//   static engine_type planar(const known_answer::PlanarScene& scene);
//       // 3 DoF in the x-z plane: the 10 x 10 x 50 mm, 0.1 kg peg of the
//       // conformance suite (driven body as there) among the scene's
//       // blocks, friction μ = scene.friction between the two
//   static std::optional<known_answer::Miss> known_miss(known_answer::Experiment, double friction);
//       // friction: the experiment's μ (the jamming diagram's cases take
//       // two: 0)
// and applies the suite with TEST_CASE_TEMPLATE_APPLY(aobest_known_answer, ...).
//
// Every experiment is quasi-static: the impedance of the paper (1000 N/m,
// 60 N m/rad, centre at the part's frame) holds the part against the
// blocks with a known load, and the engine's part must do what a rigid part
// with Coulomb friction does.

#include "aobest/aobest.hpp"
#include "aobest/geometry/box.hpp"
#include "aobest/io/scene_file.hpp"
#include "support/whitney.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace aobest::known_answer {

inline constexpr double peg_half_width = 0.005;
inline constexpr double peg_half_length = 0.025;

/// A static block in the x-z plane (3-D engines give it 10 cm in y).
struct Block {
    Vector2 centre = Vector2::Zero();
    Vector2 half_extents = Vector2::Zero();
};

struct PlanarScene {
    std::vector<Block> blocks;
    double friction = 0.3;
};

/// The experiments, for `known_miss`.
enum class Experiment { press, slide, stick, jam, wedge, rail };

/// What an engine is known to give instead of the answer: the figure the
/// experiment measures (its unit the experiment's), within `tolerance`.
struct Miss {
    double figure = 0.0;
    double tolerance = 0.0;
    const char* why = "";
};

/// The peg's driven body: the 0.1 kg part with the robot's apparent inertia.
inline RigidInertia peg_inertia() {
    return driven_body(solid_box(0.1, Vector3(2.0 * peg_half_width, 0.01, 2.0 * peg_half_length)), ApparentInertia{});
}

/// The peg as one box, for the 3-D engines (10 mm in y).
inline Box peg_box() { return {Pose{}, Vector3(peg_half_width, 0.005, peg_half_length)}; }

/// The blocks as boxes `half_depth_y_m` deep either side of the plane, for
/// the 3-D engines.
inline std::vector<Box> blocks_as_boxes(const std::vector<Block>& blocks, double half_depth_y_m) {
    std::vector<Box> boxes;
    for (const Block& b : blocks)
        boxes.push_back({Pose{Vector3(b.centre.x(), 0.0, b.centre.y()), Eigen::Quaterniond::Identity()},
                         Vector3(b.half_extents.x(), half_depth_y_m, b.half_extents.y())});
    return boxes;
}

/// A wide floor whose top is z = 0.
inline Block floor_block() { return {Vector2(0.0, -0.05), Vector2(0.2, 0.05)}; }

/// Peg's slot: walls at x = ±R, top z = 0, 25 mm deep, on a floor.
inline std::vector<Block> slot_blocks(double slot_half_width_m) {
    const double wall = 0.03;
    return {{Vector2(-slot_half_width_m - wall, -0.0125), Vector2(wall, 0.0125)},
            {Vector2(slot_half_width_m + wall, -0.0125), Vector2(wall, 0.0125)},
            {Vector2(0.0, -0.03), Vector2(slot_half_width_m + 2.0 * wall, 0.005)}};
}

inline Pose planar_pose(const Vector2& centre, double tilt_rad) {
    return {Vector3(centre.x(), 0.0, centre.y()), rotation_about_y(tilt_rad)};
}

template <class Fixture>
AssemblyDynamics<typename Fixture::engine_type> dynamics(const PlanarScene& scene, const ImpedanceParams& gains = {}) {
    AssemblyParams params;
    params.impedance = gains;
    return {Fixture::planar(scene), params};
}

/// Whitney's diagram is drawn for a given load; the paper's impedance is so
/// stiff in rotation (60 N m/rad: 0.05 N m, a unit r F_z of the diagram
/// here, per milliradian) that the load would change with the peg's first
/// tilt. Softened, with the set point far off, it is a load: 1 mm of travel
/// changes the force by 0.1 N, 10 mrad of tilt the torque by 5 mN m.
inline ImpedanceParams soft_gains() {
    ImpedanceParams g;
    g.translational_stiffness_N_per_m = 100.0;
    g.rotational_stiffness_Nm_per_rad = 0.5;
    return g;
}

/// One particle at `pose`, at rest, under a set point that applies the load
/// (force at the part's frame, torque about y) through the impedance there.
inline ParticleBelief loaded(const Pose& pose, const Vector2& force_N, double torque_Nm,
                             const ImpedanceParams& gains = {}) {
    ParticleBelief b;
    b.set_point.pose.position =
        pose.position + Vector3(force_N.x(), 0.0, force_N.y()) / gains.translational_stiffness_N_per_m;
    b.set_point.pose.orientation =
        rotation_about_y(torque_Nm / gains.rotational_stiffness_Nm_per_rad) * pose.orientation;
    Particle p;
    p.pose = pose;
    b.particles.push_back(p);
    return b;
}

/// Holds the set point for `seconds` (0.1 s segments); the last segment's
/// per-step trace is kept in `ws` when asked.
template <class Dynamics>
ParticleBelief hold(const Dynamics& dyn, ParticleBelief b, double seconds, typename Dynamics::Workspace& ws) {
    ParticleBelief next;
    for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.1)); ++k) {
        dyn.propagate(b, SetPointRamp{Twist::Zero(), 0.1}, next, ws);
        std::swap(b, next);
        REQUIRE(b.particles[0].alive);
    }
    return b;
}

/// The figure against the answer: within `tolerance` of it, or, for an
/// engine with a known miss, within the miss's tolerance of its figure.
template <class Fixture>
void check_figure(Experiment e, double friction, const char* what, double figure, double answer, double tolerance) {
    const std::optional<Miss> miss = Fixture::known_miss(e, friction);
    std::printf("known-answer %-8s %-52s %12.5g  answer %10.4g ± %-8.3g%s%s\n", Fixture::name, what, figure, answer,
                tolerance, miss ? "  known miss: " : "", miss ? miss->why : "");
    if (miss) {
        CHECK(std::abs(figure - miss->figure) <= miss->tolerance);
        CHECK(std::abs(figure - answer) > tolerance);  // still a miss: else drop it
    } else {
        CHECK(std::abs(figure - answer) <= tolerance);
    }
}

/// Where the part's four corners (in the x-z plane) moved, the largest.
inline double largest_corner_motion(const Pose& from, const Pose& to) {
    double worst = 0.0;
    for (const double sx : {-1.0, 1.0})
        for (const double sz : {-1.0, 1.0}) {
            const Vector3 corner(sx * peg_half_width, 0.0, sz * peg_half_length);
            const Vector3 moved = (to.position + to.orientation * corner) - (from.position + from.orientation * corner);
            worst = std::max(worst, moved.norm());
        }
    return worst;
}

/// What a loaded peg did over a hold: how far it travelled, and how far it
/// still moved over the hold's second half (after the load's onset, which
/// a compliant contact takes some milliseconds to meet, has settled).
struct Motion {
    double travel_m = 0.0, late_m = 0.0;
};

/// Slid in: a corner travelled more than 2 mm; held: it came to rest (under
/// 0.05 mm over the second half); else crept.
enum class Outcome { held, crept, moved };
inline Outcome outcome_of(const Motion& m) {
    return m.travel_m > 2e-3 ? Outcome::moved : m.late_m < 5e-5 ? Outcome::held : Outcome::crept;
}

template <class Dynamics>
Motion hold_and_watch(const Dynamics& dyn, const ParticleBelief& start, double seconds,
                      typename Dynamics::Workspace& ws) {
    const ParticleBelief half = hold(dyn, start, seconds / 2.0, ws);
    const ParticleBelief end = hold(dyn, half, seconds / 2.0, ws);
    return {largest_corner_motion(start.particles[0].pose, end.particles[0].pose),
            largest_corner_motion(half.particles[0].pose, end.particles[0].pose)};
}

/// A two-point contact case of Whitney's diagram and what the engine did.
struct JamCase {
    double friction, depth_m, force_x_N, torque_margin;  ///< margin: τ − the diagram's end, in r F_z
    bool predicted_held = false;
    Motion motion;
};

/// A pose in the x-z plane: the part frame at (x, z), turned `tilt_rad` about y.
inline Pose pose_xz(double x, double z, double tilt_rad) { return {Vector3(x, 0.0, z), rotation_about_y(tilt_rad)}; }

/// Carries the set point, at rest, to `to` in `seconds` and brings it to
/// rest there: a 0.05 s ramp up to the speed that covers the way, that speed,
/// a 0.05 s ramp down (x, z and the tilt about y; the set point's way is
/// straight, its turn uniform).
template <class Dynamics>
ParticleBelief carry(const Dynamics& dyn, ParticleBelief b, const Pose& to, double seconds,
                     typename Dynamics::Workspace& ws) {
    constexpr double ramp_s = 0.05;
    Twist speed = Twist::Zero();
    speed.head<3>() = (to.position - b.set_point.pose.position) / (seconds - ramp_s);
    speed.tail<3>() = rotation_log(to.orientation * b.set_point.pose.orientation.inverse()) / (seconds - ramp_s);
    ParticleBelief next;
    for (const SetPointRamp& u : {SetPointRamp{speed, ramp_s}, SetPointRamp{speed, seconds - 2.0 * ramp_s},
                                  SetPointRamp{Twist::Zero(), ramp_s}}) {
        dyn.propagate(b, u, next, ws);
        std::swap(b, next);
        REQUIRE(b.particles[0].alive);
    }
    return b;
}

/// Rail's geometry as the clip uses it, from the scene file: the +x lip's
/// outer top edge (world x-z), which the fixed hook's notch closes on, and
/// that corner of the notch in the part frame (the hook's inner face, the
/// body's bottom face): at the seat the two coincide.
struct RailClip {
    Vector2 lip_edge, notch_corner;

    explicit RailClip(const SceneFile& file) {
        // rail-3d.json: part boxes 0 the body, 1 the hook; environment box 4 the +x lip.
        const Box& body = file.part.at(0);
        const Box& hook = file.part.at(1);
        const Box& lip = file.environment.at(4);
        lip_edge = {lip.pose.position.x() + lip.half_extents.x(), lip.pose.position.z() + lip.half_extents.z()};
        notch_corner = {hook.pose.position.x() - hook.half_extents.x(), body.pose.position.z() - body.half_extents.z()};
    }

    /// The part frame with the notch's corner on the lip's edge, turned `tilt_rad`.
    [[nodiscard]] Pose hooked(double tilt_rad) const {
        const double c = std::cos(tilt_rad), s = std::sin(tilt_rad);
        // rotation_about_y: part x -> (c, -s) in world x-z, part z -> (s, c).
        const Vector2 turned(c * notch_corner.x() + s * notch_corner.y(), -s * notch_corner.x() + c * notch_corner.y());
        const Vector2 centre = lip_edge - turned;
        return pose_xz(centre.x(), centre.y(), tilt_rad);
    }
};

}  // namespace aobest::known_answer

TEST_CASE_TEMPLATE_DEFINE("known answers: Rail", Fixture, aobest_known_answer_rail) {
    using namespace aobest;
    using namespace aobest::known_answer;
    // A device clips onto a top-hat rail (IEC/EN 60715) by catching one lip
    // with its fixed hook and turning about that lip until it lies flat on
    // both. For the nominal grasp (the part where the set point says) the
    // set point does that, slowly (quasi-static) and under the scene's own
    // impedance and wrench limits: from the start (tilted 0.1 rad) to 3 mm
    // beside the hooked pose, the notch below the lip; in under the lip;
    // flat about the lip's edge in steps of 0.01 rad (each step a straight
    // leg between poses on the arc: 0.5 µm off it); 0.5 mm into the seat;
    // held 0.5 s. The answer: the fuse seated, inside the goal ball (1 mm)
    // and at rest.
    const SceneFile file = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/rail-3d.json");
    const RailClip clip(file);
    const auto dyn = make_dynamics(Fixture::from_scene(file), file.task);
    auto ws = dyn.make_workspace();
    const double start_tilt = rotation_log(file.task.start.orientation).y();
    ParticleBelief b = nominal_start_belief(file.task.start);
    Pose beside = clip.hooked(start_tilt);
    beside.position.x() += 0.003;
    b = carry(dyn, b, beside, 1.0, ws);
    b = carry(dyn, b, clip.hooked(start_tilt), 0.5, ws);
    const int turns = static_cast<int>(std::lround(start_tilt / 0.01));
    for (int k = 1; k <= turns; ++k) b = carry(dyn, b, clip.hooked(start_tilt * (1.0 - double(k) / turns)), 0.3, ws);
    Pose pressed = file.task.goal.goal;
    pressed.position.z() -= 0.0005;
    b = carry(dyn, b, pressed, 0.3, ws);
    b = hold(dyn, b, 0.5, ws);
    const Particle& fuse = b.particles[0];
    const GoalBallParams& goal = file.task.goal;
    const double off_m = pose_distance(fuse.pose, goal.goal, goal.rotation_length_m);
    std::printf("known-answer %-8s rail: seated at x %+.3f mm, z %+.3f mm, tilt %+.4f rad from the goal; %s\n",
                Fixture::name, 1e3 * (fuse.pose.position.x() - goal.goal.position.x()),
                1e3 * (fuse.pose.position.z() - goal.goal.position.z()), rotation_log(fuse.pose.orientation).y(),
                ParticleGoalBall(goal).contains(b) ? "in the goal, at rest" : "NOT in the goal at rest");
    check_figure<Fixture>(Experiment::rail, 0.0, "rail: hook, turn flat: distance to the goal (m)", off_m, 0.0,
                          goal.radius_m);
}

TEST_CASE_TEMPLATE_DEFINE("known answers", Fixture, aobest_known_answer) {
    using namespace aobest;
    using namespace aobest::known_answer;
    const ImpedanceParams gains;
    const double K = gains.translational_stiffness_N_per_m;

    SUBCASE("a part pressed onto a plane carries the spring's force at rest (statics: 2 %)") {
        const PlanarScene scene{{floor_block()}, 0.3};
        const auto dyn = dynamics<Fixture>(scene);
        const Pose resting = planar_pose(Vector2(0.0, peg_half_length), 0.0);
        auto ws = dyn.make_workspace();
        const ParticleBelief b = hold(dyn, loaded(resting, Vector2(0.0, -15.0), 0.0), 0.9, ws);
        ws.trace_contacts_at({100});
        const ParticleBelief last = hold(dyn, b, 0.1, ws);
        double carried_N = 0.0;
        for (const ContactPoint& c : ws.traced_contacts(0, 0)) carried_N += c.normal_force_N * c.normal.z();
        const double spring_N = K * (last.particles[0].pose.position.z() - last.set_point.pose.position.z());
        check_figure<Fixture>(Experiment::press, 0.3, "press: contact force / spring force at rest", carried_N / spring_N,
                              1.0, 0.02);
    }

    SUBCASE("a part dragged at constant speed pulls μ N; below μ N it sticks (Coulomb: 5 %)") {
        for (const double mu : {0.2, 0.5}) {
            const PlanarScene scene{{floor_block()}, mu};
            const auto dyn = dynamics<Fixture>(scene);
            const Pose resting = planar_pose(Vector2(0.0, peg_half_length), 0.0);
            auto ws = dyn.make_workspace();
            const ParticleBelief pressed = hold(dyn, loaded(resting, Vector2(0.0, -10.0), 0.0), 0.3, ws);

            // Slide: 20 mm/s for 0.6 s; the spring's lag over the last 0.3 s.
            Twist along = Twist::Zero();
            along[0] = 0.02;
            ParticleBelief b = pressed, next;
            double tangential = 0.0, normal = 0.0;
            ws.trace_steps(true);
            for (int k = 0; k < 6; ++k) {
                dyn.propagate(b, SetPointRamp{along, 0.1}, next, ws);
                std::swap(b, next);
                REQUIRE(b.particles[0].alive);
                if (k < 3) continue;
                for (const StepTrace& s : ws.trace()) {
                    tangential += s.wrench.x();
                    normal += s.wrench.z();
                }
            }
            ws.trace_steps(false);
            char what[64];
            std::snprintf(what, sizeof what, "slide at mu = %.1f: spring pull / (mu N)", mu);
            check_figure<Fixture>(Experiment::slide, mu, what, std::abs(tangential / (mu * normal)), 1.0, 0.05);

            // Stick: the set point steps 0.8 μ N / K along x and holds 0.5 s.
            ParticleBelief pulled = pressed;
            const double press_N = K * (pressed.particles[0].pose.position.z() - pressed.set_point.pose.position.z());
            pulled.set_point.pose.position.x() += 0.8 * mu * press_N / K;
            const ParticleBelief after = hold(dyn, pulled, 0.5, ws);
            std::snprintf(what, sizeof what, "stick at mu = %.1f, 0.8 mu N: slip (mm)", mu);
            check_figure<Fixture>(Experiment::stick, mu, what,
                                  1e3 * (after.particles[0].pose.position.x() - pressed.particles[0].pose.position.x()),
                                  0.0, 0.05);
        }
    }

    SUBCASE("Whitney's jamming diagram: a peg in two-point contact stays exactly when the contacts hold its load") {
        // Peg's strict fit (10 mm in 10.5 mm). Each case loads the peg in
        // two-point contact (through `soft_gains`) with 10 N down, a lateral
        // force and a torque a margin of 0.5 or 2 r F_z to either side of the
        // diagram's end (`held_torques`), and holds the set point 0.4 s. A
        // rigid part with Coulomb friction slides in (a corner travels > 2 mm)
        // outside the held interval and comes to rest inside (`outcome_of`);
        // the score is the share of cases where the engine agrees.
        const PegInSlot geometry;
        const double push_N = 10.0, unit_Nm = geometry.peg_half_width_m * push_N;
        const ImpedanceParams soft = soft_gains();
        std::vector<JamCase> cases;
        for (const double mu : {0.2, 0.5}) {
            PlanarScene scene{slot_blocks(geometry.slot_half_width_m), mu};
            const auto dyn = dynamics<Fixture>(scene, soft);
            auto ws = dyn.make_workspace();
            for (const double depth : {0.006, 0.01, 0.02}) {
                const TwoPointContact contact = two_point_contact_at_depth(geometry, depth);
                REQUIRE(contact.insertion_depth_m == doctest::Approx(depth).epsilon(1e-9));
                REQUIRE(!wedges(contact, mu));
                for (const double fx : {-2.0, 0.0, 2.0}) {
                    const Vector2 force(fx, -push_N);
                    const auto held = held_torques(contact, mu, force);
                    REQUIRE(held);
                    REQUIRE(std::isfinite(held->lo));
                    for (const double margin : {-2.0, -0.5, 0.5, 2.0}) {
                        const double torque = held->lo + margin * unit_Nm;
                        const Pose start = planar_pose(contact.centre, contact.tilt_rad);
                        cases.push_back({mu, depth, fx, margin, held->holds(torque),
                                         hold_and_watch(dyn, loaded(start, force, torque, soft), 0.4, ws)});
                    }
                }
            }
        }
        int agree = 0, clear_agree = 0, clear = 0;
        for (const JamCase& c : cases) {
            const Outcome o = outcome_of(c.motion);
            const bool agrees = c.predicted_held ? o == Outcome::held : o == Outcome::moved;
            agree += agrees;
            if (std::abs(c.torque_margin) >= 2.0) {
                ++clear;
                clear_agree += agrees;
            }
            std::printf("known-answer %-8s jam case mu %.1f l %4.1f mm Fx %+4.1f N margin %+4.1f: %-5s travel %8.4f mm, "
                        "late %8.5f mm%s\n",
                        Fixture::name, c.friction, 1e3 * c.depth_m, c.force_x_N, c.torque_margin,
                        c.predicted_held ? "held" : "moves", 1e3 * c.motion.travel_m, 1e3 * c.motion.late_m,
                        agrees ? "" : "  DISAGREES");
        }
        check_figure<Fixture>(Experiment::jam, 0.0, "jamming diagram: share of cases agreeing",
                              double(agree) / double(cases.size()), 1.0, 0.0);
        std::printf("known-answer %-8s jamming diagram, cases 2 r F_z from the end: %d of %d agree\n", Fixture::name,
                    clear_agree, clear);
    }

    SUBCASE("Whitney's wedging: squeezed in two-point contact above l = mu d a peg stays; below, it slides in") {
        // μ = 0.5: μ d = 5 mm (Peg's fit has no two-point contact shallower
        // than √(D² − d²) = 3.2 mm). The peg is squeezed (10 N down, a
        // torque 2 r F_z past the jamming end) for 0.2 s, then pushed with
        // 5 N alone: at l = 4 mm the contacts hold each other (it stays), at
        // 8 mm the push slides it in.
        const PegInSlot geometry;
        const double mu = 0.5;
        const PlanarScene scene{slot_blocks(geometry.slot_half_width_m), mu};
        const ImpedanceParams soft = soft_gains();
        const auto dyn = dynamics<Fixture>(scene, soft);
        auto ws = dyn.make_workspace();
        int agree = 0;
        for (const double depth : {0.004, 0.008}) {
            const TwoPointContact contact = two_point_contact_at_depth(geometry, depth);
            const bool wedged = wedges(contact, mu);
            REQUIRE(contact.insertion_depth_m == doctest::Approx(depth).epsilon(1e-9));
            REQUIRE(wedged == (depth < mu * 2.0 * geometry.peg_half_width_m));
            const Vector2 squeeze_force(0.0, -10.0);
            const auto held = held_torques(contact, mu, squeeze_force);
            REQUIRE(held);
            const double squeeze_Nm =
                (std::isfinite(held->lo) ? held->lo : 0.0) + 2.0 * geometry.peg_half_width_m * 10.0;
            const Pose start = planar_pose(contact.centre, contact.tilt_rad);
            const ParticleBelief squeezed = hold(dyn, loaded(start, squeeze_force, squeeze_Nm, soft), 0.2, ws);
            const Pose at = squeezed.particles[0].pose;
            ParticleBelief pushed = loaded(at, Vector2(0.0, -5.0), 0.0, soft);
            pushed.particles = squeezed.particles;
            const Motion motion = hold_and_watch(dyn, pushed, 0.4, ws);
            const bool agrees = wedged ? outcome_of(motion) == Outcome::held : outcome_of(motion) == Outcome::moved;
            agree += agrees;
            std::printf("known-answer %-8s wedge case l %.1f mm (mu d = %.1f mm): %-6s travel %8.4f mm, late %8.5f mm%s\n",
                        Fixture::name, 1e3 * depth, 1e3 * mu * 2.0 * geometry.peg_half_width_m,
                        wedged ? "stays" : "slides", 1e3 * motion.travel_m, 1e3 * motion.late_m,
                        agrees ? "" : "  DISAGREES");
        }
        check_figure<Fixture>(Experiment::wedge, mu, "wedging: cases agreeing of 2", agree, 2.0, 0.0);
    }
}
