// The Bullet backend in the tools' backend registry (scenes.hpp). Its
// settings reader needs no Bullet, so a file's `contact.bullet` is checked
// even where Bullet was not found; the runner only where it was
// (AOBEST_BENCH_WITH_BULLET, examples/CMakeLists.txt).

#include "scenes.hpp"

#include <aobest/backends/bullet/settings.hpp>
#ifdef AOBEST_BENCH_WITH_BULLET
#include <aobest/backends/bullet/from_scene_file.hpp>
#endif

namespace {

using namespace aobest;

bench::Backend bullet_backend() {
    bench::Backend backend{"bullet", [](const SceneFile& f) { (void)bullet::read_settings(f); }, {},
                           /*runs_shipped_scenes=*/true, /*restrictions=*/{}};
#ifdef AOBEST_BENCH_WITH_BULLET
    backend.make = bench::runner_of<bullet::BulletEngine>("bullet", [](const SceneFile& f) {
        std::vector<MeshDecompositionReport> cuts;
        bullet::BulletScene scene = bullet::scene_from(f, &cuts);
        for (const auto& cut : cuts) bench::say_once(cut.sentence());
        return scene;
    });
#endif
    return backend;
}

const bench::BackendRegistration registration{bullet_backend()};

}  // namespace
