#include "backends/known_answer.hpp"

#include "aobest/backends/simbody/from_scene_file.hpp"

namespace {

struct SimbodyFixture {
    using engine_type = aobest::simbody::SimbodyEngine;
    static constexpr const char* name = "simbody";

    static engine_type planar(const aobest::known_answer::PlanarScene& s) {
        using namespace aobest;
        simbody::SimbodyScene scene;
        scene.object = {known_answer::peg_box()};
        scene.inertia = known_answer::peg_inertia();
        // 2 cm in y, not Bullet's 10 cm: Simbody meshes every face.
        scene.environment = known_answer::blocks_as_boxes(s.blocks, 0.02);
        scene.contact.friction = s.friction;
        scene.dof = DofProjection::planar3;
        return engine_type(scene);
    }

    static engine_type from_scene(const aobest::SceneFile& file) {
        using namespace aobest;
        return simbody::SimbodyEngine(simbody::scene_from(file));
    }

    static std::optional<aobest::known_answer::Miss> known_miss(aobest::known_answer::Experiment e, double friction) {
        using aobest::known_answer::Experiment;
        using aobest::known_answer::Miss;
        // Stribeck friction is viscous below v_t (5 mm/s): a held load slips
        // (2-3 mm/s at 0.8 μ N), so nothing jams or wedges.
        constexpr const char* viscous = "friction viscous below 5 mm/s: a held load slips";
        if (e == Experiment::stick) return friction < 0.3 ? Miss{1.12, 0.2, viscous} : Miss{1.43, 0.2, viscous};
        if (e == Experiment::jam) return Miss{0.5, 0.03, viscous};
        if (e == Experiment::wedge) return Miss{0.0, 0.0, viscous};
        return {};
    }
};

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_known_answer, std::tuple<SimbodyFixture>);
TEST_CASE_TEMPLATE_APPLY(aobest_known_answer_rail, std::tuple<SimbodyFixture>);
