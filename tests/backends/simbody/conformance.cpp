#include "backends/conformance.hpp"

#include "aobest/backends/simbody/simbody_engine.hpp"

namespace {

using aobest::simbody::SimbodyEngine;

static_assert(aobest::ContactEngine<SimbodyEngine>);
static_assert(aobest::ContactReportingEngine<SimbodyEngine>);
static_assert(aobest::DynamicsBackend<aobest::AssemblyDynamics<SimbodyEngine>>);
// Every body takes the scene's contact: no model uncertainty in Simbody.
static_assert(!aobest::MaterialEngine<SimbodyEngine>);

template <aobest::DofProjection Dof>
struct SimbodyFixture {
    using engine_type = SimbodyEngine;
    static constexpr bool spin_locked_about_object_axis = true;

    static engine_type engine(double floor_top_m) {
        using namespace aobest;
        simbody::SimbodyScene scene;
        scene.object = {{Pose{}, Vector3(0.005, 0.005, conformance::peg_half_length)}};
        scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
        // A floor 20 cm wide, not the others' 1 m: Simbody meshes every face
        // of it at 5 mm, and the suite's motions stay within a few cm.
        scene.environment = {{Pose{Vector3(0.0, 0.0, floor_top_m - 0.05), Eigen::Quaterniond::Identity()},
                              Vector3(0.1, 0.1, 0.05)}};
        scene.dof = Dof;
        return engine_type(scene);
    }
};

using Planar = SimbodyFixture<aobest::DofProjection::planar3>;
using Spatial5 = SimbodyFixture<aobest::DofProjection::spatial5>;
using Spatial6 = SimbodyFixture<aobest::DofProjection::spatial6>;

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_conformance, std::tuple<Planar, Spatial5, Spatial6>);
