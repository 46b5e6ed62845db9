#include "backends/conformance.hpp"

#include "aobest/backends/bullet/bullet_engine.hpp"
#include "peg_geometry.hpp"

namespace {

using aobest::bullet::BulletEngine;

static_assert(aobest::ContactEngine<BulletEngine>);
static_assert(aobest::ContactReportingEngine<BulletEngine>);
static_assert(aobest::DynamicsBackend<aobest::AssemblyDynamics<BulletEngine>>);
static_assert(aobest::MaterialEngine<BulletEngine>);

// The floor as a box, or as one triangle mesh gridded into 10 cm cells whose
// corner the peg stands on (internal edges under it in both directions).
template <aobest::DofProjection Dof, bool MeshFloor = false>
struct BulletFixture {
    using engine_type = BulletEngine;
    static constexpr bool spin_locked_about_object_axis = false;

    static engine_type engine(double floor_top_m) {
        using namespace aobest;
        bullet::BulletScene scene;
        scene.object = {{Pose{}, Vector3(0.005, 0.005, conformance::peg_half_length)}};
        scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
        if constexpr (MeshFloor) {
            scene.environment_meshes = {bench::gridded_slab(0.5, 0.1, 10)};
            scene.environment_meshes[0].pose.position.z() = floor_top_m;
        } else {
            scene.environment = {{Pose{Vector3(0.0, 0.0, floor_top_m - 0.05), Eigen::Quaterniond::Identity()},
                                  Vector3(0.5, 0.5, 0.05)}};
        }
        scene.dof = Dof;
        return engine_type(scene);
    }
};

using Planar = BulletFixture<aobest::DofProjection::planar3>;
using Spatial5 = BulletFixture<aobest::DofProjection::spatial5>;
using Spatial6 = BulletFixture<aobest::DofProjection::spatial6>;
using Spatial6OnMesh = BulletFixture<aobest::DofProjection::spatial6, true>;

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_conformance, std::tuple<Planar, Spatial5, Spatial6, Spatial6OnMesh>);
