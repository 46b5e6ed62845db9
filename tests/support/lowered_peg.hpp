#pragma once
// The nominal peg of a Bullet scene lowered into its hole, for the tests
// that compare the same peg-in-hole built from boxes, pieces and meshes.

#include "aobest/aobest.hpp"
#include "aobest/backends/bullet/bullet_engine.hpp"

#include <utility>

namespace aobest::test {

/// The nominal peg after the set point has moved down 40 mm at 20 mm/s from
/// (x, 0, 40 mm) and held still for 0.5 s.
inline Particle lowered(const bullet::BulletScene& scene, const AssemblyTask& task, double x) {
    const AssemblyDynamics<bullet::BulletEngine> dynamics(bullet::BulletEngine(scene), task.assembly);
    Pose start = task.start;
    start.position.x() = x;
    ParticleBelief belief = nominal_start_belief(start), next;
    auto ws = dynamics.make_workspace();
    Twist down = Twist::Zero();
    down[2] = -0.02;
    for (const SetPointRamp& u : {SetPointRamp{down, 0.1}, SetPointRamp{down, 1.9}, SetPointRamp{Twist::Zero(), 0.1},
                                  SetPointRamp{Twist::Zero(), 0.5}}) {
        dynamics.propagate(belief, u, next, ws);
        std::swap(belief, next);
    }
    return belief.particles[0];
}

}  // namespace aobest::test
