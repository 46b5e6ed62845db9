#pragma once
// The start distribution of the paper (Sec. VI): Gaussian noise on the grasp
// transform, independently per free axis. Particles start at rest, each at
// the equilibrium of its own spring: its controlled frame on the set point.
//
// Two ways to draw the N grasps of a planning belief:
//  - independent: N i.i.d. draws (what Monte-Carlo rollouts use);
//  - stratified (Latin hypercube): on each free axis the N particles take
//    the N equiprobable strata of the normal, in a random order, at a uniform
//    point inside each. Each particle is still marginally a draw of the
//    noise, but the cloud reaches into both tails of every axis, where
//    i.i.d. draws of 10 often leave gaps a plan then does not cover.

#include "aobest/belief/contact_spread.hpp"
#include "aobest/belief/particle_belief.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/sampling/normal_quantile.hpp"
#include "aobest/sampling/random.hpp"

#include <algorithm>
#include <cstddef>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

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

enum class BeliefSampling { independent, stratified };

[[nodiscard]] inline const char* to_string(BeliefSampling s) {
    return s == BeliefSampling::stratified ? "stratified" : "independent";
}

namespace detail {

// `count` grasp errors, one Latin hypercube over the free axes.
[[nodiscard]] inline std::vector<Pose> stratified_grasp_errors(const GraspNoise& noise, DofProjection dof,
                                                               std::size_t count, Rng& rng) {
    const AxisMask free = free_axes(dof);
    std::vector<Vector6> offsets(count, Vector6::Zero());
    std::vector<std::size_t> strata(count);
    for (int axis = 0; axis < 6; ++axis) {
        if (!free[static_cast<std::size_t>(axis)]) continue;
        const double sigma = axis < 3 ? noise.translation_sigma_m : noise.rotation_sigma_rad;
        std::iota(strata.begin(), strata.end(), std::size_t{0});
        for (std::size_t i = count; i > 1; --i) std::swap(strata[i - 1], strata[rng.below(i)]);  // Fisher-Yates
        for (std::size_t i = 0; i < count; ++i) {
            // uniform() is in [0, 1): a zero would put the quantile at -inf.
            const double u = 1.0 - rng.uniform();
            const double p = (static_cast<double>(strata[i]) + u) / static_cast<double>(count);
            offsets[i][axis] = sigma * normal_quantile(std::min(p, 1.0 - 0x1.0p-53));
        }
    }
    std::vector<Pose> out;
    out.reserve(count);
    for (const Vector6& o : offsets) out.push_back({o.head<3>(), rotation_exp(o.tail<3>())});
    return out;
}

}  // namespace detail

/// A belief at rest around the set point `start`, one particle per entry of
/// `traits`, each at the equilibrium of its own spring.
[[nodiscard]] inline ParticleBelief start_belief_from_traits(const Pose& start, std::vector<ParticleTraits> traits) {
    require_nonzero_count("particles", traits.size());
    require_finite_entries("start.position", start.position);
    require_finite_entries("start.orientation", start.orientation.coeffs());
    ParticleBelief belief;
    belief.set_point.pose = start;
    belief.particles.reserve(traits.size());
    for (const ParticleTraits& t : traits) {
        Particle p;
        p.pose = compose(start, t.grasp_error);
        belief.particles.push_back(p);
    }
    belief.traits = std::make_shared<const std::vector<ParticleTraits>>(std::move(traits));
    return belief;
}

/// A belief of `count` particles at rest around the set point `start`, with
/// grasp errors drawn from `noise`, and then contact parameters from
/// `contact` (none when it is empty), independently or stratified.
[[nodiscard]] inline ParticleBelief sample_start_belief(const Pose& start, const GraspNoise& noise, DofProjection dof,
                                                        std::size_t count, Rng& rng,
                                                        BeliefSampling sampling = BeliefSampling::independent,
                                                        const ContactSpread& contact = {}) {
    require_nonzero_count("particles", count);
    noise.validate();
    std::vector<Pose> grasps;
    if (sampling == BeliefSampling::stratified) {
        grasps = detail::stratified_grasp_errors(noise, dof, count, rng);
    } else {
        for (std::size_t i = 0; i < count; ++i) grasps.push_back(sample_grasp_error(noise, dof, rng));
    }
    const std::vector<ContactMaterial> materials =
        draw_materials(contact, count, rng, sampling == BeliefSampling::stratified);
    std::vector<ParticleTraits> traits;
    traits.reserve(count);
    for (std::size_t i = 0; i < count; ++i) traits.push_back({grasps[i], materials[i]});
    return start_belief_from_traits(start, std::move(traits));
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
