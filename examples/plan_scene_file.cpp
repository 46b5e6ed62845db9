// Plan a scene file on Bullet and write the robot-ready trajectory: the
// library's public headers only, the steps a user's own program takes.
// (aobest-plan, in the benchmark harness, is the same with a command line,
// a progress line and more options.)
//
//   aobest-plan-scene-file examples/scenes/peg-3d.json [SECONDS] [OUT_PREFIX] [robust] [--strict-scene]
//
// checks the part's play at the goal against the goal ball and prints any
// warning (docs/scene-files.md; --strict-scene: refuses the scene instead),
// then plans with AO-B-EST for SECONDS (default: the file's budget), or with
// `robust` the library's most robust configuration (RobustOptions::robust(),
// 60 000 expansions: minutes), and writes OUT_PREFIX.csv (default
// peg-3d-plan.csv): time, pose and twist of the controlled frame at 200 Hz,
// for the robot's Cartesian impedance.

#include <aobest/aobest.hpp>
#include <aobest/assembly/goal_play.hpp>
#include <aobest/backends/bullet/from_scene_file.hpp>
#include <aobest/io/scene_file.hpp>
#include <aobest/io/scene_problem.hpp>
#include <aobest/io/trajectory_export.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

int main(int argc, char** argv) try {
    std::vector<std::string> args(argv + 1, argv + argc);
    const auto strict = std::find(args.begin(), args.end(), "--strict-scene");
    const bool strict_scene = strict != args.end();
    if (strict_scene) args.erase(strict);
    if (args.empty()) {
        std::fprintf(stderr, "usage: aobest-plan-scene-file SCENE.json [SECONDS] [OUT_PREFIX] [robust] [--strict-scene]\n");
        return 2;
    }
    const aobest::SceneFile file = aobest::load_scene_file(args[0]);
    const std::string prefix = args.size() > 2 ? args[2] : file.task.name + "-plan";
    const bool robust = args.size() > 3 && args[3] == "robust";

    // The model plans are judged on (the file's step) and the one the
    // planner integrates (planner.time_step_s, with the planning margins).
    // Concave mesh objects are cut into convex pieces: say so, once.
    bool cuts_said = false;
    const auto problem = aobest::make_problem(file, [&](const aobest::SceneFile& f) {
        std::vector<aobest::MeshDecompositionReport> cuts;
        aobest::bullet::BulletScene scene = aobest::bullet::scene_from(f, &cuts);
        for (const auto& cut : cuts)
            if (!cuts_said) std::fprintf(stderr, "%s\n", cut.sentence().c_str());
        cuts_said = true;
        return aobest::bullet::BulletEngine(std::move(scene));
    });

    // Where the part can rest against a wall outside the goal ball, the
    // particles that do lie outside it: say so before spending the budget.
    const aobest::GoalPlay play = aobest::check_goal_play(problem.judged.engine(), file.task.goal, file.task.dof);
    for (const std::string& warning : play.warnings)
        std::fprintf(stderr, "aobest-plan-scene-file: warning: %s\n", warning.c_str());
    if (strict_scene && !play.warnings.empty()) {
        std::fprintf(stderr, "aobest-plan-scene-file: --strict-scene: the goal check warns: not planned\n");
        return 2;
    }

    // AO-B-EST over N grasps drawn from the uncertainty (the paper's
    // Algorithm 2), or the robust configuration, seeded for a repeatable plan.
    aobest::RobustOptions options = robust ? aobest::RobustOptions::robust() : aobest::RobustOptions{};
    if (!robust) {
        options.planner = aobest::PlannerKind::ao_best;
        options.particles = file.particles;
        options.budget.time_s = file.time_budget_s;
    }
    if (args.size() > 1) options.budget.time_s = std::stod(args[1]);
    const auto result = aobest::plan_robust(problem, options, /*seed=*/1);
    if (!result.solved()) {
        std::printf("%s: no plan within %.3g s (%zu expansions)\n", file.task.name.c_str(), options.budget.time_s,
                    result.iterations);
        return 1;
    }
    const auto& plan = result.plan;
    const auto& judged = problem.judged;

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
