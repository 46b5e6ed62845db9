#pragma once
// Replays a control sequence from a start belief through any dynamics
// backend. Because propagation is deterministic, replaying a plan's controls
// from its first belief reproduces every stored knot belief bit for bit.

#include "aobest/concepts/dynamics_backend.hpp"

#include <vector>

namespace aobest {

template <DynamicsBackend Dynamics>
struct Replay {
    std::vector<typename Dynamics::belief_type> beliefs;  ///< start, then one per control
    double cost = 0.0;
};

template <DynamicsBackend Dynamics>
Replay<Dynamics> replay(const Dynamics& dynamics, const typename Dynamics::belief_type& start,
                        const std::vector<typename Dynamics::control_type>& controls,
                        typename Dynamics::workspace_type& workspace) {
    Replay<Dynamics> out;
    out.beliefs.reserve(controls.size() + 1);
    out.beliefs.push_back(start);
    for (const auto& u : controls) {
        typename Dynamics::belief_type next;
        out.cost += dynamics.propagate(out.beliefs.back(), u, next, workspace).cost;
        out.beliefs.push_back(std::move(next));
    }
    return out;
}

}  // namespace aobest
