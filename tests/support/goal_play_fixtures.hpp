#pragma once
// Set-ups shared by the goal-check tests (assembly/goal_play.hpp): the
// shipped scenes, Peg with a 12 mm hole, and a contact engine that measures
// overlap by the boxes' own separating-axis test, to cross-check an engine's.

#include "aobest/assembly/goal_play.hpp"
#include "aobest/geometry/box_overlap.hpp"
#include "aobest/io/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace aobest::test {

/// Every shipped scene file (examples/scenes/*.json), by name, sorted.
[[nodiscard]] inline std::vector<std::string> shipped_scene_names() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(AOBEST_SCENE_DIR))
        if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

[[nodiscard]] inline SceneFile shipped_scene_file(const std::string& name) {
    return load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json");
}

/// Peg (peg-3d or peg-5d) with its 10 mm peg in a 12 mm hole: 1 mm of play
/// each side in x and y, as tests/benchmark_harness/peg-3d-12mm-hole.json.
[[nodiscard]] inline SceneFile with_12mm_hole(SceneFile peg) {
    peg.environment[0].pose.position.x() = -0.033375;
    peg.environment[1].pose.position.x() = 0.033375;
    peg.environment[2].pose.position.y() = -0.033375;
    peg.environment[3].pose.position.y() = 0.033375;
    peg.environment[2].half_extents.x() = peg.environment[3].half_extents.x() = 0.006;
    return peg;
}

/// The part's boxes against the environment's by `part_overlap_depth`: a
/// ContactEngine for geometry only (its bodies never move).
class BoxOverlapEngine {
public:
    class World {
    public:
        explicit World(const SceneFile* file) : file_(file) {}
        void reset_body(std::size_t, const Pose& pose, const Twist&) { pose_ = pose; }
        [[nodiscard]] Pose body_pose(std::size_t) const { return pose_; }
        [[nodiscard]] Twist body_twist(std::size_t) const { return Twist::Zero(); }
        void apply_wrench(std::size_t, const Wrench&) {}
        void set_enabled(std::size_t, bool) {}
        void step() {}
        [[nodiscard]] double penetration_depth(std::size_t) const {
            return part_overlap_depth(file_->part, pose_, file_->environment);
        }

    private:
        const SceneFile* file_;
        Pose pose_;
    };
    using world_type = World;

    explicit BoxOverlapEngine(const SceneFile& file) : file_(&file) {}
    [[nodiscard]] World make_world(std::size_t) const { return World(file_); }
    [[nodiscard]] double time_step() const { return file_->time_step_s; }
    [[nodiscard]] RigidInertia body_inertia() const { return file_->driven_inertia(); }

private:
    const SceneFile* file_;
};

}  // namespace aobest::test
