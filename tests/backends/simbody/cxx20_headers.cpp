// Simbody 3.7 through aobest::simbody in C++20: the generated compatibility
// header makes <Simbody.h> compile, and Simbody then runs as it should.
#include <Simbody.h>

#include <doctest/doctest.h>

static_assert(__cplusplus >= 202002L);

TEST_CASE("Simbody's index types compare with each other in C++20") {
    const SimTK::MobilizedBodyIndex a(3), b(3), c(4);
    CHECK(a == b);
    CHECK(a != c);
    CHECK(a == 3);
}

TEST_CASE("a free body in Simbody falls as the closed form says, at a fixed 1 ms step") {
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
    CHECK(body.getBodyOriginLocation(integrator.getState())[2] == doctest::Approx(-0.5 * 9.81 * 0.25).epsilon(1e-12));
}
