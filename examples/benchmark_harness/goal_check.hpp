#pragma once
// The goal check before planning (assembly/goal_play.hpp) in the tools: its
// warnings on standard error, and --strict-scene, which makes any warning a
// refusal of the scene.

#include "cli.hpp"
#include "scenes.hpp"

#include <cstdio>
#include <string>

namespace aobest::bench {

/// --strict-scene into `strict`.
inline CLI::Option* add_strict_scene_flag(CLI::App& app, bool& strict) {
    return app.add_flag("--strict-scene", strict,
                        "refuse a scene whose goal check warns (the part's play at the goal against the goal ball, "
                        "docs/scene-files.md), instead of planning it with the warning");
}

/// Prints each warning of the goal check of `runner` as "PROGRAM: warning:
/// SCENE: ..."; with `strict`, then refuses the scene before any planning.
inline void check_goal(const char* program, const SceneRunner& runner, bool strict) {
    const GoalPlay play = runner.goal_play();
    for (const std::string& warning : play.warnings)
        std::fprintf(stderr, "%s: warning: %s: %s\n", program, runner.scene.c_str(), warning.c_str());
    if (strict && !play.warnings.empty())
        throw UsageError("--strict-scene: scene " + runner.scene + " has " + std::to_string(play.warnings.size()) +
                         " goal-check warning(s), above: not planned");
}

}  // namespace aobest::bench
