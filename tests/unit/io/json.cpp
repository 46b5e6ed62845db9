#include "aobest/io/json.hpp"

#include <doctest/doctest.h>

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
