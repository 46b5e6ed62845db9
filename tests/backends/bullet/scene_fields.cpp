// The scene-file fields only the Bullet backend reads reach its scene
// (the rest: tests/unit/io/scene_fields.cpp).
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "support/scene_fields.hpp"

#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

using namespace aobest;
using namespace aobest::test;

namespace {

using Model = bullet::BulletEngine;

Model build(const SceneFile& file) { return Model(bullet::scene_from(file)); }

const std::vector<FieldRow<Model>> rows{
    {"dof", R"("5d")", [](const Model& m) { return static_cast<double>(m.dof()); },
     becomes(static_cast<double>(DofProjection::spatial5))},
    {"part.meshes", R"([{"path": "meshes/peg.obj", "scale": 0.001}])",
     [](const Model& m) { return static_cast<double>(m.scene().object_pieces.size()); }, {}},
    {"environment.meshes", R"([{"path": "meshes/hole-block.obj", "scale": 0.001}])",
     [](const Model& m) { return static_cast<double>(m.scene().environment_pieces.size()); }, {}},
    {"contact.bullet.margin_m", "0.0002", [](const Model& m) { return m.scene().contact.margin_m; }, becomes(0.0002)},
    {"contact.bullet.solver_iterations", "20",
     [](const Model& m) { return static_cast<double>(m.scene().contact.solver_iterations); }, becomes(20.0)},
    {"contact.bullet.environment_mesh", R"("triangles")",
     [](const Model& m) { return static_cast<double>(m.scene().environment_meshes.size()); }, becomes(5.0),
     {{"environment.meshes", R"([{"path": "meshes/hole-block.obj", "scale": 0.001}])"}}},
};

}  // namespace

TEST_CASE("the Bullet-only scene-file fields reach the Bullet scene (Peg-3D)") {
    check_rows(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json", rows, build);
}

TEST_CASE("every documented member of contact.bullet has a row here, and every row is documented") {
    std::set<std::string> rows_in_section;
    for (const std::string& member : members_of(rows))
        if (is_backend_setting(member)) rows_in_section.insert(member);
    CHECK(rows_in_section == documented_settings(std::string(AOBEST_DOCS_DIR) + "/scene-files.md", "bullet"));
    CHECK(rows_in_section.size() >= 2);
}
