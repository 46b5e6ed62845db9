// A downstream C++20 Release program on the Simbody component: Simbody 3.7's
// headers compile (index types compare), a body falls as it should, and a
// peg pressed onto a floor through aobest's Simbody backend rests on it,
// which needs the State layout of Debian's library (cmake/aobest-simbody.cmake).
#include <aobest/aobest.hpp>
#include <aobest/backends/simbody/simbody_engine.hpp>

#include <cmath>
#include <cstdio>

static_assert(__cplusplus >= 202002L, "this consumer must be built as C++20");

namespace {

double free_fall_m() {
    using namespace SimTK;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::UniformGravity gravity(forces, matter, Vec3(0, 0, -9.81));
    const MobilizedBody::Free body(matter.Ground(), Transform(), Body::Rigid(MassProperties(0.1, Vec3(0), UnitInertia(1e-4))),
                                   Transform());
    State state = system.realizeTopology();
    RungeKutta3Integrator integrator(system);
    integrator.setFixedStepSize(1e-3);
    TimeStepper stepper(system, integrator);
    stepper.initialize(state);
    stepper.stepTo(0.5);
    return -body.getBodyOriginLocation(integrator.getState())[2];
}

double peg_rest_height_m() {
    using namespace aobest;
    simbody::SimbodyScene scene;
    scene.object = {{Pose{}, Vector3(0.005, 0.005, 0.025)}};
    scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
    scene.environment = {{Pose{Vector3(0.0, 0.0, -0.08), Eigen::Quaterniond::Identity()}, Vector3(0.05, 0.05, 0.05)}};
    const AssemblyDynamics<simbody::SimbodyEngine> dynamics(simbody::SimbodyEngine(scene), AssemblyParams{});
    ParticleBelief belief;
    belief.set_point.pose.position.z() = -0.02;
    belief.particles.push_back(Particle{});
    auto workspace = dynamics.make_workspace();
    ParticleBelief next;
    dynamics.propagate(belief, SetPointRamp{Twist::Zero(), 0.5}, next, workspace);
    return next.particles[0].pose.position.z();
}

}  // namespace

int main() {
    const bool same_index = SimTK::MobilizedBodyIndex(1) == SimTK::MobilizedBodyIndex(1);  // ambiguous in C++20 without aobest
    const double fell = free_fall_m();
    const double rest = peg_rest_height_m();
    std::printf("consumer: fell %.6f m in 0.5 s, index compare %s, peg rests at z = %.4f m\n", fell,
                same_index ? "ok" : "wrong", rest);
    return same_index && std::abs(fell - 0.5 * 9.81 * 0.25) < 1e-9 && rest > -0.0053 && rest < -0.0048 ? 0 : 1;
}
