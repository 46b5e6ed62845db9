#pragma once
// A plan's page written from a scene runner (aobest-view, --html of
// aobest-plan and the demo): replays the plan on the runner's dynamics
// (plan_trace.hpp) and writes the page (html_view.hpp).

#include "cli.hpp"
#include "html_view.hpp"
#include "output_file.hpp"
#include "scenes.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace aobest::bench {

/// --html FILE and --fresh M (the rate is the trajectory's --rate where a tool has one).
inline void add_page_flags(CLI::App& app, std::string& html, std::size_t& fresh, const std::string& default_html) {
    app.add_option("--html", html,
                   "write the plan's page, a self-contained 3D view that opens offline in a browser" +
                       (default_html.empty() ? std::string() : " (default: " + default_html + ")"))
        ->type_name("FILE");
    app.add_option("--fresh", fresh, "fresh Monte-Carlo grasps shown on the page, coloured by outcome")
        ->type_name("M")
        ->check(whole_number(0, 1000))
        ->capture_default_str();
}

/// Refuses, before planning, a page that could not be written or is one of `inputs`.
inline void require_writable_page(const std::string& html, const InputFiles& inputs) {
    require_pages_available("--html");
    require_writable(html, "--html", inputs);
}

/// The plan whose page is written: its controls and how its planning
/// particles were drawn (as run_query draws them).
struct PagePlan {
    std::vector<SetPointRamp> controls;
    std::size_t particles = 10;
    std::uint64_t seed = 1;
    bool nominal = false;  ///< EST's one nominal particle
};

struct PageSummary {
    std::size_t bytes = 0;
    std::size_t samples = 0;
    std::size_t fresh = 0;
    std::size_t fresh_successes = 0;              ///< strict
    std::size_t fresh_successes_as_executed = 0;
};

/// Replays `plan` on `runner` at `rate_hz` with `fresh` grasps (those of the
/// plan's evaluation seed) and writes its page to `path`, with the contact
/// points of `contacts`.
inline PageSummary write_plan_page(const std::string& path, const SceneRunner& runner, const SceneFile& file,
                                   const PagePlan& plan, std::size_t fresh, double rate_hz,
                                   TrajectoryMetadata metadata, PageContacts contacts = PageContacts::planning) {
    const PlanReplay replay = runner.replay(plan.controls, plan.particles, plan.seed, plan.nominal, fresh,
                                            evaluation_seed(plan.seed), rate_hz);
    PageSummary summary;
    summary.samples = replay.set_points.size();
    summary.fresh = fresh;
    for (std::size_t i = 0; i < replay.fresh.strict.size(); ++i) {
        summary.fresh_successes += replay.fresh.strict[i] == GraspOutcome::success ? 1U : 0U;
        summary.fresh_successes_as_executed += replay.fresh.as_executed[i] == GraspOutcome::success ? 1U : 0U;
    }
    metadata.insert(metadata.end(), {{"replayed_on", runner.backend},
                                     {"fresh_grasps", std::uint64_t{fresh}},
                                     {"fresh_success_strict", std::uint64_t{summary.fresh_successes}},
                                     {"fresh_success_as_executed", std::uint64_t{summary.fresh_successes_as_executed}}});
    const Json data = page_data(file, replay, metadata, rate_hz, "--html", contacts);
    summary.bytes = write_page(path, "--html", data, runner.scene + " on " + runner.backend);
    return summary;
}

}  // namespace aobest::bench
