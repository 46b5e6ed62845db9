// aobest-view: a plan's page, one self-contained HTML file with a 3D view of
// the scene, the set-point path and the particle clouds over time, which
// opens offline from disk in a browser. Reads a plan that aobest-plan or the
// demo wrote (PREFIX.json), replays it on a backend (by default the one it
// was planned on) and writes the page.
//
//   aobest-view --plan peg-3d-demo.json [--scene-file SCENE.json] [--backend simbody]
//               [--fresh 50] [--rate 200] [--contacts planning] [--threads 2] [--html peg-3d-demo.html]

#include "cli.hpp"
#include "plan_file.hpp"
#include "plan_page.hpp"
#include "scenes.hpp"

#include <cstdio>
#include <thread>

namespace {

using namespace aobest;
using namespace aobest::bench;

// A whole number, as plans write it, or as text (plans written before
// their numbers were JSON numbers).
[[nodiscard]] std::uint64_t metadata_number(const PlanFile& plan, const std::string& key, const std::string& path) {
    if (const auto* whole = std::get_if<std::uint64_t>(&plan.metadata.at(key))) return *whole;
    const std::string text = plan.meta(key);
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    const bool is_text = std::holds_alternative<std::string>(plan.metadata.at(key));
    if (!is_text || error != std::errc{} || end != text.data() + text.size())
        throw UsageError("--plan: '" + path + "' metadata \"" + key + "\" is " + (is_text ? "'" + text + "'" : text) +
                         ", not a whole number");
    return value;
}

int run(int argc, char** argv) {
    CommandLine app("aobest-view",
                    "Writes a plan's page: one self-contained HTML file with a 3D view of the scene, the set-point "
                    "path, the planning particles and fresh grasps over time, that opens offline in a browser.");
    std::string plan_path;
    std::string scene_path;
    std::string backend;
    std::string html;
    std::size_t fresh = 50;
    double rate = 200.0;
    std::size_t threads = std::max(1U, std::thread::hardware_concurrency());
    PageContacts contacts = PageContacts::planning;
    app.add_option("--plan", plan_path, "a plan's PREFIX.json, as aobest-plan and aobest-demo write it")
        ->type_name("PLAN.json")
        ->required();
    app.add_option("--scene-file", scene_path,
                   "the scene file (default: the plan's scene_file, else the shipped scene it names)")
        ->type_name("PATH");
    app.add_option("--backend", backend, "replay on this backend (default: the one the plan was made on)")
        ->type_name("B");
    add_page_flags(app, html, fresh, "PLAN.html");
    app.add_option("--rate", rate, "samples per second of motion on the page")
        ->type_name("HZ")
        ->check(positive_number())
        ->capture_default_str();
    add_choice(app, "--contacts", contacts,
               {{"planning", PageContacts::planning}, {"all", PageContacts::all}, {"none", PageContacts::none}},
               "whose contact points the page carries: planning (the planning particles'), all (the fresh grasps' "
               "too: 1.3 MB more for Peg-3D's 50), none");
    add_threads_flag(app, threads, "threads of the replayed particles");
    if (!app.read(argc, argv)) return 0;

    const PlanFile plan = read_plan_file(plan_path);
    if (html.empty()) {
        const bool json_suffix = plan_path.size() > 5 && plan_path.ends_with(".json");
        html = (json_suffix ? plan_path.substr(0, plan_path.size() - 5) : plan_path) + ".html";
    }
    if (scene_path.empty()) scene_path = plan.meta("scene_file");
    if (scene_path.empty()) scene_path = shipped_scene(plan.meta("scene"));
    if (backend.empty()) backend = plan.meta("backend");
    const SceneFile file = load_scene_file(scene_path, restrictions_of(backend));
    InputFiles inputs = scene_inputs(file);
    inputs.push_back({"the --plan file", plan_path});
    require_writable_page(html, inputs);
    const auto runner = scene_file_runner(scene_path, backend, on_threads(threads));
    if (!runner) throw UsageError("--backend: value '" + backend + "' is not a backend of this build");

    PagePlan page_plan;
    page_plan.controls = plan.controls;
    page_plan.nominal = plan.meta("planner") == "est";
    page_plan.particles = static_cast<std::size_t>(metadata_number(plan, "particles", plan_path));
    page_plan.seed = metadata_number(plan, "seed", plan_path);
    TrajectoryMetadata metadata;
    for (const char* key : {"scene", "backend", "planner", "particles", "seed", "cost", "duration_s", "rollout_success"})
        if (const auto at = plan.metadata.find(key); at != plan.metadata.end())
            metadata.emplace_back(key, at->second);  // backend: the one it was planned on
    metadata.emplace_back("scene_file", scene_path);
    const PageSummary page = write_plan_page(html, *runner, file, page_plan, fresh, rate, metadata, contacts);
    std::printf("%s on %s: %zu samples at %.0f Hz, %zu planning particles, %zu fresh grasps (%zu succeed strict, %zu "
                "as executed)\nwrote %s (%.1f kB)\n",
                runner->scene.c_str(), backend.c_str(), page.samples, rate, page_plan.nominal ? 1 : page_plan.particles,
                page.fresh, page.fresh_successes, page.fresh_successes_as_executed, html.c_str(),
                static_cast<double>(page.bytes) / 1000.0);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-view", [&] { return run(argc, argv); });
}
