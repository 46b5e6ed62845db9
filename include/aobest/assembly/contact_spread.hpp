#pragma once
// Model uncertainty: the distribution a particle's own contact parameters
// are drawn from (assembly/particle_traits.hpp). Each parameter the spread
// names is drawn between its bounds, uniformly; the contact stiffness
// log-uniformly, as it spans decades. A parameter it does not name is the
// scene's for every particle. Stratified draws take each of the N
// equiprobable strata once per parameter, as the grasps do (grasp_noise.hpp).

#include "aobest/assembly/particle_traits.hpp"
#include "aobest/errors.hpp"
#include "aobest/sampling/random.hpp"

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aobest {

/// Closed bounds [min, max] of a drawn parameter.
struct Bounds {
    double min = 0.0;
    double max = 0.0;
};

struct ContactSpread {
    std::optional<Bounds> friction;            ///< Coulomb coefficient, 0 <= min <= max
    std::optional<Bounds> stiffness_N_per_m;   ///< log-uniform, 0 < min <= max; needs the damping too
    std::optional<Bounds> damping_Ns_per_m;    ///< 0 <= min <= max; needs the stiffness too

    [[nodiscard]] bool empty() const noexcept { return !friction && !stiffness_N_per_m && !damping_Ns_per_m; }

    void validate(std::string_view prefix = "contact_spread") const {
        const std::string p(prefix);
        check(p + ".friction", friction, 0.0, false);
        check(p + ".stiffness_N_per_m", stiffness_N_per_m, 0.0, true);
        check(p + ".damping_Ns_per_m", damping_Ns_per_m, 0.0, false);
        if (stiffness_N_per_m.has_value() != damping_Ns_per_m.has_value())
            detail::refuse(p + (stiffness_N_per_m ? ".damping_Ns_per_m" : ".stiffness_N_per_m"), "missing",
                           "the contact stiffness and damping are drawn together: give both");
    }

private:
    static void check(const std::string& field, const std::optional<Bounds>& b, double floor, bool strict) {
        if (!b) return;
        require_finite(field + ".min", b->min);
        require_finite(field + ".max", b->max);
        if (strict ? !(b->min > floor) : !(b->min >= floor))
            detail::refuse(field + ".min", detail::describe(b->min),
                           std::string("must be ") + (strict ? "> " : ">= ") + detail::describe(floor));
        if (!(b->max >= b->min))
            detail::refuse(field + ".max", detail::describe(b->max),
                           "must be >= " + field + ".min = " + detail::describe(b->min));
    }
};

namespace detail {

// `count` points of [0, 1): i.i.d., or one in each of the `count` strata in
// a random order.
[[nodiscard]] inline std::vector<double> unit_draws(std::size_t count, Rng& rng, bool stratified) {
    std::vector<double> u(count);
    if (!stratified) {
        for (double& x : u) x = rng.uniform();
        return u;
    }
    const std::vector<std::size_t> strata = shuffled_strata(count, rng);
    for (std::size_t i = 0; i < count; ++i)
        u[i] = (static_cast<double>(strata[i]) + rng.uniform()) / static_cast<double>(count);
    return u;
}

}  // namespace detail

/// The contact parameters of `count` particles drawn from `spread`; all
/// nominal (and no draw taken from `rng`) when the spread is empty.
[[nodiscard]] inline std::vector<ContactMaterial> draw_materials(const ContactSpread& spread, std::size_t count,
                                                                 Rng& rng, bool stratified) {
    spread.validate();
    std::vector<ContactMaterial> out(count);
    if (spread.friction) {
        const auto u = detail::unit_draws(count, rng, stratified);
        for (std::size_t i = 0; i < count; ++i)
            out[i].friction = spread.friction->min + u[i] * (spread.friction->max - spread.friction->min);
    }
    if (spread.stiffness_N_per_m) {
        const double lo = std::log(spread.stiffness_N_per_m->min);
        const double hi = std::log(spread.stiffness_N_per_m->max);
        const auto u = detail::unit_draws(count, rng, stratified);
        for (std::size_t i = 0; i < count; ++i) out[i].stiffness_N_per_m = std::exp(lo + u[i] * (hi - lo));
    }
    if (spread.damping_Ns_per_m) {
        const auto u = detail::unit_draws(count, rng, stratified);
        for (std::size_t i = 0; i < count; ++i)
            out[i].damping_Ns_per_m =
                spread.damping_Ns_per_m->min + u[i] * (spread.damping_Ns_per_m->max - spread.damping_Ns_per_m->min);
    }
    return out;
}

}  // namespace aobest
