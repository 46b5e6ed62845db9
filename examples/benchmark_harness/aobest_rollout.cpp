// aobest-rollout: roll the stored plans of one line of a campaign file out
// again, on a backend and scene of one's choice, under both readings of
// success. With the file's own evaluation (same backend, rollouts and scene)
// it reproduces the stored counts, and exits 1 where it does not; with --set
// it asks what a change of the executing model (a finer Simbody mesh, a
// friction) does to the same plans, and with --hold what judging them later
// does (the robot holding the plan's last set point S seconds more).
//
//   aobest-rollout docs/results/table1-spread.json.gz --line peg-5d/ao-best --evaluation simbody-100
//                  [--backend B] [--rollouts M] [--set MEMBER=JSON ...] [--hold S] [--threads T]

#include "cli.hpp"
#include "lever_flags.hpp"
#include "plan_file.hpp"
#include "scenes.hpp"

#include <aobest/io/json.hpp>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace aobest;
using namespace aobest::bench;

// The whole file, gzip-compressed or not (zlib reads both).
std::string read_text(const std::string& path) {
    gzFile in = gzopen(path.c_str(), "rb");
    if (in == nullptr) throw UsageError("campaign file: cannot open '" + path + "'");
    std::string text;
    char buffer[1 << 16];
    int n = 0;
    while ((n = gzread(in, buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
    const bool failed = n < 0;
    gzclose(in);
    if (failed) throw UsageError("campaign file: '" + path + "' is not a readable (gzip or plain) file");
    return text;
}

const json::Value& member(const json::Value& object, const std::string& key, const std::string& where) {
    const json::Value* v = object.find(key);
    if (v == nullptr) throw UsageError("campaign file: " + where + " has no '" + key + "'");
    return *v;
}

double number(const json::Value& object, const std::string& key, const std::string& where) {
    const json::Value& v = member(object, key, where);
    if (!v.is_number()) throw UsageError("campaign file: " + where + "." + key + " is not a number");
    return std::get<double>(v.data);
}

std::string text(const json::Value& object, const std::string& key, const std::string& where) {
    const json::Value& v = member(object, key, where);
    if (!v.is_string()) throw UsageError("campaign file: " + where + "." + key + " is not a string");
    return std::get<std::string>(v.data);
}

const json::Array& array(const json::Value& object, const std::string& key, const std::string& where) {
    const auto* a = std::get_if<json::Array>(&member(object, key, where).data);
    if (a == nullptr) throw UsageError("campaign file: " + where + "." + key + " is not an array");
    return *a;
}

std::vector<SetPointRamp> controls_of(const json::Value& query, const std::string& where) {
    std::vector<SetPointRamp> controls;
    for (const json::Value& segment : array(query, "controls", where)) {
        const std::optional<SetPointRamp> ramp = control_from_json(segment);
        if (!ramp) throw UsageError("campaign file: " + where + ".controls holds a segment that is not 7 numbers");
        controls.push_back(*ramp);
    }
    return controls;
}

int run(int argc, char** argv) {
    CommandLine app("aobest-rollout",
                    "Rolls out again the plans an aobest-campaign file stores for one of its lines: as stored "
                    "(the same engine, rollouts and grasps: a check of the replay) or changed.");
    std::string path;
    std::string line;
    std::string evaluation;
    std::string backend;
    std::size_t rollouts = 0;
    double hold_s = 0.0;
    std::vector<std::pair<std::string, std::string>> extra;
    std::size_t threads = std::max(1U, std::thread::hardware_concurrency());
    app.add_option("CAMPAIGN.json[.gz]", path, "a campaign's JSON file, gzip-compressed or not")->required();
    app.add_option("--line", line,
                   "the line whose plans to roll out, e.g. peg-5d/ao-best (N: its particles, where the file has "
                   "the line for several)")
        ->type_name("SCENE/PLANNER[/N]")
        ->required();
    app.add_option("--evaluation", evaluation,
                   "one of the line's stored evaluations, e.g. simbody-100 (default: the first): its backend, "
                   "rollout count and grasps; its stored counts are printed beside the new ones")
        ->type_name("NAME");
    app.add_option("--backend", backend, "roll out on this backend instead")->type_name("NAME");
    app.add_option("--rollouts", rollouts, "rollouts per plan instead")->type_name("M")->check(whole_number(1));
    add_set_flag(app, extra,
                 "replace a member of the scene file the rollouts run (repeatable), on top of the campaign's own "
                 "--set for lines other than EST's");
    app.add_option("--hold", hold_s,
                   "judge each rollout S seconds after the plan's end, the set point held where the plan left it "
                   "(a whole multiple of the scene's time step; default: at the plan's end, as the paper does)")
        ->type_name("S")
        ->check(positive_number());
    add_threads_flag(app, threads, "threads of the rollouts");
    if (!app.read(argc, argv)) return 0;

    const json::Value doc = json::parse(read_text(path), path);
    const json::Array& groups = array(doc, "groups", "the file");
    std::size_t g = 0;
    for (; g < groups.size(); ++g) {
        const json::Value& group = groups[g];
        const std::string name = text(group, "scene", "group") + "/" + text(group, "planner", "group");
        const std::string with_n = name + "/" + std::to_string(std::lround(number(group, "particles", "group")));
        if (line == name || line == with_n) break;
    }
    if (g == groups.size()) throw UsageError("--line: value '" + line + "' is not a line of " + path);
    const json::Value& group = groups[g];
    const std::string scene = text(group, "scene", "group");
    const bool baseline = text(group, "planner", "group") == "est";

    const json::Array& evaluations = array(group, "evaluations", line);
    std::size_t e = 0;
    if (!evaluation.empty()) {
        while (e < evaluations.size() &&
               !(evaluations[e].is_string() && std::get<std::string>(evaluations[e].data) == evaluation))
            ++e;
        if (e == evaluations.size())
            throw UsageError("--evaluation: value '" + evaluation + "' is not an evaluation of " + line);
    }
    if (evaluations.empty() || !evaluations[e].is_string()) throw UsageError("campaign file: " + line + " has no evaluation");
    // Named as EvaluationSpec::name() writes it: BACKEND-ROLLOUTS.
    const std::string stored_name = std::get<std::string>(evaluations[e].data);
    const auto dash = stored_name.rfind('-');
    const std::string stored_backend = stored_name.substr(0, dash);
    const std::size_t stored_rollouts = std::stoul(stored_name.substr(dash + 1));
    if (backend.empty()) backend = stored_backend;
    if (rollouts == 0) rollouts = stored_rollouts;

    // The scene as the campaign rolled its plans out (campaign.hpp's
    // RunnerCache), then the user's changes.
    RunnerSettings settings = on_threads(threads);
    if (!baseline)
        for (const json::Value& assignment : array(member(doc, "levers", "the file"), "set", "levers")) {
            if (!assignment.is_string()) throw UsageError("campaign file: levers.set holds a value that is not a string");
            settings.overrides.push_back(parse_assignment(std::get<std::string>(assignment.data)));
        }
    settings.overrides.insert(settings.overrides.end(), extra.begin(), extra.end());
    settings.without_contact_spread = backend != text(doc, "backend", "the file");
    const auto runner = find_scene(scene, backend, settings);
    if (!runner) throw UsageError("--backend: no scene '" + scene + "' on backend '" + backend + "' in this build");
    if (hold_s > 0.0 && !whole_steps(hold_s, runner->time_step_s))
        throw UsageError("--hold: value " + aobest::detail::describe(hold_s) + " must be a whole multiple of the " +
                         scene + " scene's time step " + aobest::detail::describe(runner->time_step_s) + " s");
    const bool as_stored = backend == stored_backend && rollouts == stored_rollouts && extra.empty() && hold_s == 0.0;

    const double file_seed = number(doc, "seed", "the file");
    if (!(file_seed >= 0.0 && file_seed <= 9007199254740992.0 && file_seed == std::floor(file_seed)))
        throw UsageError("campaign file: seed " + aobest::detail::describe(file_seed) +
                         " is not a whole number a JSON reader keeps exactly (0 to 2^53)");
    const auto base_seed = static_cast<std::uint64_t>(file_seed);
    const json::Array& queries = array(group, "queries", line);
    std::size_t total = 0, strict = 0, executed = 0, plans = 0, agree = 0, out_of_bounds = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
        const std::string where = line + " query " + std::to_string(q);
        const json::Value* selected = queries[q].find("selected");
        if (!(selected != nullptr && selected->is_bool() && std::get<bool>(selected->data))) continue;
        std::vector<SetPointRamp> controls = controls_of(queries[q], where);
        if (hold_s > 0.0) controls.push_back({Twist::Zero(), hold_s});
        const EvaluationResult r = runner->evaluate(controls, rollouts,
                                                    evaluation_seed(query_seed(base_seed, g, q), e),
                                                    EvaluationSemantics::both);
        const auto stored = [&](const char* key) {
            return std::lround(std::get<double>(array(queries[q], key, where).at(e).data));
        };
        const long stored_strict = stored("successes"), stored_executed = stored("successes_as_executed");
        // Rolled out under tighter bounds (--set assembly.bounds...), a plan
        // may leave them: every rollout stops there and fails.
        const std::string left_bounds =
            r.out_of_bounds > 0 ? "   left the bounds in segment " +
                                      std::to_string(*r.records.front().out_of_bounds_segment) + ": all failed"
                                : "";
        std::printf("query %2zu: %3zu/%zu strict, %3zu/%zu as executed   (stored %s: %ld strict, %ld as executed)%s\n",
                    q, r.successes, r.rollouts, r.successes_as_executed, r.rollouts, stored_name.c_str(), stored_strict,
                    stored_executed, left_bounds.c_str());
        out_of_bounds += r.out_of_bounds > 0 ? 1U : 0U;
        agree += static_cast<long>(r.successes) == stored_strict &&
                 static_cast<long>(r.successes_as_executed) == stored_executed;
        ++plans;
        total += r.rollouts;
        strict += r.successes;
        executed += r.successes_as_executed;
    }
    if (plans == 0) throw UsageError("--line: " + line + " has no selected plan in " + path);
    const std::string held = hold_s > 0.0 ? ", held " + aobest::detail::describe(hold_s) + " s after the plan" : "";
    std::printf("%s on %s%s, %zu plans, %zu rollouts: %.1f %% strict, %.1f %% as executed\n", line.c_str(),
                backend.c_str(), held.c_str(), plans, total, 100.0 * static_cast<double>(strict) / static_cast<double>(total),
                100.0 * static_cast<double>(executed) / static_cast<double>(total));
    if (out_of_bounds > 0)
        std::printf("%zu of %zu plans left the set-point bounds of this scene: their rollouts stopped there and "
                    "count as failures under both readings\n",
                    out_of_bounds, plans);
    if (!as_stored) return 0;
    // The same plans, grasps and engine: anything else is a bug in the replay.
    if (agree == plans) {
        std::printf("as stored: every plan gives the stored counts\n");
        return 0;
    }
    std::printf("as stored: %zu of %zu plans differ from the stored counts\n", plans - agree, plans);
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("aobest-rollout", [&] { return run(argc, argv); });
}
