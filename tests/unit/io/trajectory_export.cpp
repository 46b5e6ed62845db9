#include "aobest/io/json.hpp"
#include "aobest/io/trajectory_export.hpp"
#include "support/analytic_fixtures.hpp"

#include <doctest/doctest.h>

#include <sstream>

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
