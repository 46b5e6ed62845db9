#include "backends/known_answer.hpp"

#include "aobest/backends/bullet/from_scene_file.hpp"

namespace {

struct BulletFixture {
    using engine_type = aobest::bullet::BulletEngine;
    static constexpr const char* name = "bullet";

    static engine_type planar(const aobest::known_answer::PlanarScene& s) {
        using namespace aobest;
        bullet::BulletScene scene;
        scene.object = {known_answer::peg_box()};
        scene.inertia = known_answer::peg_inertia();
        scene.environment = known_answer::blocks_as_boxes(s.blocks, 0.05);
        // Bullet multiplies the two bodies' values.
        scene.contact.object_friction = s.friction;
        scene.contact.environment_friction = 1.0;
        scene.dof = DofProjection::planar3;
        return engine_type(scene);
    }

    static engine_type from_scene(const aobest::SceneFile& file) {
        using namespace aobest;
        return bullet::BulletEngine(bullet::scene_from(file));
    }

    static std::optional<aobest::known_answer::Miss> known_miss(aobest::known_answer::Experiment e, double /*friction*/) {
        using aobest::known_answer::Experiment;
        using aobest::known_answer::Miss;
        // Half a unit r F_z inside the diagram's end, at mu = 0.2 and l = 10 mm,
        // three held cases still creep (0.07 mm over the hold's second half).
        if (e == Experiment::jam) return Miss{0.958, 0.03, "held cases near the diagram's end creep"};
        return {};
    }
};

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_known_answer, std::tuple<BulletFixture>);
TEST_CASE_TEMPLATE_APPLY(aobest_known_answer_rail, std::tuple<BulletFixture>);
