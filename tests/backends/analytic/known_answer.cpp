#include "backends/known_answer.hpp"

namespace {

struct AnalyticFixture {
    using engine_type = aobest::analytic::PlanarBoxEngine;
    static constexpr const char* name = "analytic";

    static engine_type planar(const aobest::known_answer::PlanarScene& s) {
        using namespace aobest;
        analytic::PlanarBoxScene scene;
        scene.object_half_extents = {known_answer::peg_half_width, known_answer::peg_half_length};
        scene.inertia = driven_body(solid_box(0.1, Vector3(0.01, 0.01, 0.05)), ApparentInertia{});
        for (const known_answer::Block& b : s.blocks) scene.obstacles.push_back({b.centre, b.half_extents});
        scene.contact.friction = s.friction;
        return engine_type(scene);
    }

    static std::optional<aobest::known_answer::Miss> known_miss(aobest::known_answer::Experiment e, double friction) {
        using aobest::known_answer::Experiment;
        using aobest::known_answer::Miss;
        // Friction stops the slip a sub-step starts with, not the slip the
        // applied load adds over it: a held part creeps.
        constexpr const char* creep = "friction cancels the slip, not the load: a held part creeps";
        if (e == Experiment::stick) return friction < 0.3 ? Miss{0.20, 0.05, creep} : Miss{0.74, 0.1, creep};
        if (e == Experiment::jam) return Miss{0.5, 0.03, creep};   // every held case creeps in
        if (e == Experiment::wedge) return Miss{1.0, 0.0, creep};  // the wedged peg creeps 4 mm
        return {};
    }
};

}  // namespace

TEST_CASE_TEMPLATE_APPLY(aobest_known_answer, std::tuple<AnalyticFixture>);
