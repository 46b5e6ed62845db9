#pragma once
// Concept `ControlSampler<S, B, U>`: sampleControl of Algorithm 1.
//
// Semantic contract: `sample(belief, rng)` draws a control of type U applicable
// at `belief`, using only `rng` for randomness (so a seed fixes the sequence),
// and respects the actuation bounds it was built with. It may read the belief
// (e.g. to start a velocity ramp from the current set-point velocity).

#include "aobest/concepts/belief.hpp"

#include <concepts>
#include <optional>
#include <span>
#include <vector>

namespace aobest {

class Rng;  // sampling/random.hpp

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

/// Refinement `HoldingSampler`: the sampler can also give the control that
/// holds the set point still for about `seconds` (rounded as its controls
/// are). B-EST holds each goal node so long when BestParams::goal_hold_s > 0.
template <class S, class B, class U>
concept HoldingSampler = ControlSampler<S, B, U> && requires(const S& sampler, double seconds) {
    { sampler.hold(seconds) } -> std::same_as<U>;
};

/// Refinement `SteeringSampler`: the sampler can also draw a target point in
/// the belief's projection space (`sample_target`), measure how far a
/// projection is from it (`distance`, >= 0), and draw a control that moves a
/// belief toward it (`steer`). B-EST then expands a share of its nodes as RRT
/// does (LaValle 1998): the node nearest a random target, toward it. All
/// three use only `rng` for randomness.
template <class S, class B, class U>
concept SteeringSampler =
    ControlSampler<S, B, U> && requires(const S& sampler, const B& belief, Rng& rng,
                                        const typename B::projection_type& point) {
        { sampler.sample_target(rng) } -> std::same_as<typename B::projection_type>;
        { sampler.distance(point, point) } -> std::convertible_to<double>;
        { sampler.steer(belief, point, rng) } -> std::same_as<U>;
    };

/// Refinement `ShortcutSampler`: given the belief at a knot of a plan and the
/// run of at least two segments that follows it, the sampler proposes a
/// replacement run that leaves the commanded motion where the run left it
/// (same end state of the set point, to first order) but straighter or
/// shorter, within the sampler's bounds, or nothing when it has none. It draws
/// no randomness. Best::refine tries such shortcuts on a solution.
template <class S, class B, class U>
concept ShortcutSampler =
    ControlSampler<S, B, U> && requires(const S& sampler, const B& belief, std::span<const U> run) {
        { sampler.shortcut(belief, run) } -> std::same_as<std::optional<std::vector<U>>>;
    };

}  // namespace aobest
