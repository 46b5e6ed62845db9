// The floor engine added to the tools' backend registry: the one source a
// downstream engine brings. Linked with aobest-bench's main and the shipped
// backends, it makes `aobest-bench --backend floor` (tests/CMakeLists.txt).

#include "floor_scene_file.hpp"

#include "scenes.hpp"

namespace {

const aobest::bench::BackendRegistration floor_backend{
    {"floor", [](const aobest::SceneFile& f) { (void)downstream::read_settings(f); },
     aobest::bench::runner_of<downstream::FloorEngine>("floor", [](const aobest::SceneFile& f) {
         return downstream::scene_from(f);
     }),
     /*runs_shipped_scenes=*/false, /*restrictions=*/{}}};

}  // namespace
