#pragma once
// Concept `CostFunction<C, Sample>`: the immediate cost ℓ of Eq. 5 of the paper.
//
// `particle_rate(sample)` is one particle's contribution ℓ(p_i) >= 0 at one
// instant (units: cost per second), computed from what the dynamics reports
// for that particle at that instant (`Sample`). The belief's rate is the mean
// over alive particles plus `time_rate()`, a constant l_min > 0: AO-x needs
// ℓ >= l_min > 0 (Hauser & Zhou) so that every trajectory of positive duration
// costs something and the cost bound prunes long trajectories.
//
// Semantic contract: both functions are pure and thread-safe (called
// concurrently from propagation workers); `time_rate()` is finite and > 0.

#include <concepts>

namespace aobest {

template <class C, class Sample>
concept CostFunction = std::copy_constructible<C> && requires(const C& cost, const Sample& sample) {
    { cost.particle_rate(sample) } -> std::convertible_to<double>;
    { cost.time_rate() } -> std::convertible_to<double>;
};

}  // namespace aobest
