#pragma once
// Bit-for-bit comparison of plans, for the determinism and replay tests.

#include "aobest/assembly/particle_belief.hpp"
#include "aobest/assembly/set_point_ramp.hpp"

#include <cstring>
#include <vector>

namespace aobest::test {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool same_controls(const std::vector<SetPointRamp>& a, const std::vector<SetPointRamp>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].end_twist != b[i].end_twist || !same_bits(a[i].duration_s, b[i].duration_s)) return false;
    return true;
}

/// Same controls, cost and beliefs, to the bit.
template <class Plan>
bool same_plan(const Plan& a, const Plan& b) {
    if (!same_controls(a.controls, b.controls) || !same_bits(a.cost, b.cost)) return false;
    if (a.beliefs.size() != b.beliefs.size()) return false;
    for (std::size_t i = 0; i < a.beliefs.size(); ++i)
        if (!bitwise_equal(a.beliefs[i], b.beliefs[i])) return false;
    return true;
}

}  // namespace aobest::test
