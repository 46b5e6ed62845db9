// The goal check (assembly/goal_play.hpp) on the analytic backend: the
// shipped scenes it takes give no warning, Peg in a 12 mm hole does, and the
// play it gives agrees with the boxes' own separating-axis measure.
#include "aobest/assembly/goal_play.hpp"
#include "aobest/backends/analytic/from_scene_file.hpp"
#include "support/goal_play_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace aobest;
using namespace aobest::test;

namespace {

GoalPlay on_analytic(const SceneFile& file) {
    return check_goal_play(analytic::PlanarBoxEngine(analytic::scene_from(file)), file.task.goal, file.task.dof);
}

}  // namespace

TEST_CASE("Goal check on the analytic backend: no shipped scene it takes warns") {
    for (const std::string name : {"peg-3d", "peg-3d-wide", "toy-peg"}) {
        CAPTURE(name);
        const GoalPlay play = on_analytic(shipped_scene_file(name));
        CHECK(play.axes.size() == 3);
        for (const std::string& warning : play.warnings) FAIL_CHECK(warning);
    }
}

TEST_CASE("Goal check on the analytic backend: a 10 mm peg in a 12 mm hole warns, its play that of the boxes' own measure") {
    const SceneFile file = with_12mm_hole(shipped_scene_file("peg-3d"));
    const GoalPlay play = on_analytic(file);
    REQUIRE(play.warnings.size() == 1);
    CHECK(play.warnings[0].starts_with("the part has 2.00 mm of play at the goal along x (-1.00 mm/+1.00 mm)"));
    const auto boxes = measure_goal_play(BoxOverlapEngine(file), file.task.goal, file.task.dof);
    REQUIRE(boxes.size() == play.axes.size());
    for (std::size_t a = 0; a < boxes.size(); ++a) {
        CAPTURE(boxes[a].axis);
        const double tolerance = boxes[a].rotation() ? 3e-4 : 3e-6;
        CHECK(std::isinf(play.axes[a].plus) == std::isinf(boxes[a].plus));
        if (!std::isinf(boxes[a].plus)) CHECK(std::abs(play.axes[a].plus - boxes[a].plus) <= tolerance);
        CHECK(std::abs(play.axes[a].minus - boxes[a].minus) <= tolerance);
    }
}
