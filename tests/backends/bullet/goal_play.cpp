// The goal check (assembly/goal_play.hpp) on Bullet: the shipped scenes give
// no warning, a 10 mm peg in a 12 mm hole does, and the play Bullet gives
// agrees with the boxes' own separating-axis measure.
#include "aobest/assembly/goal_play.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "support/goal_play_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace aobest;
using namespace aobest::test;

namespace {

GoalPlay on_bullet(const SceneFile& file) {
    return check_goal_play(bullet::BulletEngine(bullet::scene_from(file)), file.task.goal, file.task.dof);
}

}  // namespace

TEST_CASE("Goal check on Bullet: no shipped scene warns") {
    for (const std::string& name : shipped_scene_names()) {
        CAPTURE(name);
        const SceneFile file = shipped_scene_file(name);
        const GoalPlay play = on_bullet(file);
        CHECK(play.axes.size() == (file.task.dof == DofProjection::planar3 ? 3U : 5U));
        for (const std::string& warning : play.warnings) FAIL_CHECK(warning);
    }
}

TEST_CASE("Goal check on Bullet: a 10 mm peg in a 12 mm hole warns along each free axis of the fit") {
    const GoalPlay three = on_bullet(with_12mm_hole(shipped_scene_file("peg-3d")));
    REQUIRE(three.warnings.size() == 1);
    CHECK(three.warnings[0].starts_with("the part has 2.00 mm of play at the goal along x (-1.00 mm/+1.00 mm), the "
                                        "goal ball is 1.00 mm"));
    const GoalPlay five = on_bullet(with_12mm_hole(shipped_scene_file("peg-5d")));
    REQUIRE(five.warnings.size() == 2);
    CHECK(five.warnings[0].find("along x") != std::string::npos);
    CHECK(five.warnings[1].find("along y") != std::string::npos);
    for (const AxisPlay& p : five.axes)
        if (p.axis < 2) {
            CHECK(p.minus == doctest::Approx(0.001).epsilon(3e-3));
            CHECK(p.plus == doctest::Approx(0.001).epsilon(3e-3));
        }
}

TEST_CASE("Goal check on Bullet: the play agrees with the boxes' separating-axis overlap") {
    for (const std::string name : {"peg-5d", "peg-5d-wide", "puzzle-5d", "rail-3d"}) {
        CAPTURE(name);
        const SceneFile file = shipped_scene_file(name);
        const GoalPlay bullet_play = on_bullet(file);
        const auto boxes = measure_goal_play(BoxOverlapEngine(file), file.task.goal, file.task.dof);
        REQUIRE(bullet_play.axes.size() == boxes.size());
        for (std::size_t a = 0; a < boxes.size(); ++a) {
            CAPTURE(boxes[a].axis);
            const double tolerance = boxes[a].rotation() ? 3e-4 : 5e-6;  // rad, m: twice the resolutions and Bullet's
            for (const auto& [by_bullet, by_boxes] : {std::pair{bullet_play.axes[a].minus, boxes[a].minus},
                                                     std::pair{bullet_play.axes[a].plus, boxes[a].plus}}) {
                if (std::isinf(by_boxes))
                    CHECK(std::isinf(by_bullet));
                else
                    CHECK(std::abs(by_bullet - by_boxes) <= tolerance);
            }
        }
    }
}
