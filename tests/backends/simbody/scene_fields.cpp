// The scene-file fields only the Simbody backend reads reach its scene
// (the rest: tests/unit/io/scene_fields.cpp).
#include "aobest/backends/simbody/from_scene_file.hpp"
#include "support/scene_fields.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace aobest;
using namespace aobest::test;

namespace {

using Model = simbody::SimbodyEngine;

Model build(const SceneFile& file) { return Model(simbody::scene_from(file)); }

const std::vector<FieldRow<Model>> rows{
    {"dof", R"("5d")", [](const Model& m) { return static_cast<double>(m.dof()); },
     becomes(static_cast<double>(DofProjection::spatial5))},
    {"contact.part_facet_m", "0.0025", [](const Model& m) { return m.scene().contact.object_facet_edge_m; },
     becomes(0.0025)},
    {"contact.environment_facet_m", "0.005",
     [](const Model& m) { return m.scene().contact.environment_facet_edge_m; }, becomes(0.005)},
};

}  // namespace

TEST_CASE("the Simbody-only scene-file fields reach the Simbody scene (Peg-3D)") {
    check_rows(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json", rows, build);
}
