#pragma once
// The Cartesian impedance of the paper (Eq. 1 and Eq. 6) on SE(3):
//
//   h = K_P (x_F ⊖ x_d) + K_D (ẋ_F - ẋ_d)
//
// acting between a particle's controlled frame F (its object seen through its
// own grasp, see particle_belief.hpp) and the shared set point d.
//
// Rotational error: the rotation vector e_R = log(R_F R_dᵀ), in world
// coordinates. It is the geometrically consistent choice for an isotropic
// rotational spring (Caccavale et al.'s reference in the paper): the torque
// K_R e_R is independent of the world frame, derives from the potential
// ½ K_R |e_R|², and is exactly linear in the angle for rotations about one
// axis, so the planar 3-DoF case is an exact linear spring. (The quaternion
// vector part sin(θ/2) agrees to second order but softens at large angles.)
//
// Damping: aperiodic (critical) for the driven body's inertia,
// D = 2 ζ sqrt(K m) in translation and, per principal axis k,
// D_k = 2 ζ sqrt(K_R I_k) in rotation (ζ = 1 by default).
//
// The wrench on the body is -h applied at F, i.e. at the body origin:
// force -h_f and torque -h_τ + (p_F - p_o) × (-h_f).

#include "aobest/assembly/contact_engine.hpp"
#include "aobest/assembly/particle_belief.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/pose.hpp"

#include <algorithm>
#include <cmath>

namespace aobest {

struct ImpedanceParams {
    double translational_stiffness_N_per_m = 1000.0;  ///< K_P, translation (paper: 1000 N/m)
    double rotational_stiffness_Nm_per_rad = 60.0;    ///< K_P, rotation (paper: 60 N m/rad)
    double damping_ratio = 1.0;                       ///< ζ; 1 = aperiodic (paper)

    void validate() const {
        require_positive("impedance.translational_stiffness_N_per_m", translational_stiffness_N_per_m);
        require_positive("impedance.rotational_stiffness_Nm_per_rad", rotational_stiffness_Nm_per_rad);
        require_positive("impedance.damping_ratio", damping_ratio);
    }
};

/// The robot's apparent (Cartesian) inertia at the end effector. The part
/// rides on the robot, so the body the impedance drives is part plus robot;
/// lumping the robot's apparent inertia at the part's centre of mass is the
/// model aobest uses (docs/design.md): it is what makes an explicit spring
/// force stable at a 1 ms step (for a 0.1 kg peg alone the rotational spring
/// would ring at ~6000 rad/s), and its stiffness under load
/// is then exactly the nominal one.
struct ApparentInertia {
    double mass_kg = 1.0;          ///< >= 0
    double inertia_kgm2 = 0.01;    ///< >= 0, isotropic

    void validate() const {
        require_non_negative("apparent_inertia.mass_kg", mass_kg);
        require_non_negative("apparent_inertia.inertia_kgm2", inertia_kgm2);
    }
};

/// The driven body: the part's inertia plus the robot's apparent inertia.
[[nodiscard]] inline RigidInertia driven_body(const RigidInertia& part, const ApparentInertia& robot) {
    robot.validate();
    return {part.mass_kg + robot.mass_kg, (part.principal_inertia_kgm2.array() + robot.inertia_kgm2).matrix()};
}

/// Mass properties of a solid box of full edge lengths `size` (m).
[[nodiscard]] inline RigidInertia solid_box(double mass_kg, const Vector3& size) {
    const Vector3 s2 = size.cwiseProduct(size);
    return {mass_kg, Vector3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()) * (mass_kg / 12.0)};
}

/// The wrench limit of the paper (Sec. VI): a particle whose |force| or
/// |torque| of h exceeds these is removed.
struct WrenchLimits {
    double max_force_N = 30.0;
    double max_torque_Nm = 3.0;

    void validate() const {
        require_positive("limits.max_force_N", max_force_N);
        require_positive("limits.max_torque_Nm", max_torque_Nm);
    }

    [[nodiscard]] bool exceeded(const Wrench& h) const noexcept {
        return h.head<3>().norm() > max_force_N || h.tail<3>().norm() > max_torque_Nm;
    }
};

/// The largest |force| and |torque| of h a particle has met. A motion broke
/// the limit at some instant exactly when its peaks break it:
/// `limits.exceeded(h(t))` for some t ⇔ `peak.exceeds(limits)`.
struct WrenchPeak {
    double force_N = 0.0;
    double torque_Nm = 0.0;

    void take(const Wrench& h) noexcept {
        force_N = std::max(force_N, h.head<3>().norm());
        torque_Nm = std::max(torque_Nm, h.tail<3>().norm());
    }
    [[nodiscard]] bool exceeds(const WrenchLimits& limits) const noexcept {
        return force_N > limits.max_force_N || torque_Nm > limits.max_torque_Nm;
    }
};

/// What the model reports to the cost per particle and instant (the
/// `Sample` of `CostFunction<C, ImpedanceSample>`): any cost of an
/// impedance-driven part sees this, not only the spring work.
struct ImpedanceSample {
    Wrench wrench = Wrench::Zero();        ///< h of Eq. 1 [N; N m], world frame
    Twist frame_twist = Twist::Zero();     ///< ẋ of the controlled frame [m/s; rad/s]
};

/// h and the controlled frame's twist (for the cost), plus the lever from the
/// body origin to the controlled frame (for the body wrench).
struct ImpedanceEvaluation {
    ImpedanceSample sample;
    Vector3 lever = Vector3::Zero();
};

class Impedance {
public:
    Impedance(const ImpedanceParams& params, const RigidInertia& body) : params_(params) {
        params.validate();
        require_positive("body.mass_kg", body.mass_kg);
        require_finite_entries("body.principal_inertia_kgm2", body.principal_inertia_kgm2);
        for (int k = 0; k < 3; ++k)
            require_positive("body.principal_inertia_kgm2[" + std::to_string(k) + "]", body.principal_inertia_kgm2[k]);
        const double z2 = 2.0 * params.damping_ratio;
        translational_damping_ = z2 * std::sqrt(params.translational_stiffness_N_per_m * body.mass_kg);
        for (int k = 0; k < 3; ++k)
            rotational_damping_body_[k] =
                z2 * std::sqrt(params.rotational_stiffness_Nm_per_rad * body.principal_inertia_kgm2[k]);
    }

    /// h of Eq. 6 for one particle of grasp error `grasp_error`, with the
    /// twist of its controlled frame.
    [[nodiscard]] ImpedanceEvaluation evaluate(const Particle& particle, const Pose& grasp_error,
                                               const SetPoint& set_point) const {
        const Pose frame = controlled_frame(particle, grasp_error);
        ImpedanceEvaluation out;
        out.lever = frame.position - particle.pose.position;
        const Vector3 omega = particle.twist.tail<3>();
        ImpedanceSample& s = out.sample;
        s.frame_twist << particle.twist.head<3>() + omega.cross(out.lever), omega;

        const Vector3 position_error = frame.position - set_point.pose.position;
        const Vector3 rotation_error = rotation_log(frame.orientation * set_point.pose.orientation.conjugate());
        const Twist twist_error = s.frame_twist - set_point.twist;

        // Rotational damping along the body's principal axes, expressed in the world.
        const Eigen::Matrix3d r = particle.pose.orientation.toRotationMatrix();
        const Vector3 damped_rotation =
            r * rotational_damping_body_.cwiseProduct(r.transpose() * twist_error.tail<3>());

        s.wrench << params_.translational_stiffness_N_per_m * position_error +
                        translational_damping_ * twist_error.head<3>(),
            params_.rotational_stiffness_Nm_per_rad * rotation_error + damped_rotation;
        return out;
    }

    /// The wrench -h seen at the body origin (what the engine applies).
    [[nodiscard]] static Wrench body_wrench(const ImpedanceEvaluation& e) {
        const Wrench& h = e.sample.wrench;
        const Vector3& lever = e.lever;
        const Vector3 force = -h.head<3>();
        Wrench w;
        w << force, -h.tail<3>() + lever.cross(force);
        return w;
    }

    [[nodiscard]] double translational_damping() const noexcept { return translational_damping_; }
    [[nodiscard]] const Vector3& rotational_damping_body() const noexcept { return rotational_damping_body_; }
    [[nodiscard]] const ImpedanceParams& params() const noexcept { return params_; }

private:
    ImpedanceParams params_;
    double translational_damping_ = 0.0;
    Vector3 rotational_damping_body_ = Vector3::Zero();
};

}  // namespace aobest
