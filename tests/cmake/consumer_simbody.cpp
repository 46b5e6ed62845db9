// A downstream C++20 program on the Simbody component: Simbody 3.7's headers
// compile (index types compare), and a body falls as it should.
#include <aobest/aobest.hpp>
#include <Simbody.h>

#include <cmath>
#include <cstdio>

static_assert(__cplusplus >= 202002L, "this consumer must be built as C++20");

int main() {
    using namespace SimTK;
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);
    Force::UniformGravity gravity(forces, matter, Vec3(0, 0, -9.81));
    const MobilizedBody::Free body(matter.Ground(), Transform(), Body::Rigid(MassProperties(0.1, Vec3(0), UnitInertia(1e-4))),
                                   Transform());
    const bool same_index = body.getMobilizedBodyIndex() == MobilizedBodyIndex(1);  // ambiguous in C++20 without aobest
    State state = system.realizeTopology();
    RungeKutta3Integrator integrator(system);
    integrator.setFixedStepSize(1e-3);
    integrator.initialize(state);
    TimeStepper stepper(system, integrator);
    stepper.initialize(state);
    stepper.stepTo(0.5);
    const double z = body.getBodyOriginLocation(integrator.getState())[2];
    std::printf("consumer: fell %.6f m in 0.5 s, index compare %s\n", -z, same_index ? "ok" : "wrong");
    return same_index && std::abs(-z - 0.5 * 9.81 * 0.25) < 1e-9 ? 0 : 1;
}
