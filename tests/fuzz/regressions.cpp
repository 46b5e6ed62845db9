// Every input kept in tests/fuzz/regressions/ (inputs the fuzzers of .ci/fuzz
// found or kept) through the fuzz targets' own code (fuzz_checks.hpp): each
// must end accepted, or refused with json::ParseError or aobest::InvalidInput
// and a message; a `Finding` or any other exception fails the test. Also the
// JSON reader's fixes made on the way, checked directly.
#include "fuzz_checks.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

std::vector<std::filesystem::path> kept_inputs(const char* dir = AOBEST_FUZZ_REGRESSION_DIR) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

std::string bytes_of(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class Check>
void run_each(Check check) {
    const auto files = kept_inputs(AOBEST_FUZZ_REGRESSION_DIR);
    REQUIRE(files.size() >= 1);
    for (const auto& file : files) {
        INFO("input: ", file.string());
        try {
            const aobest::fuzz::Outcome outcome = check(bytes_of(file));
            if (!outcome.accepted) CHECK_FALSE(outcome.message.empty());
        } catch (const std::exception& e) {
            const std::string what = std::string("threw ") + e.what();
            FAIL_CHECK(what);
        } catch (...) {
            FAIL_CHECK("threw something that is no std::exception");
        }
    }
}

std::string json_error(const std::string& text) {
    try {
        (void)aobest::json::parse(text, "f.json");
    } catch (const aobest::json::ParseError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("fuzz regressions: each kept input through fuzz_json's checks") {
    run_each([](const std::string& text) { return aobest::fuzz::check_json(text); });
}

TEST_CASE("fuzz regressions: each kept input through fuzz_scene's checks") {
    run_each([](const std::string& text) { return aobest::fuzz::check_scene(text); });
}

TEST_CASE("fuzz regressions: the shipped scenes are accepted and pass the checks of an accepted scene") {
    for (const auto& entry : std::filesystem::directory_iterator(AOBEST_SCENE_DIR)) {
        if (entry.path().extension() != ".json") continue;
        INFO("scene: ", entry.path().string());
        aobest::fuzz::Outcome outcome;
        CHECK_NOTHROW(outcome = aobest::fuzz::check_scene(bytes_of(entry.path())));
        CHECK(outcome.accepted);
        CHECK_NOTHROW(outcome = aobest::fuzz::check_json(bytes_of(entry.path())));
        CHECK(outcome.accepted);
    }
}

TEST_CASE("the JSON reader reads a number too close to zero as zero, and refuses only one too large") {
    using aobest::json::parse;
    CHECK(std::get<double>(parse("1e-400").data) == 0.0);
    CHECK_FALSE(std::signbit(std::get<double>(parse("1e-400").data)));
    CHECK(std::signbit(std::get<double>(parse("-0.00001e-320").data)));
    CHECK(std::get<double>(parse("3e-324").data) > 0.0);  // the smallest subnormal, not zero
    CHECK(json_error("[1e400]") == "f.json:1: number 1e400 is beyond a double's range");
    CHECK(json_error("[-12345678901234567890e300]").find("beyond a double's range") != std::string::npos);
    CHECK(json_error("[1" + std::string(400, '0') + "]").find("beyond a double's range") != std::string::npos);
    CHECK(std::get<double>(parse("0." + std::string(400, '0') + "1").data) == 0.0);
}

TEST_CASE("the JSON reader's messages show file content escaped and shortened") {
    CHECK(json_error(std::string("[\"a\\") + '\0' + "\"]") == "f.json:1: unknown escape '\\\\u0000' in a string");
    CHECK(json_error("[\x01]") == "f.json:1: expected a value, found '\\u0001'");
    CHECK(json_error("[\xff]") == "f.json:1: expected a value, found '\\xff'");
    CHECK(json_error("{\"\\u0000\\u001b[2J\": 1, \"\\u0000\\u001b[2J\": 2}") ==
          "f.json:1: member \"\\u0000\\u001b[2J\" appears twice");
    const aobest::json::Value v = aobest::json::parse("\"" + std::string(200, 'x') + "\\n\"");
    CHECK(v.describe() == "\"" + std::string(80, 'x') + "...\"");
    CHECK(aobest::json::parse("\"tab\\there \\\"q\\\" \\u00e9\"").describe() == "\"tab\\there \\\"q\\\" \xc3\xa9\"");
    CHECK(aobest::json::printable("\xc3\xa9\xc3") == "\xc3\xa9\\xc3");
}

TEST_CASE("the JSON reader finds a member given twice in an object of 300000 members within seconds") {
    std::string text = "{";
    for (int i = 0; i < 300'000; ++i) text += (i == 0 ? "\"" : ",\"") + std::to_string(i) + "\":0";
    const auto start = std::chrono::steady_clock::now();
    CHECK(std::get<aobest::json::Object>(aobest::json::parse(text + "}").data).size() == 300'000);
    CHECK(json_error(text + ",\"299999\":1}") == "f.json:1: member \"299999\" appears twice");
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(20));  // was quadratic: hours
}
