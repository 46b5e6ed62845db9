// The floor engine passes the conformance suite every backend passes.
#include "floor_engine.hpp"

#include "backends/conformance.hpp"

namespace {

struct FloorFixture {
    using engine_type = downstream::FloorEngine;
    static constexpr bool spin_locked_about_object_axis = false;

    static engine_type engine(double floor_top_m) {
        using namespace aobest;
        downstream::FloorScene scene;
        scene.half_width_m = 0.005;
        scene.half_height_m = conformance::peg_half_length;
        scene.floor_top_m = floor_top_m;
        scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
        return engine_type(scene);
    }
};

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_conformance, std::tuple<FloorFixture>);
