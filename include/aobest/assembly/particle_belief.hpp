#pragma once
// The particle belief of the paper (Sec. V): θ = (p_1 … p_N, x_d, ẋ_d).
// Each particle is the pose and twist of the grasped object, together with
// the grasp error it was drawn with; all particles share ONE set point.
//
// Where the uncertainty lives: the robot knows its own end-effector pose but
// not the grasp. The impedance controller acts on the frame the robot
// *believes* the object to be at, the "controlled frame" F_i = X_o^i ∘ E_i⁻¹,
// where E_i is particle i's grasp error (the true object pose relative to the
// nominally grasped one). In free space every F_i settles on the set point, so
// the objects keep their offsets E_i; only contact collapses the spread.
//
// E_i never changes along a trajectory, so it is not part of a particle's
// state: it lives in the belief's traits (particle_traits.hpp), one table
// that every belief of a tree shares.

#include "aobest/assembly/particle_traits.hpp"
#include "aobest/geometry/pose.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <vector>

namespace aobest {

/// A particle's state: where its object is and how it moves.
struct Particle {
    Pose pose;                     ///< object pose X_o^i
    Twist twist = Twist::Zero();   ///< object twist at its own origin
    bool alive = true;             ///< false once removed by the wrench limit
};

/// The impedance set point shared by all particles: pose x_d and twist ẋ_d of
/// the controlled frame.
struct SetPoint {
    Pose pose;
    Twist twist = Twist::Zero();
};

/// Pose of the frame the impedance controller acts on, for a particle whose
/// grasp error is `grasp_error`.
[[nodiscard]] inline Pose controlled_frame(const Particle& p, const Pose& grasp_error) {
    return compose(p.pose, inverse(grasp_error));
}

class ParticleBelief {
public:
    /// Mean pose of the alive particles as [position; rotation vector]: the
    /// coordinates the cell map discretises (paper, Sec. V, sampleWeighted).
    using projection_type = Vector6;

    std::vector<Particle> particles;
    /// Per particle, its grasp error and contact parameters, shared by every
    /// belief that descends from the same start; null: every particle has
    /// the nominal grasp and the scene's contact (standard EST's belief).
    std::shared_ptr<const std::vector<ParticleTraits>> traits;
    SetPoint set_point;
    double time_s = 0.0;  ///< time since the start of the plan

    /// Particle i's traits (the nominal ones without a table).
    [[nodiscard]] const ParticleTraits& traits_of(std::size_t i) const {
        static const ParticleTraits nominal{};
        return traits ? (*traits)[i] : nominal;
    }
    /// E_i of particle i.
    [[nodiscard]] const Pose& grasp_error(std::size_t i) const { return traits_of(i).grasp_error; }
    /// The frame the impedance controller acts on, for particle i.
    [[nodiscard]] Pose controlled_frame(std::size_t i) const {
        return aobest::controlled_frame(particles[i], grasp_error(i));
    }

    [[nodiscard]] std::size_t particle_count() const noexcept { return particles.size(); }

    [[nodiscard]] std::size_t alive_count() const noexcept {
        std::size_t n = 0;
        for (const auto& p : particles) n += p.alive ? 1U : 0U;
        return n;
    }

    /// Mean pose of the alive particles (all particles when none is alive).
    /// Orientations are averaged as sign-aligned quaternions, exact for
    /// rotations about one axis and accurate to second order otherwise.
    [[nodiscard]] Pose mean_pose() const {
        const bool any_alive = alive_count() > 0;
        Vector3 position = Vector3::Zero();
        Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
        const Eigen::Quaterniond* reference = nullptr;
        std::size_t n = 0;
        for (const auto& p : particles) {
            if (any_alive && !p.alive) continue;
            if (reference == nullptr) reference = &p.pose.orientation;
            position += p.pose.position;
            const double sign = reference->coeffs().dot(p.pose.orientation.coeffs()) < 0.0 ? -1.0 : 1.0;
            q_sum += sign * p.pose.orientation.coeffs();
            ++n;
        }
        if (n == 0) return set_point.pose;
        Eigen::Quaterniond mean;
        mean.coeffs() = q_sum.normalized();
        return {(position / static_cast<double>(n)).eval(), mean};
    }

    /// RMS distance of the alive particles' positions from their mean (m):
    /// the grasp spread that contact has not yet collapsed (models
    /// `SpreadBelief`).
    [[nodiscard]] double spread() const {
        const Vector3 mean = mean_pose().position;
        double sum = 0.0;
        std::size_t n = 0;
        for (const auto& p : particles) {
            if (!p.alive) continue;
            sum += (p.pose.position - mean).squaredNorm();
            ++n;
        }
        return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
    }

    [[nodiscard]] projection_type projection() const {
        const Pose mean = mean_pose();
        projection_type out;
        out << mean.position, rotation_log(mean.orientation);
        return out;
    }
};

/// True when both beliefs hold exactly the same bits (the determinism and
/// replay guarantees are stated bitwise).
[[nodiscard]] inline bool bitwise_equal(const ParticleBelief& a, const ParticleBelief& b) {
    auto same = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof(x)) == 0; };
    auto same_pose = [&](const Pose& x, const Pose& y) {
        return same(x.position, y.position) && same(x.orientation.coeffs(), y.orientation.coeffs());
    };
    if (a.particles.size() != b.particles.size() || !same(a.time_s, b.time_s)) return false;
    if (!same_pose(a.set_point.pose, b.set_point.pose) || !same(a.set_point.twist, b.set_point.twist)) return false;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        const Particle& p = a.particles[i];
        const Particle& q = b.particles[i];
        if (p.alive != q.alive || !same_pose(p.pose, q.pose) || !same(p.twist, q.twist) ||
            !same_pose(a.grasp_error(i), b.grasp_error(i)))
            return false;
        const ContactMaterial& m = a.traits_of(i).material;
        const ContactMaterial& n = b.traits_of(i).material;
        if (m.friction != n.friction || m.stiffness_N_per_m != n.stiffness_N_per_m ||
            m.damping_Ns_per_m != n.damping_Ns_per_m)
            return false;
    }
    return true;
}

}  // namespace aobest
