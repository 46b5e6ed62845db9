#include "backends/known_answer.hpp"

#include "aobest/backends/simbody/simbody_engine.hpp"

namespace {

struct SimbodyFixture {
    using engine_type = aobest::simbody::SimbodyEngine;
    static constexpr const char* name = "simbody";

    static engine_type planar(const aobest::known_answer::PlanarScene& s) {
        using namespace aobest;
        simbody::SimbodyScene scene;
        scene.object = {{Pose{}, Vector3(known_answer::peg_half_width, 0.005, known_answer::peg_half_length)}};
        scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
        // 2 cm in y, not the others' 10 cm: Simbody meshes every face.
        for (const known_answer::Block& b : s.blocks)
            scene.environment.push_back({Pose{Vector3(b.centre.x(), 0.0, b.centre.y()), Eigen::Quaterniond::Identity()},
                                         Vector3(b.half_extents.x(), 0.02, b.half_extents.y())});
        scene.contact.friction = s.friction;
        scene.dof = DofProjection::planar3;
        return engine_type(scene);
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
