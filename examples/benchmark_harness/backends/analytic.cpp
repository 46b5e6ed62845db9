// The analytic backend in the tools' backend registry (scenes.hpp). It has no
// settings of its own, so a section `contact.analytic` must be empty.

#include "scenes.hpp"

#include <aobest/backends/analytic/from_scene_file.hpp>

namespace {

using namespace aobest;

const bench::BackendRegistration analytic_backend{
    {"analytic", {},
     bench::runner_of<analytic::PlanarBoxEngine>("analytic", [](const SceneFile& f) { return analytic::scene_from(f); }),
     /*runs_shipped_scenes=*/false, analytic::require_supported}};

}  // namespace
