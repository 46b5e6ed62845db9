// plan_robust (assembly/robust_planning.hpp) makes the plans the benchmark
// harness made before it moved into the library, bit for bit: the controls'
// hashes below were printed by aobest-bench's query code as it stood then
// (run_query through the scene registry, on one thread) for the same scene
// files, options and seeds, and each case rejects and restarts on the way
// (the candidates counts), so adoption, replay and AO-x with the check all
// take part. The toy peg's were printed again by plan_robust when the
// analytic engine's friction changed (it now holds a part below μ N); they
// pin those plans from then on, and the Bullet cases still carry the
// comparison with the harness.
#include "aobest/aobest.hpp"
#include "aobest/backends/analytic/from_scene_file.hpp"
#include "aobest/backends/bullet/from_scene_file.hpp"
#include "aobest/io/scene_problem.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

using namespace aobest;

namespace {

// FNV-1a over the bits of every control's duration and end twist.
std::uint64_t controls_hash(const std::vector<SetPointRamp>& controls) {
    std::uint64_t h = 1469598103934665603ULL;
    auto mix = [&](double d) {
        unsigned char bytes[sizeof d];
        std::memcpy(bytes, &d, sizeof d);
        for (const unsigned char c : bytes) {
            h ^= c;
            h *= 1099511628211ULL;
        }
    };
    for (const SetPointRamp& u : controls) {
        mix(u.duration_s);
        for (Eigen::Index i = 0; i < u.end_twist.size(); ++i) mix(u.end_twist[i]);
    }
    return h;
}

// The seeds of a campaign's first three queries (seed 21, line 0).
std::uint64_t query_seed(std::size_t query) { return Rng::derive_seed(Rng::derive_seed(21, 0), query); }

struct Case {
    const char* scene;
    PlannerKind planner;
    std::size_t particles, expansions, grasps;
    double min_success;
    std::size_t adopt;
    bool replay;
    double hold_s;
    std::size_t query;
    std::size_t candidates;
    bool passed;
    std::uint64_t hash;
};

RobustOptions options_of(const Case& c) {
    RobustOptions options;
    options.planner = c.planner;
    options.particles = c.particles;
    if (c.hold_s > 0.0) options.goal_hold_s = c.hold_s;
    options.held_out = {.grasps = c.grasps,
                        .min_success = c.min_success,
                        .reading = EvaluationSemantics::as_executed,
                        .adopt = c.adopt,
                        .replay = c.replay};
    return options;
}

template <class Problem>
void check_case(const Problem& problem, const Case& c) {
    CAPTURE(c.scene);
    CAPTURE(to_string(c.planner));
    CAPTURE(c.query);
    Termination stop(600.0, c.expansions);
    const auto result = plan_robust(problem, options_of(c), query_seed(c.query), stop);
    REQUIRE(result.solved());
    CHECK(result.check.candidates == c.candidates);
    CHECK(result.check.passed == c.passed);
    CHECK(controls_hash(result.plan.controls) == c.hash);
}

SceneFile shipped(const std::string& name) {
    SceneFile file = load_scene_file(std::string(AOBEST_SCENE_DIR) + "/" + name + ".json");
    file.task.assembly.threads = 1;
    return file;
}

}  // namespace

TEST_CASE("plan_robust makes the harness's plans on the toy peg (analytic), bit for bit") {
    const SceneFile file = shipped("toy-peg");
    const auto problem =
        make_problem(file, [](const SceneFile& f) { return analytic::PlanarBoxEngine(analytic::scene_from(f)); });
    for (const Case& c : {
             Case{"toy-peg", PlannerKind::best, 10, 20000, 20, 0.96, 3, true, 0.8, 0, 2, true, 0x3030224666a352d7ULL},
             Case{"toy-peg", PlannerKind::ao_best, 10, 20000, 20, 0.96, 3, true, 0.8, 0, 5, true, 0x652ec146a45b605bULL},
             Case{"toy-peg", PlannerKind::best, 10, 20000, 20, 0.96, 0, false, 0.0, 0, 5, true, 0xa13e6d6e54e13a93ULL},
         })
        check_case(problem, c);
}

TEST_CASE("plan_robust makes the harness's plans on Peg-3D (Bullet), bit for bit") {
    const SceneFile file = shipped("peg-3d");
    const auto problem =
        make_problem(file, [](const SceneFile& f) { return bullet::BulletEngine(bullet::scene_from(f)); });
    for (const Case& c : {
             Case{"peg-3d", PlannerKind::best, 4, 4000, 50, 1.0, 3, true, 0.8, 0, 5, true, 0xb089650c82ecd31fULL},
             Case{"peg-3d", PlannerKind::best, 4, 4000, 50, 1.0, 3, true, 0.8, 2, 8, true, 0xa36cda93ca008a22ULL},
             Case{"peg-3d", PlannerKind::ao_best, 4, 4000, 50, 1.0, 3, true, 0.8, 1, 11, true, 0x864b1f8e1f8901d5ULL},
             Case{"peg-3d", PlannerKind::best, 4, 4000, 50, 1.0, 0, false, 0.0, 0, 5, false, 0x9f92bd0f5791b735ULL},
         })
        check_case(problem, c);
}
