// The scene-file fields only the Simbody backend reads reach its scene
// (the rest: tests/unit/io/scene_fields.cpp).
#include "aobest/backends/simbody/from_scene_file.hpp"
#include "support/scene_fields.hpp"

#include <doctest/doctest.h>

#include <set>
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
    {"contact.simbody.part_facet_m", "0.0025", [](const Model& m) { return m.scene().contact.object_facet_edge_m; },
     becomes(0.0025)},
    {"contact.simbody.environment_facet_m", "0.005",
     [](const Model& m) { return m.scene().contact.environment_facet_edge_m; }, becomes(0.005)},
    {"contact.simbody.elastic_modulus_Pa", "3e7", [](const Model& m) { return m.scene().contact.stiffness_Pa; }, becomes(3e7)},
    {"contact.simbody.layer_thickness_m", "0.0005", [](const Model& m) { return m.scene().contact.layer_thickness_m; },
     becomes(0.0005)},
    {"contact.simbody.dissipation_s_per_m", "2", [](const Model& m) { return m.scene().contact.dissipation_s_per_m; },
     becomes(2.0)},
    {"contact.simbody.transition_speed_mps", "0.001",
     [](const Model& m) { return m.scene().contact.transition_velocity_mps; }, becomes(0.001)},
};

}  // namespace

TEST_CASE("the Simbody-only scene-file fields reach the Simbody scene (Peg-3D)") {
    check_rows(std::string(AOBEST_SCENE_DIR) + "/peg-3d.json", rows, build);
}

TEST_CASE("every documented member of contact.simbody has a row here, and every row is documented") {
    std::set<std::string> rows_in_section;
    for (const std::string& member : members_of(rows))
        if (is_backend_setting(member)) rows_in_section.insert(member);
    CHECK(rows_in_section == documented_settings(std::string(AOBEST_DOCS_DIR) + "/scene-files.md", "simbody"));
    CHECK(rows_in_section.size() >= 6);
}
