// A downstream program on the Bullet component: one peg pressed onto a
// floor through the assembly model, reporting where it rests.
#include <aobest/aobest.hpp>
#include <aobest/backends/bullet/bullet_engine.hpp>

#include <cstdio>

int main() {
    using namespace aobest;
    bullet::BulletScene scene;
    scene.object = {{Pose{}, Vector3(0.005, 0.005, 0.025)}};
    scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
    scene.environment = {{Pose{Vector3(0.0, 0.0, -0.08), Eigen::Quaterniond::Identity()}, Vector3(0.5, 0.5, 0.05)}};
    const AssemblyDynamics<bullet::BulletEngine> dynamics(bullet::BulletEngine(scene), AssemblyParams{});
    ParticleBelief belief;
    belief.set_point.pose.position.z() = -0.02;
    belief.particles.push_back(Particle{});
    auto workspace = dynamics.make_workspace();
    ParticleBelief next;
    dynamics.propagate(belief, SetPointRamp{Twist::Zero(), 0.5}, next, workspace);
    std::printf("consumer: peg rests at z = %.4f m\n", next.particles[0].pose.position.z());
    return next.particles[0].pose.position.z() > -0.0052 && next.particles[0].pose.position.z() < -0.0048 ? 0 : 1;
}
