#include "aobest/io/json.hpp"
#include "aobest/io/trajectory_export.hpp"
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

using namespace aobest;
using namespace aobest::test;

namespace {

std::vector<SetPointRamp> some_controls() {
    Twist a = Twist::Zero(), b = Twist::Zero();
    a[0] = 0.02;
    a[4] = 0.1;
    b[2] = -0.03;
    return {{a, 0.25}, {b, 0.1}, {Twist::Zero(), 0.153}};
}

}  // namespace

TEST_CASE("the 200 Hz resampling follows the set point the dynamics drove") {
    const AnalyticDynamics dyn = peg_dynamics();
    Rng rng(2);
    const ParticleBelief start =
        sample_start_belief(Pose{}, GraspNoise{}, DofProjection::planar3, 2, rng);
    const auto controls = some_controls();
    auto ws = dyn.make_workspace();
    const auto replayed = replay(dyn, start, controls, ws);

    const auto samples = resample_set_points(start.set_point, controls, dyn.time_step(), 200.0);
    // 0.503 s of plan: samples at 0, 5 ms, …, 500 ms, and the end itself.
    REQUIRE(samples.size() == 102);
    CHECK(samples[1].time_s == doctest::Approx(0.005));
    CHECK(samples.back().time_s == doctest::Approx(0.503));
    CHECK(pose_distance(samples.front().pose, start.set_point.pose, 1.0) == 0.0);
    // At the knots the samples match the beliefs' set points.
    const SetPoint& knot1 = replayed.beliefs[1].set_point;  // t = 0.25 s = sample 50
    CHECK(pose_distance(samples[50].pose, knot1.pose, 1.0) < 1e-12);
    CHECK((samples[50].twist - knot1.twist).norm() < 1e-12);
    const SetPoint& end = replayed.beliefs.back().set_point;
    CHECK(pose_distance(samples.back().pose, end.pose, 1.0) < 1e-15);
    // Twists ramp linearly: halfway through the first segment, half the end twist.
    CHECK(samples[25].twist[0] == doctest::Approx(0.01));
}

TEST_CASE("CSV and JSON exports carry the metadata and one row per sample") {
    const auto samples = resample_set_points(SetPoint{}, some_controls(), 0.001, 200.0);
    const TrajectoryMetadata meta{{"scene", "toy-peg"}, {"seed", "7"}, {"cost", "0.15"}};
    std::ostringstream csv;
    write_trajectory_csv(csv, samples, meta);
    const std::string text = csv.str();
    CHECK(text.rfind("# scene: toy-peg\n", 0) == 0);
    CHECK(text.find(std::string(trajectory_columns) + "\n") != std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\n') == static_cast<long>(meta.size() + 1 + samples.size()));

    std::ostringstream js;
    write_trajectory_json(js, samples, meta);
    const json::Value doc = json::parse(js.str());
    REQUIRE(doc.find("samples") != nullptr);
    CHECK(std::get<json::Array>(doc.find("samples")->data).size() == samples.size());
    CHECK(std::get<json::Array>(doc.find("columns")->data).size() == 14);
    CHECK(std::get<std::string>(doc.find("metadata")->find("seed")->data) == "7");
}

TEST_CASE("the JSON export can carry the controls, bit for bit, so that a plan can be replayed from it") {
    const auto controls = some_controls();
    const auto samples = resample_set_points(SetPoint{}, controls, 0.001, 200.0);
    std::ostringstream js;
    write_trajectory_json(js, samples, {{"scene", "toy-peg"}}, controls);
    const json::Value doc = json::parse(js.str());
    REQUIRE(doc.find("controls") != nullptr);
    const auto& rows = std::get<json::Array>(doc.find("controls")->data);
    REQUIRE(rows.size() == controls.size());
    for (std::size_t i = 0; i < controls.size(); ++i) {
        const auto& row = std::get<json::Array>(rows[i].data);
        REQUIRE(row.size() == 7);
        for (Eigen::Index c = 0; c < 6; ++c)
            CHECK(std::get<double>(row[static_cast<std::size_t>(c)].data) == controls[i].end_twist[c]);
        CHECK(std::get<double>(row[6].data) == controls[i].duration_s);
    }
    std::ostringstream without;
    write_trajectory_json(without, samples, {{"scene", "toy-peg"}});
    CHECK(json::parse(without.str()).find("controls") == nullptr);
}

TEST_CASE("the JSON export escapes names as JSON does: a quote and a newline read back the same") {
    const std::string name = "toy \"peg\"\n";
    const auto samples = resample_set_points(SetPoint{}, some_controls(), 0.001, 200.0);
    std::ostringstream js;
    write_trajectory_json(js, samples, {{"scene", name}, {"scene_file", std::string("C:\\scenes\ttab.json")}},
                          some_controls());
    const nlohmann::json doc = nlohmann::json::parse(js.str());
    CHECK(doc["metadata"]["scene"] == name);
    CHECK(doc["metadata"]["scene_file"] == "C:\\scenes\ttab.json");
    // The scene reader agrees.
    CHECK(std::get<std::string>(json::parse(js.str()).find("metadata")->find("scene")->data) == name);
}

TEST_CASE("the JSON export writes numbers as JSON numbers: counts and seeds whole, the rest as doubles") {
    const auto samples = resample_set_points(SetPoint{}, some_controls(), 0.001, 200.0);
    const std::uint64_t seed = std::numeric_limits<std::uint64_t>::max();  // beyond a double's whole numbers
    std::ostringstream js;
    write_trajectory_json(js, samples, {{"scene", "toy-peg"}, {"particles", std::uint64_t{10}}, {"seed", seed},
                                        {"cost", 0.15}});
    const nlohmann::json doc = nlohmann::json::parse(js.str());
    const nlohmann::json& meta = doc["metadata"];
    CHECK(meta["particles"].is_number_unsigned());
    CHECK(meta["particles"].get<std::uint64_t>() == 10);
    CHECK(meta["seed"].get<std::uint64_t>() == seed);
    CHECK(meta["cost"].is_number_float());
    CHECK(meta["cost"].get<double>() == 0.15);
    CHECK(meta["scene"].is_string());
    for (const auto& row : doc["samples"])
        for (const auto& x : row) CHECK(x.is_number());
    // The members keep their order.
    CHECK(js.str().find("\"scene\": \"toy-peg\",\n    \"particles\": 10,") != std::string::npos);
}

TEST_CASE("the exports refuse a NaN or an infinity, naming where it is, and write nothing") {
    const auto controls = some_controls();
    const auto samples = resample_set_points(SetPoint{}, controls, 0.001, 200.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::ostringstream js;
    CHECK_THROWS_WITH_AS(write_trajectory_json(js, samples, {{"scene", "toy-peg"}, {"rollout_success", nan}}),
                         doctest::Contains("metadata.rollout_success: value nan"), InvalidInput);
    auto bad_samples = samples;
    bad_samples[3].pose.position.y() = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH_AS(write_trajectory_json(js, bad_samples, {}), doctest::Contains("samples[3].y_m: value inf"),
                         InvalidInput);
    auto bad_controls = controls;
    bad_controls[1].end_twist[4] = nan;
    CHECK_THROWS_WITH_AS(write_trajectory_json(js, samples, {}, bad_controls),
                         doctest::Contains("controls[1][4]: value nan"), InvalidInput);
    std::ostringstream csv;
    CHECK_THROWS_WITH_AS(write_trajectory_csv(csv, bad_samples, {}), doctest::Contains("samples[3].y_m"),
                         InvalidInput);
    CHECK(js.str().empty());
    CHECK(csv.str().empty());
}

TEST_CASE("the CSV keeps each metadata entry on its line: a newline in a name is escaped, a comma harmless") {
    const auto samples = resample_set_points(SetPoint{}, some_controls(), 0.001, 200.0);
    std::ostringstream csv;
    write_trajectory_csv(csv, samples, {{"scene", "toy \"peg\",\nx_m,y_m"}, {"particles", std::uint64_t{10}}});
    const std::string text = csv.str();
    CHECK(text.rfind("# scene: toy \"peg\",\\nx_m,y_m\n# particles: 10\n" + std::string(trajectory_columns) + "\n",
                     0) == 0);
    CHECK(std::count(text.begin(), text.end(), '\n') == static_cast<long>(2 + 1 + samples.size()));
}

TEST_CASE("the JSON export refuses a name that is not UTF-8, or a key given twice, naming the field") {
    std::ostringstream js;
    CHECK_THROWS_WITH_AS(write_trajectory_json(js, {}, {{"scene_file", std::string("pl\xff.json")}}),
                         doctest::Contains("metadata.scene_file"), InvalidInput);
    CHECK_THROWS_WITH_AS(write_trajectory_json(js, {}, {{"seed", std::uint64_t{1}}, {"seed", std::uint64_t{2}}}),
                         doctest::Contains("metadata.seed: is given twice"), InvalidInput);
    CHECK(js.str().empty());
}
