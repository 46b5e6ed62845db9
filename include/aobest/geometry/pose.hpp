#pragma once
// Rigid poses, twists and wrenches in SE(3), all expressed in the world frame.
//
// Conventions used throughout aobest:
//  - `Pose` maps body coordinates to world coordinates: p_world = position + orientation * p_body.
//  - `Twist` = [v; w]: v is the linear velocity of the frame's origin, w the
//    angular velocity, both in world coordinates (m/s, rad/s).
//  - `Wrench` = [f; tau]: force (N) and torque about the frame's origin (N m), world coordinates.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace aobest {

using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Twist = Vector6;
using Wrench = Vector6;

struct Pose {
    Vector3 position = Vector3::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

    [[nodiscard]] static Pose identity() { return {}; }
};

/// a ∘ b: the pose of frame b given in frame a, seen from the world.
[[nodiscard]] inline Pose compose(const Pose& a, const Pose& b) {
    return {(a.position + a.orientation * b.position).eval(), (a.orientation * b.orientation).normalized()};
}

[[nodiscard]] inline Pose inverse(const Pose& a) {
    const Eigen::Quaterniond q = a.orientation.conjugate();
    return {(-(q * a.position)).eval(), q};
}

/// Rotation vector (axis times angle, |angle| <= pi) of a unit quaternion: the
/// logarithm of SO(3). Written out rather than through AngleAxis so the small-
/// angle branch is smooth and the result is the same on every platform.
[[nodiscard]] inline Vector3 rotation_log(const Eigen::Quaterniond& q_in) {
    Eigen::Quaterniond q = q_in;
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // shortest rotation
    const Vector3 v = q.vec();
    const double s = v.norm();
    if (s < 1e-12) return (2.0 * v).eval();  // angle/sin(angle/2) -> 2
    const double angle = 2.0 * std::atan2(s, q.w());
    return (v * (angle / s)).eval();
}

/// Exponential of SO(3): the unit quaternion of the rotation vector `r`.
[[nodiscard]] inline Eigen::Quaterniond rotation_exp(const Vector3& r) {
    const double angle = r.norm();
    if (angle < 1e-12) {
        Eigen::Quaterniond q(1.0, 0.5 * r.x(), 0.5 * r.y(), 0.5 * r.z());
        return q.normalized();
    }
    const double half = 0.5 * angle;
    const Vector3 axis = r / angle;
    const double s = std::sin(half);
    return {std::cos(half), s * axis.x(), s * axis.y(), s * axis.z()};
}

/// Rotation about the world y axis by `angle` rad (the planar 3-DoF rotation).
[[nodiscard]] inline Eigen::Quaterniond rotation_about_y(double angle) {
    return {std::cos(0.5 * angle), 0.0, std::sin(0.5 * angle), 0.0};
}

/// Pose distance used by goal tests: sqrt(|dp|^2 + (rotation_length * |dθ|)^2),
/// where `rotation_length_m` converts an angle into a length (m/rad).
[[nodiscard]] inline double pose_distance(const Pose& a, const Pose& b, double rotation_length_m) {
    const double dp = (a.position - b.position).norm();
    const double dr = rotation_log(a.orientation.conjugate() * b.orientation).norm() * rotation_length_m;
    return std::sqrt(dp * dp + dr * dr);
}

}  // namespace aobest
