#pragma once
// Concept `ControlSampler<S, B, U>`: sampleControl of Algorithm 1.
//
// Semantic contract: `sample(belief, rng)` draws a control of type U applicable
// at `belief`, using only `rng` for randomness (so a seed fixes the sequence),
// and respects the actuation bounds it was built with. It may read the belief
// (e.g. to start a velocity ramp from the current set-point velocity).

#include "aobest/concepts/belief.hpp"
#include "aobest/sampling/random.hpp"

#include <concepts>
#include <vector>

namespace aobest {

template <class S, class B, class U>
concept ControlSampler = Belief<B> && requires(const S& sampler, const B& belief, Rng& rng) {
    { sampler.sample(belief, rng) } -> std::same_as<U>;
};

/// Refinement `StoppingSampler`: the sampler can also give the controls that
/// bring the set point to rest from `belief` and let the particles settle.
/// B-EST tries them from nodes near the goal (see `ApproachableGoal`).
template <class S, class B, class U>
concept StoppingSampler = ControlSampler<S, B, U> && requires(const S& sampler, const B& belief) {
    { sampler.stop_controls(belief) } -> std::same_as<std::vector<U>>;
};

}  // namespace aobest
