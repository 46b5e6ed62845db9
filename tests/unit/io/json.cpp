#include "aobest/io/json.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace aobest;

TEST_CASE("the JSON reader keeps values, order and lines") {
    const json::Value v = json::parse("{\n  \"a\": [1, -2.5e-3, true, null],\n  \"b\": {\"c\": \"x\\\"y\"}\n}");
    REQUIRE(v.is_object());
    const json::Value* a = v.find("a");
    REQUIRE(a != nullptr);
    CHECK(a->line == 2);
    const auto& items = std::get<json::Array>(a->data);
    REQUIRE(items.size() == 4);
    CHECK(std::get<double>(items[1].data) == -2.5e-3);
    CHECK(items[2].is_bool());
    CHECK(items[3].is_null());
    CHECK(std::get<std::string>(v.find("b")->find("c")->data) == "x\"y");
    CHECK(v.find("b")->find("c")->line == 3);
    CHECK(v.find("missing") == nullptr);
}

TEST_CASE("JSON syntax errors name the source and the line") {
    auto error_of = [](const char* text) {
        try {
            (void)json::parse(text, "scene.json");
        } catch (const json::ParseError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(error_of("{\n \"a\": 1,\n \"b\" 2\n}") == "scene.json:3: expected ':'");
    CHECK(error_of("{\"a\": 1, \"a\": 2}") == "scene.json:1: member \"a\" appears twice");
    CHECK(error_of("[1, 2") == "scene.json:1: unexpected end of file");
    CHECK(error_of("{\"a\": tru}") == "scene.json:1: unknown literal (expected true, false or null)");
    CHECK(error_of("{\"a\": 1} x") == "scene.json:1: unexpected text after the document");
    CHECK(error_of("\n\n{\"a\": @}") == "scene.json:3: expected a value, found '@'");
}

namespace {

std::string error_of(const std::string& text) {
    try {
        (void)json::parse(text, "scene.json");
    } catch (const json::ParseError& e) {
        return e.what();
    }
    return "no error";
}

std::string string_of(const std::string& text) { return std::get<std::string>(json::parse(text).data); }

}  // namespace

TEST_CASE("JSON strings: \\u escapes become UTF-8, surrogate pairs included") {
    CHECK(string_of(R"("caf\u00e9")") == "caf\xc3\xa9");
    CHECK(string_of(R"("\u20AC")") == "\xe2\x82\xac");
    CHECK(string_of(R"("\ud83d\ude00")") == "\xf0\x9f\x98\x80");
    CHECK(string_of(R"("\u0041\u002f")") == "A/");
    CHECK(string_of("\"caf\xc3\xa9\"") == "caf\xc3\xa9");  // raw UTF-8 is kept as it is
    CHECK(error_of(R"("\ude00")") == "scene.json:1: \\u escape is a lone low surrogate");
    CHECK(error_of(R"("\ud83d x")") == "scene.json:1: \\u escape is a high surrogate without its low half");
    CHECK(error_of(R"("\u12g4")") == "scene.json:1: \\u needs four hex digits");
    CHECK(error_of(R"("\x41")") == "scene.json:1: unknown escape '\\x' in a string");
}

TEST_CASE("JSON strings: invalid UTF-8 and raw control characters are refused") {
    CHECK(error_of("\"\xff\"") == "scene.json:1: invalid UTF-8 in a string");
    CHECK(error_of("\"\xc3\"") == "scene.json:1: invalid UTF-8 in a string");          // cut short
    CHECK(error_of("\"\xc0\xaf\"") == "scene.json:1: invalid UTF-8 in a string");      // overlong '/'
    CHECK(error_of("\"\xed\xa0\x80\"") == "scene.json:1: invalid UTF-8 in a string");  // a surrogate
    CHECK(error_of("\"a\tb\"") == "scene.json:1: control character 9 inside a string (write it escaped)");
}

TEST_CASE("JSON numbers follow RFC 8259, within a double's range") {
    for (const char* bad : {"01", "1.", ".5", "+1", "1e", "-", "1e+", "1.2.3", "-01"}) {
        CAPTURE(bad);
        CHECK(error_of(std::string("[") + bad + "]").find("expected a value") != std::string::npos);
    }
    CHECK(error_of("[1e400]") == "scene.json:1: number 1e400 is beyond a double's range");
    CHECK(std::get<double>(std::get<json::Array>(json::parse("[-0.5E+2]").data)[0].data) == -50.0);
    CHECK(std::get<double>(std::get<json::Array>(json::parse("[0]").data)[0].data) == 0.0);
}

TEST_CASE("JSON nesting deeper than the limit is refused, not a stack overflow") {
    const std::string deep(100000, '[');
    CHECK(error_of(deep) == "scene.json:1: arrays and objects nest deeper than 256 levels");
    std::string ok = std::string(json::max_depth, '[') + std::string(json::max_depth, ']');
    CHECK(error_of(ok) == "no error");
    ok = std::string(json::max_depth + 1, '[') + std::string(json::max_depth + 1, ']');
    CHECK(error_of(ok) == "scene.json:1: arrays and objects nest deeper than 256 levels");
}

TEST_CASE("JSON files: only regular files are read, and not beyond the size limit") {
    CHECK_THROWS_WITH_AS((void)json::parse_file("/dev/zero"), doctest::Contains("is not a regular file"), InvalidInput);
    CHECK_THROWS_WITH_AS((void)json::parse_file("/tmp"), doctest::Contains("is not a regular file"), InvalidInput);
    CHECK_THROWS_WITH_AS((void)json::parse_file("/nonexistent/scene.json"), doctest::Contains("cannot open"),
                         InvalidInput);
    const std::filesystem::path big = std::filesystem::temp_directory_path() / "aobest-json-too-big.json";
    {
        std::ofstream out(big);
        out << "[]";
    }
    std::filesystem::resize_file(big, json::max_file_bytes + 1);
    CHECK_THROWS_WITH_AS((void)json::parse_file(big.string()), doctest::Contains("is larger than"), InvalidInput);
    std::filesystem::remove(big);
}
