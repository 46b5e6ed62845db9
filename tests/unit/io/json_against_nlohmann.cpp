// The scene reader (io/json.hpp) against nlohmann's parser on valid JSON:
// every document both accept must read as the same tree, members in the same
// order, numbers as the same doubles, strings as the same UTF-8 bytes.

#include "aobest/io/json.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace aobest;

namespace {

using Reference = nlohmann::ordered_json;

// Where the two trees first differ ("" if nowhere), as a JSON pointer.
std::string first_difference(const json::Value& ours, const Reference& theirs, const std::string& where = "") {
    const std::string here = where.empty() ? "/" : where;
    switch (theirs.type()) {
        case Reference::value_t::null:
            return ours.is_null() ? "" : here;
        case Reference::value_t::boolean:
            return ours.is_bool() && std::get<bool>(ours.data) == theirs.get<bool>() ? "" : here;
        case Reference::value_t::number_integer:
        case Reference::value_t::number_unsigned:
        case Reference::value_t::number_float:
            return ours.is_number() && std::get<double>(ours.data) == theirs.get<double>() ? "" : here;
        case Reference::value_t::string:
            return ours.is_string() && std::get<std::string>(ours.data) == theirs.get<std::string>() ? "" : here;
        case Reference::value_t::array: {
            const auto* items = std::get_if<json::Array>(&ours.data);
            if (items == nullptr || items->size() != theirs.size()) return here;
            for (std::size_t i = 0; i < items->size(); ++i)
                if (auto d = first_difference((*items)[i], theirs[i], where + "/" + std::to_string(i)); !d.empty())
                    return d;
            return "";
        }
        case Reference::value_t::object: {
            const auto* members = std::get_if<json::Object>(&ours.data);
            if (members == nullptr || members->size() != theirs.size()) return here;
            std::size_t i = 0;
            for (const auto& [key, value] : theirs.items()) {
                const auto& [our_key, our_value] = (*members)[i++];
                if (our_key != key) return where + "/" + key;
                if (auto d = first_difference(our_value, value, where + "/" + key); !d.empty()) return d;
            }
            return "";
        }
        default:
            return here;  // binary and discarded values: not JSON text
    }
}

std::string read(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

TEST_CASE("the reader and nlohmann read the shipped scenes and kept results alike") {
    std::size_t documents = 0;
    for (const char* root : {AOBEST_SCENE_DIR, AOBEST_DOCS_DIR})
        for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
            if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
            const std::string text = read(entry.path());
            INFO(entry.path().string());
            CHECK(first_difference(json::parse(text, entry.path().string()), Reference::parse(text)) == "");
            ++documents;
        }
    // The shipped scenes and the JSON kept under docs/results.
    CHECK(documents >= 60);
}

TEST_CASE("the reader and nlohmann agree on the corners of the grammar") {
    const std::vector<std::string> documents{
        R"("\u00e9\u4e2d\ud83d\ude00 \" \\ \/ \b \f \n \r \t")",  // escapes, a surrogate pair
        "\"\xc3\xa9\xe4\xb8\xad\xf0\x9f\x98\x80\"",               // the same characters as UTF-8
        R"([0, -0, 1e2, 1E+2, 1e-2, -0.5e-3, 123456789012345678901234567890, 1.7976931348623157e308, 5e-324])",
        R"([18446744073709551615, -9223372036854775808, 9007199254740993])",
        R"({"": {}, "a": [], "b": [[], [{}]], "c": null, "d": true, "e": false})",
        " \t\r\n {\"k\" : [ 1 , 2 ] } \n",
        R"({"z": 1, "a": 2, "m": 3})",  // order as written, not sorted
        "\"\x7f\"",                      // DEL is not a control character in JSON
    };
    for (const std::string& text : documents) {
        INFO(text);
        CHECK(first_difference(json::parse(text), Reference::parse(text)) == "");
    }
}

TEST_CASE("what nlohmann writes, the reader reads back (the harness's result files)") {
    Reference written;
    written["name"] = "peg \"3d\"\n\ttab \x01 \xc3\xa9";
    written["numbers"] = {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0, 42};
    written["nested"] = {{"empty", Reference::array()}, {"object", Reference::object()}, {"nan", nullptr}};
    for (const int indent : {-1, 2}) {
        const std::string text = written.dump(indent);
        INFO(text);
        CHECK(first_difference(json::parse(text), Reference::parse(text)) == "");
    }
}
