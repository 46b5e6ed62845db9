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

namespace aobest {

template <class S, class B, class U>
concept ControlSampler = Belief<B> && requires(const S& sampler, const B& belief, Rng& rng) {
    { sampler.sample(belief, rng) } -> std::same_as<U>;
};

}  // namespace aobest
