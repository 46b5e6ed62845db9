#include "backends/conformance.hpp"

namespace {

struct AnalyticFixture {
    using engine_type = aobest::analytic::PlanarBoxEngine;
    static constexpr bool spin_locked_about_object_axis = false;

    static engine_type engine(double floor_top_m) {
        using namespace aobest;
        analytic::PlanarBoxScene scene;
        scene.object_half_extents = {0.005, conformance::peg_half_length};
        scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
        scene.obstacles = {{{0.0, floor_top_m - 0.05}, {0.5, 0.05}}};
        return engine_type(scene);
    }
};

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_conformance, std::tuple<AnalyticFixture>);
