// Plan a scene file with AO-B-EST on Bullet and write the robot-ready
// trajectory: the library's public headers only, the steps a user's own
// program takes. (aobest-plan, in the harness, is the same with a command
// line, a progress line and more options.)
//
//   aobest-plan-scene-file examples/scenes/peg-3d.json [SECONDS] [OUT_PREFIX]
//
// writes OUT_PREFIX.csv (default peg-3d-plan.csv): time, pose and twist of
// the controlled frame at 200 Hz, for the robot's Cartesian impedance.

#include <aobest/aobest.hpp>
#include <aobest/backends/bullet/from_scene_file.hpp>
#include <aobest/io/scene_file.hpp>
#include <aobest/io/trajectory_export.hpp>

#include <cstdio>
#include <fstream>
#include <string>

int main(int argc, char** argv) try {
    if (argc < 2) {
        std::fprintf(stderr, "usage: aobest-plan-scene-file SCENE.json [SECONDS] [OUT_PREFIX]\n");
        return 2;
    }
    const aobest::SceneFile file = aobest::load_scene_file(argv[1]);
    const double seconds = argc > 2 ? std::stod(argv[2]) : file.time_budget_s;
    const std::string prefix = argc > 3 ? argv[3] : file.task.name + "-plan";

    // The engine the planner integrates (at planner.time_step_s, with the
    // planning margins) and the one plans are judged on (the file's step).
    using Engine = aobest::bullet::BulletEngine;
    const auto planning = aobest::make_planning_dynamics(Engine(aobest::bullet::scene_from(file.planning_scene())),
                                                         file.task);
    const auto judged = aobest::make_dynamics(Engine(aobest::bullet::scene_from(file)), file.task);

    // B-EST over N grasps drawn from the uncertainty, made optimal by AO-x.
    const std::uint64_t seed = 1;
    auto planner = aobest::make_best(planning, file.task, file.task.start_belief(file.particles, seed), seed);
    aobest::Termination stop(seconds);
    const auto result = aobest::ao_x(planner, stop);
    if (!result.solved()) {
        std::printf("%s: no plan within %.3g s (%zu expansions)\n", file.task.name.c_str(), seconds,
                    planner.iterations());
        return 1;
    }
    const auto& plan = result.best;

    // Fresh grasps the planner never saw: the share the plan assembles.
    auto workspace = judged.make_workspace();
    const aobest::EvaluationResult evaluation =
        aobest::evaluate_plan(judged, plan.controls, file.task.start_distribution(),
                              aobest::ParticleGoalBall(file.task.goal), 100, /*seed=*/7, workspace);

    const auto samples = aobest::resample_set_points(aobest::SetPoint{file.task.start, aobest::Twist::Zero()},
                                                     plan.controls, file.time_step_s, 200.0);
    std::ofstream csv(prefix + ".csv");
    aobest::write_trajectory_csv(csv, samples, {{"scene", file.task.name}, {"cost", plan.cost}});
    std::printf("%s: cost %.4f, %.2f s of motion; %.0f %% of 100 fresh grasps assembled (strict), %.0f %% as "
                "executed; wrote %s.csv (%zu set points at 200 Hz)\n",
                file.task.name.c_str(), plan.cost, plan.duration_s(), 100.0 * evaluation.success_rate(),
                100.0 * evaluation.success_rate_as_executed(), prefix.c_str(), samples.size());
    return csv ? 0 : 1;
} catch (const std::exception& e) {  // aobest::InvalidInput names the field; std::stod a bad SECONDS
    std::fprintf(stderr, "aobest-plan-scene-file: %s\n", e.what());
    return 2;
}
