#pragma once
// Concept `Belief`: a value in belief space that a search tree can store.
//
// Semantic contract (not checkable by the compiler):
//  - A belief is a plain value (`std::semiregular`): copies are independent
//    and compare bitwise equal to their original; the tree stores one per
//    node. `propagate` writes a child into a belief the planner owns and
//    reuses from one expansion to the next, so it overwrites every field
//    (concepts/dynamics_backend.hpp).
//  - `particle_count()` is fixed over a plan; `alive_count()` never grows
//    along a trajectory (removed particles do not come back).
//  - `projection()` is a pure function of the value: the low-dimensional
//    coordinates (for particles: the mean pose) a `CellMap` discretises.

#include <concepts>
#include <cstddef>

namespace aobest {

template <class B>
concept Belief = std::semiregular<B> && requires(const B& belief) {
    typename B::projection_type;
    { belief.particle_count() } -> std::convertible_to<std::size_t>;
    { belief.alive_count() } -> std::convertible_to<std::size_t>;
    { belief.projection() } -> std::convertible_to<typename B::projection_type>;
};

/// Refinement `SpreadBelief`: `spread()` >= 0 measures how far the belief's
/// hypotheses lie apart (for particles: the RMS distance of their positions
/// from the mean, m); a pure function of the value, 0 for one hypothesis.
template <class B>
concept SpreadBelief = Belief<B> && requires(const B& belief) {
    { belief.spread() } -> std::convertible_to<double>;
};

}  // namespace aobest
