#include "backends/known_answer.hpp"

#include "aobest/backends/analytic/from_scene_file.hpp"

namespace {

struct AnalyticFixture {
    using engine_type = aobest::analytic::PlanarBoxEngine;
    static constexpr const char* name = "analytic";

    static engine_type planar(const aobest::known_answer::PlanarScene& s) {
        using namespace aobest;
        analytic::PlanarBoxScene scene;
        scene.object_half_extents = {known_answer::peg_half_width, known_answer::peg_half_length};
        scene.inertia = known_answer::peg_inertia();
        for (const known_answer::Block& b : s.blocks) scene.obstacles.push_back({b.centre, b.half_extents});
        scene.contact.friction = s.friction;
        return engine_type(scene);
    }

    static std::optional<aobest::known_answer::Miss> known_miss(aobest::known_answer::Experiment e, double /*friction*/) {
        using aobest::known_answer::Experiment;
        using aobest::known_answer::Miss;
        // Half a unit r F_z inside the diagram's end, at mu = 0.2 (l = 10 and
        // 20 mm), the penalty contact lets four held cases slide in.
        if (e == Experiment::jam) return Miss{0.944, 0.03, "held cases near the diagram's end slide in"};
        return {};
    }
};

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_known_answer, std::tuple<AnalyticFixture>);

// Rail's clip is not run here: its part is four boxes, and the analytic
// engine takes a part of one box. That limit, as the engine states it.
TEST_CASE("known answers: Rail is refused by the analytic engine, which takes a part of one box") {
    const aobest::SceneFile file = aobest::load_scene_file(std::string(AOBEST_SCENE_DIR) + "/rail-3d.json");
    CHECK_THROWS_WITH_AS(aobest::analytic::require_supported(file),
                         doctest::Contains("the analytic backend takes a part of one box"), aobest::InvalidInput);
}
