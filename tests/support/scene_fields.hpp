#pragma once
// Tests that every scene-file field reaches the model it is meant to set.
// A row changes one member of a shipped scene file and reads the value back
// from what the library builds from the file (dynamics, planner, belief,
// backend scene), never from the parsed file alone; `check_rows` builds the
// model before and after and asks that the probe moved to where the row says.
// `documented_fields` lists the members docs/scene-files.md documents, so a
// field the reader takes without a row here fails the completeness checks.

#include "aobest/io/json.hpp"
#include "aobest/io/scene_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace aobest::test {

template <class Model>
struct FieldRow {
    std::string member;  ///< dotted path, as in docs/scene-files.md
    std::string value;   ///< the JSON written there
    std::function<double(const Model&)> probe;  ///< the value as the built model holds it
    /// What the probe must read after the change, given what it read before;
    /// empty: only that it changed.
    std::function<double(double before)> expected;
    /// Members set with it, where the reader asks for them together.
    std::vector<std::pair<std::string, std::string>> also = {};
};

/// The probe reads `value` after the change.
inline std::function<double(double)> becomes(double value) {
    return [value](double) { return value; };
}
/// The probe reads `factor` times what it read before.
inline std::function<double(double)> scales_by(double factor) {
    return [factor](double before) { return factor * before; };
}

/// For each row: the model of the file at `base_path` and of the file with
/// the row's member changed, built by `build(const SceneFile&)`.
template <class Model, class Build>
void check_rows(const std::string& base_path, const std::vector<FieldRow<Model>>& rows, Build build) {
    const json::Value base = json::parse_file(base_path);
    for (const auto& row : rows) {
        CAPTURE(row.member);
        json::Value changed = base;
        for (const auto& [member, value] : row.also) override_member(changed, member, json::parse(value, member));
        override_member(changed, row.member, json::parse(row.value, row.member));
        const double before = row.probe(build(read_scene(base, base_path)));
        const double after = row.probe(build(read_scene(changed, base_path)));
        CHECK(std::isfinite(after));
        if (row.expected) {
            const double want = row.expected(before);
            CHECK(after == doctest::Approx(want).epsilon(1e-9));
            CHECK(before != doctest::Approx(want).epsilon(1e-9));  // the row changes something
        } else {
            CHECK(after != before);
        }
    }
}

/// The members in the first column of docs/scene-files.md's table: `a.b`,
/// then `.c` for `a.c`; the box row (`box: ...`) lists a box's own members.
inline std::set<std::string> documented_fields(const std::string& doc_path) {
    std::ifstream in(doc_path);
    REQUIRE(in.good());
    std::set<std::string> fields;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("| `", 0) != 0) continue;
        const std::string cell = line.substr(2, line.find(" |", 2) - 2);
        std::string prefix;
        std::stringstream tokens(cell);
        for (std::string token; std::getline(tokens, token, ',');) {
            const auto open = token.find('`'), close = token.rfind('`');
            if (open == std::string::npos || close == open) continue;
            std::string name = token.substr(open + 1, close - open - 1);
            if (name[0] == '.') name = prefix + name;
            prefix = name.substr(0, name.rfind('.'));
            fields.insert(name);
        }
    }
    return fields;
}

/// A member of a backend's own section, `contact.<backend>.<member>`.
inline bool is_backend_setting(const std::string& field) {
    return field.rfind("contact.", 0) == 0 && field.find('.', std::string("contact.").size()) != std::string::npos;
}

/// The documented members of the section `contact.<backend>`.
inline std::set<std::string> documented_settings(const std::string& doc_path, const std::string& backend) {
    std::set<std::string> out;
    for (const std::string& field : documented_fields(doc_path))
        if (field.rfind("contact." + backend + ".", 0) == 0) out.insert(field);
    return out;
}

template <class Model>
std::set<std::string> members_of(const std::vector<FieldRow<Model>>& rows) {
    std::set<std::string> out;
    for (const auto& row : rows) out.insert(row.member);
    return out;
}

}  // namespace aobest::test
