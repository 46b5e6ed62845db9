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
//  - polar (a departure from the paper): the same on the single axes, but
//    on the two pairs a fresh grasp fails by (docs/benchmarks.md, "Robust
//    plans in 5 DoF"), the lateral offset (x, y) and the tilt (rx, ry), when
//    both axes of a pair are free, the N particles take the N equiprobable
//    strata of the pair's radius, the k-th stratum at k golden angles from a
//    uniform start (a sunflower). A Latin hypercube stratifies each axis but
//    not the radius: one in six of its draws of ten has no particle beyond
//    2σ of lateral offset (i.i.d. draws: one in four), while 13.5 % of
//    grasps lie there.
//    Polar strata always put one particle beyond the radius' 90 % quantile
//    (2.15σ), and the outer ones around the circle; each particle is still
//    marginally a draw of the noise.

#include "aobest/assembly/contact_spread.hpp"
#include "aobest/assembly/particle_belief.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/sampling/normal_quantile.hpp"
#include "aobest/sampling/random.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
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

enum class BeliefSampling { independent, stratified, polar };

[[nodiscard]] inline const char* to_string(BeliefSampling s) {
    switch (s) {
        case BeliefSampling::stratified: return "stratified";
        case BeliefSampling::polar: return "polar";
        case BeliefSampling::independent: break;
    }
    return "independent";
}

namespace detail {

// A uniform point of each of `count` equal strata of [0, 1), in a random
// order; never 0 (uniform() is in [0, 1), and a 0 would put a quantile at
// -inf), never 1.
[[nodiscard]] inline std::vector<double> stratified_unit_draws(std::size_t count, Rng& rng) {
    const std::vector<std::size_t> strata = shuffled_strata(count, rng);
    std::vector<double> p(count);
    for (std::size_t i = 0; i < count; ++i)
        p[i] = std::min((static_cast<double>(strata[i]) + (1.0 - rng.uniform())) / static_cast<double>(count),
                        1.0 - 0x1.0p-53);
    return p;
}

// `count` grasp errors: one Latin hypercube over the free axes, or with
// `polar`, polar strata on the lateral and tilt pairs whose two axes are free.
[[nodiscard]] inline std::vector<Pose> stratified_grasp_errors(const GraspNoise& noise, DofProjection dof,
                                                               std::size_t count, Rng& rng, bool polar) {
    const AxisMask free = free_axes(dof);
    std::vector<std::array<int, 2>> pairs;
    AxisMask paired{};
    if (polar)
        for (const auto& [a, b] : {std::array{0, 1}, std::array{3, 4}})
            if (free[static_cast<std::size_t>(a)] && free[static_cast<std::size_t>(b)]) {
                pairs.push_back({a, b});
                paired[static_cast<std::size_t>(a)] = paired[static_cast<std::size_t>(b)] = true;
            }
    const auto sigma_of = [&](int axis) { return axis < 3 ? noise.translation_sigma_m : noise.rotation_sigma_rad; };
    std::vector<Vector6> offsets(count, Vector6::Zero());
    for (int axis = 0; axis < 6; ++axis) {
        if (!free[static_cast<std::size_t>(axis)] || paired[static_cast<std::size_t>(axis)]) continue;
        const std::vector<double> p = stratified_unit_draws(count, rng);
        for (std::size_t i = 0; i < count; ++i) offsets[i][axis] = sigma_of(axis) * normal_quantile(p[i]);
    }
    for (const auto& [a, b] : pairs) {
        // The k-th radius stratum at the angle θ₀ + k × the golden angle (a
        // sunflower): neighbouring radii point far apart, so the outermost
        // particles spread around the circle. θ₀ is uniform, so each
        // particle's direction is uniform and independent of its radius.
        const std::vector<std::size_t> strata = shuffled_strata(count, rng);
        const double start = rng.uniform();
        for (std::size_t i = 0; i < count; ++i) {
            // The radius of a 2D standard normal is Rayleigh: P(r <= ρ) = 1 − exp(−ρ²/2).
            // Below 1 (the sum may round up to it), where the radius would be infinite.
            const double p = std::min((static_cast<double>(strata[i]) + rng.uniform()) / static_cast<double>(count),
                                      1.0 - 0x1.0p-53);
            const double r = sigma_of(a) * std::sqrt(-2.0 * std::log1p(-p));
            const double turns = start + static_cast<double>(strata[i]) * (2.0 - std::numbers::phi);
            const double angle = 2.0 * std::numbers::pi * (turns - std::floor(turns));
            offsets[i][a] = r * std::cos(angle);
            offsets[i][b] = r * std::sin(angle);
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
/// `contact` (none when it is empty), independently or stratified (the
/// contact parameters stratified per parameter under either stratified draw).
[[nodiscard]] inline ParticleBelief sample_start_belief(const Pose& start, const GraspNoise& noise, DofProjection dof,
                                                        std::size_t count, Rng& rng,
                                                        BeliefSampling sampling = BeliefSampling::independent,
                                                        const ContactSpread& contact = {}) {
    require_nonzero_count("particles", count);
    noise.validate();
    std::vector<Pose> grasps;
    if (sampling != BeliefSampling::independent) {
        grasps = detail::stratified_grasp_errors(noise, dof, count, rng, sampling == BeliefSampling::polar);
    } else {
        for (std::size_t i = 0; i < count; ++i) grasps.push_back(sample_grasp_error(noise, dof, rng));
    }
    const std::vector<ContactMaterial> materials =
        draw_materials(contact, count, rng, sampling != BeliefSampling::independent);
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
