// The Simbody backend in the tools' backend registry (scenes.hpp). Its
// settings reader needs no Simbody, so a file's `contact.simbody` is checked
// even where Simbody was not found; the runner only where it was
// (AOBEST_BENCH_WITH_SIMBODY, examples/CMakeLists.txt).

#include "scenes.hpp"

#include <aobest/backends/simbody/scene_restrictions.hpp>
#include <aobest/backends/simbody/settings.hpp>
#ifdef AOBEST_BENCH_WITH_SIMBODY
#include <aobest/backends/simbody/from_scene_file.hpp>
#endif

namespace {

using namespace aobest;

bench::Backend simbody_backend() {
    bench::Backend backend{"simbody", [](const SceneFile& f) { (void)simbody::read_settings(f); }, {},
                           /*runs_shipped_scenes=*/true, simbody::require_supported};
#ifdef AOBEST_BENCH_WITH_SIMBODY
    backend.make =
        bench::runner_of<simbody::SimbodyEngine>("simbody", [](const SceneFile& f) { return simbody::scene_from(f); });
#endif
    return backend;
}

const bench::BackendRegistration registration{simbody_backend()};

}  // namespace
