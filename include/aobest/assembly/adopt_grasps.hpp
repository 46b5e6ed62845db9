#pragma once
// Held-out failures join the planning belief (a departure from the paper;
// docs/design.md, "Adopting held-out failures").
//
// A plan covers its N planning grasps and little beyond them: on Peg-3D at
// N = 12, nine failing fresh grasps in ten lie outside the range the planning
// grasps span on some free axis. When a candidate fails the held-out check,
// the grasps it failed are where the next tree should look. `adopt_grasps`
// swaps K of them into the belief, in place of the K planning grasps that a
// plan covers most easily (those nearest the nominal grasp), so that N stays
// N and the next tree must carry the grasps the last plan dropped. It takes
// the failures nearest the nominal first: the plan must stretch to them, not
// to the one grasp in a thousand no plan reaches.
//
// Distances are in units of the noise: on each free axis the offset over its
// standard deviation (an axis without noise does not count).

#include "aobest/assembly/grasp_noise.hpp"
#include "aobest/assembly/particle_traits.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/dof.hpp"
#include "aobest/geometry/pose.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

namespace aobest {

/// |E| in units of `noise`: the root sum of squares, over the free axes with
/// noise, of the grasp error's offset (translation, rotation vector) over
/// that axis's standard deviation.
[[nodiscard]] inline double grasp_error_sigmas(const Pose& grasp_error, const GraspNoise& noise, DofProjection dof) {
    const AxisMask free = free_axes(dof);
    const Vector3 rotation = rotation_log(grasp_error.orientation);
    double sum = 0.0;
    for (int axis = 0; axis < 6; ++axis) {
        const double sigma = axis < 3 ? noise.translation_sigma_m : noise.rotation_sigma_rad;
        if (!free[static_cast<std::size_t>(axis)] || !(sigma > 0.0)) continue;
        const double offset = axis < 3 ? grasp_error.position[axis] : rotation[axis - 3];
        sum += (offset / sigma) * (offset / sigma);
    }
    return std::sqrt(sum);
}

/// `planning` with min(count, failures, planning) of its grasps replaced:
/// the ones nearest the nominal grasp make way, in that order, for the
/// failures nearest it. A replaced particle keeps its contact material.
/// Ties keep the earlier index, so the result depends on the inputs alone.
[[nodiscard]] inline std::vector<ParticleTraits> adopt_grasps(std::vector<ParticleTraits> planning,
                                                              const std::vector<Pose>& failures,
                                                              const GraspNoise& noise, DofProjection dof,
                                                              std::size_t count) {
    noise.validate();
    for (const Pose& f : failures) {
        require_finite_entries("failed grasp position", f.position);
        require_finite_entries("failed grasp orientation", f.orientation.coeffs());
    }
    auto nearest_first = [&](auto size, auto grasp_of) {
        std::vector<double> sigmas(size);
        for (std::size_t i = 0; i < size; ++i) sigmas[i] = grasp_error_sigmas(grasp_of(i), noise, dof);
        std::vector<std::size_t> order(size);
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return sigmas[a] < sigmas[b]; });
        return order;
    };
    const auto make_way = nearest_first(planning.size(), [&](std::size_t i) { return planning[i].grasp_error; });
    const auto adopted = nearest_first(failures.size(), [&](std::size_t i) { return failures[i]; });
    const std::size_t swaps = std::min({count, failures.size(), planning.size()});
    for (std::size_t k = 0; k < swaps; ++k) planning[make_way[k]].grasp_error = failures[adopted[k]];
    return planning;
}

}  // namespace aobest
