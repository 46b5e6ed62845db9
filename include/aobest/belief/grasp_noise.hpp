#pragma once
// The start distribution of the paper (Sec. VI): Gaussian noise on the grasp
// transform, independently per free axis. Particles start at rest, each at
// the equilibrium of its own spring: its controlled frame on the set point.

#include "aobest/belief/particle_belief.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/sampling/random.hpp"

#include <cstddef>

namespace aobest {

struct GraspNoise {
    double translation_sigma_m = 0.0025;  ///< per free translational axis, >= 0 (paper: 2.5 mm)
    double rotation_sigma_rad = 0.015;    ///< per free rotational axis, >= 0 (paper: 0.015 rad)

    void validate(std::string_view prefix = "noise") const {
        const std::string p(prefix);
        require_non_negative(p + ".translation_sigma_m", translation_sigma_m);
        require_non_negative(p + ".rotation_sigma_rad", rotation_sigma_rad);
    }
};

/// Draws one grasp error E (true object pose in the nominal object frame).
[[nodiscard]] inline Pose sample_grasp_error(const GraspNoise& noise, DofProjection dof, Rng& rng) {
    const AxisMask free = free_axes(dof);
    Vector3 translation = Vector3::Zero();
    Vector3 rotation = Vector3::Zero();
    for (int axis = 0; axis < 3; ++axis) {
        if (free[axis]) translation[axis] = noise.translation_sigma_m * rng.normal();
        if (free[axis + 3]) rotation[axis] = noise.rotation_sigma_rad * rng.normal();
    }
    return {translation, rotation_exp(rotation)};
}

/// A belief of `count` particles at rest around the set point `start`, with
/// grasp errors drawn from `noise`.
[[nodiscard]] inline ParticleBelief sample_start_belief(const Pose& start, const GraspNoise& noise, DofProjection dof,
                                                        std::size_t count, Rng& rng) {
    require_nonzero_count("particles", count);
    require_finite_entries("start.position", start.position);
    require_finite_entries("start.orientation", start.orientation.coeffs());
    noise.validate();
    ParticleBelief belief;
    belief.set_point.pose = start;
    belief.particles.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
        Particle p;
        p.grasp_error = sample_grasp_error(noise, dof, rng);
        p.pose = compose(start, p.grasp_error);
        belief.particles.push_back(p);
    }
    return belief;
}

/// The belief of standard EST: one particle with the nominal grasp.
[[nodiscard]] inline ParticleBelief nominal_start_belief(const Pose& start) {
    require_finite_entries("start.position", start.position);
    require_finite_entries("start.orientation", start.orientation.coeffs());
    ParticleBelief belief;
    belief.set_point.pose = start;
    Particle p;
    p.pose = start;
    belief.particles.push_back(p);
    return belief;
}

}  // namespace aobest
