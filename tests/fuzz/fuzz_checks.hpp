#pragma once
// What the fuzz targets (fuzz_json.cpp, fuzz_scene.cpp) do with one input,
// shared with the regression test (regressions.cpp) so that a kept input goes
// through exactly the same code in the normal build.
//
// An input must end either accepted or refused: json::ParseError or
// aobest::InvalidInput with a non-empty message. Anything else is a finding:
// another exception (among them `Finding`, thrown here when an oracle
// disagrees), a crash, a leak, undefined behaviour or a hang.
//
// check_json: json::parse, then oracles independent of the parser. An RFC 8259
// recogniser with the reader's documented limits (nesting, UTF-8, surrogate
// pairs) must agree on acceptance, except for the two refusals the grammar
// cannot see: a duplicate member, and a number beyond a double's range (it
// must be the first that strtod finds so). In an accepted tree the numbers are
// strtod's, bit for bit; strings are valid UTF-8; lines lie in the text and
// never go back; every value can be described; and the tree, written out again
// (all but printable ASCII as \u escapes, one value per line), parses to the
// same tree with each value on the line it was written on.
//
// check_scene: json::parse then aobest::read_scene; a refusal's message names
// the file. An accepted scene must pass the checks the library makes later
// (validate() of its parts, the box and pose checks, the cell map, the driven
// body's impedance), build its planning scene and planning margins, and either
// become an analytic scene or be refused by that backend with InvalidInput;
// each backend's section, `contact.<backend>`, is read by that backend's own
// reader (backends/*/settings.hpp), which refuses with the member and the file.

#include "aobest/assembly/impedance.hpp"
#include "aobest/backends/analytic/from_scene_file.hpp"
#include "aobest/backends/bullet/settings.hpp"
#include "aobest/backends/simbody/settings.hpp"
#include "aobest/errors.hpp"
#include "aobest/geometry/box.hpp"
#include "aobest/io/json.hpp"
#include "aobest/io/scene_file.hpp"
#include "aobest/sampling/grid_cell_map.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aobest::fuzz {

/// An oracle's disagreement: never thrown for a correct reader.
class Finding : public std::logic_error {
public:
    explicit Finding(const std::string& what) : std::logic_error("fuzz finding: " + what) {}
};

inline void expect(bool condition, const std::string& what) {
    if (!condition) throw Finding(what);
}

/// How an input ended: accepted, or refused with `message`.
struct Outcome {
    bool accepted = false;
    std::string message;
};

namespace detail {

inline std::size_t line_count(std::string_view text) {
    std::size_t lines = 1;
    for (const char c : text) lines += c == '\n' ? 1 : 0;
    return lines;
}

// The length of the well-formed UTF-8 sequence at s[i] (Unicode 15, table
// 3-7), or 0.
inline std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto at = [&](std::size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0U; };
    const auto in = [](unsigned b, unsigned lo, unsigned hi) { return b >= lo && b <= hi; };
    const unsigned b0 = at(0);
    if (i >= s.size()) return 0;
    if (b0 < 0x80) return 1;
    if (in(b0, 0xC2, 0xDF)) return in(at(1), 0x80, 0xBF) ? 2 : 0;
    if (b0 == 0xE0) return in(at(1), 0xA0, 0xBF) && in(at(2), 0x80, 0xBF) ? 3 : 0;
    if (in(b0, 0xE1, 0xEC) || in(b0, 0xEE, 0xEF)) return in(at(1), 0x80, 0xBF) && in(at(2), 0x80, 0xBF) ? 3 : 0;
    if (b0 == 0xED) return in(at(1), 0x80, 0x9F) && in(at(2), 0x80, 0xBF) ? 3 : 0;
    if (b0 == 0xF0) return in(at(1), 0x90, 0xBF) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
    if (in(b0, 0xF1, 0xF3)) return in(at(1), 0x80, 0xBF) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
    if (b0 == 0xF4) return in(at(1), 0x80, 0x8F) && in(at(2), 0x80, 0xBF) && in(at(3), 0x80, 0xBF) ? 4 : 0;
    return 0;
}

inline bool valid_utf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t n = utf8_length(s, i);
        if (n == 0) return false;
        i += n;
    }
    return true;
}

// Whether `text` is one JSON value (RFC 8259) within the reader's documented
// limits: nesting at most json::max_depth, strings of valid UTF-8, \u
// surrogates only in high-low pairs. Written from the RFC, not from the reader.
class Recogniser {
public:
    explicit Recogniser(std::string_view text) : t_(text) {}

    bool document() {
        space();
        if (!value(0)) return false;
        space();
        return i_ == t_.size();
    }
    /// strtod's reading of every number, in document order.
    [[nodiscard]] const std::vector<double>& numbers() const { return numbers_; }
    /// The first number strtod finds too large for a double, or "".
    [[nodiscard]] const std::string& first_overflow() const { return first_overflow_; }

private:
    [[nodiscard]] bool more() const { return i_ < t_.size(); }
    [[nodiscard]] char cur() const { return t_[i_]; }
    void space() {
        while (more() && (cur() == ' ' || cur() == '\t' || cur() == '\n' || cur() == '\r')) ++i_;
    }
    bool eat(char c) {
        space();
        if (!more() || cur() != c) return false;
        ++i_;
        return true;
    }
    bool value(std::size_t depth) {
        space();
        if (!more()) return false;
        switch (cur()) {
            case '{': return depth < json::max_depth && object(depth + 1);
            case '[': return depth < json::max_depth && array(depth + 1);
            case '"': return string();
            case 't': return word("true");
            case 'f': return word("false");
            case 'n': return word("null");
            default: return number();
        }
    }
    bool object(std::size_t depth) {
        ++i_;
        if (eat('}')) return true;
        do {
            space();
            if (!string() || !eat(':') || !value(depth)) return false;
        } while (eat(','));
        return eat('}');
    }
    bool array(std::size_t depth) {
        ++i_;
        if (eat(']')) return true;
        do {
            if (!value(depth)) return false;
        } while (eat(','));
        return eat(']');
    }
    bool word(std::string_view w) {
        if (t_.substr(i_, w.size()) != w) return false;
        i_ += w.size();
        return true;
    }
    std::size_t digits() {
        const std::size_t from = i_;
        while (more() && cur() >= '0' && cur() <= '9') ++i_;
        return i_ - from;
    }
    bool number() {
        const std::size_t from = i_;
        if (!number_syntax()) return false;
        // What strtod reads, for the reader's numbers to be compared with.
        const std::string token(t_.substr(from, i_ - from));
        errno = 0;
        const double v = std::strtod(token.c_str(), nullptr);
        if (errno == ERANGE && std::isinf(v) && first_overflow_.empty()) first_overflow_ = token;
        numbers_.push_back(v);
        return true;
    }
    bool number_syntax() {
        if (more() && cur() == '-') ++i_;
        if (!more()) return false;
        if (cur() == '0')
            ++i_;
        else if (cur() < '1' || cur() > '9' || digits() == 0)
            return false;
        if (more() && cur() == '.') {
            ++i_;
            if (digits() == 0) return false;
        }
        if (more() && (cur() == 'e' || cur() == 'E')) {
            ++i_;
            if (more() && (cur() == '+' || cur() == '-')) ++i_;
            if (digits() == 0) return false;
        }
        return true;
    }
    bool hex4(unsigned& v) {
        if (t_.size() - i_ < 4) return false;
        v = 0;
        for (int k = 0; k < 4; ++k) {
            const char h = t_[i_++];
            const int d = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
            if (d < 0) return false;
            v = v * 16U + static_cast<unsigned>(d);
        }
        return true;
    }
    bool string() {
        if (!more() || cur() != '"') return false;
        ++i_;
        while (more()) {
            const auto c = static_cast<unsigned char>(cur());
            if (c == '"') {
                ++i_;
                return true;
            }
            if (c < 0x20) return false;
            if (c != '\\') {
                const std::size_t n = utf8_length(t_, i_);
                if (n == 0) return false;
                i_ += n;
                continue;
            }
            ++i_;
            if (!more()) return false;
            const char e = t_[i_++];
            if (e == 'u') {
                unsigned v = 0;
                if (!hex4(v)) return false;
                if (v >= 0xDC00 && v <= 0xDFFF) return false;
                if (v >= 0xD800 && v <= 0xDBFF) {
                    unsigned low = 0;
                    if (!word("\\u") || !hex4(low) || low < 0xDC00 || low > 0xDFFF) return false;
                }
            } else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
                return false;
            }
        }
        return false;
    }

    std::string_view t_;
    std::size_t i_ = 0;
    std::vector<double> numbers_;
    std::string first_overflow_;
};

// Writes a tree back as JSON, one value per line, every character outside
// printable ASCII as a \u escape; records the line each value starts on, in
// document order.
class Writer {
public:
    void write(const json::Value& v) {
        lines_.push_back(line_);
        if (v.is_null()) out_ += "null";
        if (v.is_bool()) out_ += std::get<bool>(v.data) ? "true" : "false";
        if (v.is_number()) {
            char buffer[64];
            const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, std::get<double>(v.data));
            expect(ec == std::errc{}, "a parsed number cannot be written back");
            out_.append(buffer, end);
        }
        if (v.is_string()) string(std::get<std::string>(v.data));
        if (const auto* a = std::get_if<json::Array>(&v.data)) {
            out_ += '[';
            for (std::size_t k = 0; k < a->size(); ++k) {
                out_ += k == 0 ? "\n" : ",\n";
                ++line_;
                write((*a)[k]);
            }
            out_ += ']';
        }
        if (const auto* o = std::get_if<json::Object>(&v.data)) {
            out_ += '{';
            for (std::size_t k = 0; k < o->size(); ++k) {
                out_ += k == 0 ? "\n" : ",\n";
                ++line_;
                string((*o)[k].first);
                out_ += " :\t";
                write((*o)[k].second);
            }
            out_ += " \r\n}";
            ++line_;
        }
    }
    [[nodiscard]] const std::string& text() const { return out_; }
    [[nodiscard]] const std::vector<std::size_t>& lines() const { return lines_; }

private:
    void hex(unsigned u) {
        static constexpr char digits[] = "0123456789abcdef";
        out_ += "\\u";
        for (int shift = 12; shift >= 0; shift -= 4) out_ += digits[(u >> static_cast<unsigned>(shift)) & 0xFU];
    }
    void string(const std::string& s) {
        out_ += '"';
        for (std::size_t i = 0; i < s.size();) {
            const std::size_t n = utf8_length(s, i);
            expect(n != 0, "a parsed string is not valid UTF-8");
            const auto b0 = static_cast<unsigned char>(s[i]);
            if (n == 1 && b0 >= 0x20 && b0 < 0x7F) {
                if (b0 == '"' || b0 == '\\') out_ += '\\';
                out_ += static_cast<char>(b0);
            } else {
                unsigned cp = n == 1 ? b0 : b0 & (0x7FU >> n);
                for (std::size_t k = 1; k < n; ++k) cp = (cp << 6U) | (static_cast<unsigned char>(s[i + k]) & 0x3FU);
                if (cp >= 0x10000) {
                    hex(0xD800U + ((cp - 0x10000U) >> 10U));
                    hex(0xDC00U + ((cp - 0x10000U) & 0x3FFU));
                } else {
                    hex(cp);
                }
            }
            i += n;
        }
        out_ += '"';
    }

    std::string out_;
    std::size_t line_ = 1;
    std::vector<std::size_t> lines_;
};

// The same tree (numbers bit for bit); `lines` (from a Writer) checked against
// b's lines in document order.
inline void expect_same(const json::Value& a, const json::Value& b, const std::vector<std::size_t>& lines,
                        std::size_t& next) {
    expect(a.data.index() == b.data.index(), "written back, a value changes type");
    expect(next < lines.size() && b.line == lines[next], "written back, a value is not on the line it was written on");
    ++next;
    if (a.is_bool()) expect(std::get<bool>(a.data) == std::get<bool>(b.data), "written back, a bool changes");
    if (a.is_number())
        expect(std::bit_cast<std::uint64_t>(std::get<double>(a.data)) == std::bit_cast<std::uint64_t>(std::get<double>(b.data)),
               "written back, a number changes");
    if (a.is_string())
        expect(std::get<std::string>(a.data) == std::get<std::string>(b.data), "written back (\\u escaped), a string changes");
    if (const auto* x = std::get_if<json::Array>(&a.data)) {
        const auto& y = std::get<json::Array>(b.data);
        expect(x->size() == y.size(), "written back, an array changes length");
        for (std::size_t k = 0; k < x->size(); ++k) expect_same((*x)[k], y[k], lines, next);
    }
    if (const auto* x = std::get_if<json::Object>(&a.data)) {
        const auto& y = std::get<json::Object>(b.data);
        expect(x->size() == y.size(), "written back, an object changes size");
        for (std::size_t k = 0; k < x->size(); ++k) {
            expect((*x)[k].first == y[k].first, "written back (\\u escaped), a member name changes");
            expect_same((*x)[k].second, y[k].second, lines, next);
        }
    }
}

struct Walk {
    std::size_t previous_line = 1;
    std::size_t last_line = 1;
    const std::vector<double>& numbers;  // strtod's, in document order
    std::size_t next_number = 0;
};

// Lines never going back, within the text; numbers as strtod reads them, bit
// for bit; strings valid UTF-8; members found by name, none twice; every value
// described as an error message would.
inline void walk(const json::Value& v, Walk& w) {
    expect(v.line >= w.previous_line && v.line <= w.last_line, "a value's line goes back or lies outside the text");
    w.previous_line = v.line;
    expect(!v.describe().empty(), "a value describes as nothing");
    if (v.is_number()) {
        expect(w.next_number < w.numbers.size(), "more numbers in the tree than in the text");
        const double expected = w.numbers[w.next_number++], got = std::get<double>(v.data);
        expect(std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(got),
               "a number reads as " + aobest::detail::describe(got) + ", strtod reads " + aobest::detail::describe(expected));
    }
    if (v.is_string()) expect(valid_utf8(std::get<std::string>(v.data)), "a string is not valid UTF-8");
    if (const auto* a = std::get_if<json::Array>(&v.data))
        for (const auto& item : *a) walk(item, w);
    if (const auto* o = std::get_if<json::Object>(&v.data)) {
        std::vector<std::string_view> names;
        for (std::size_t k = 0; k < o->size(); ++k) {
            const auto& [key, member] = (*o)[k];
            expect(valid_utf8(key), "a member name is not valid UTF-8");
            if (k < 64) expect(v.find(key) == &member, "a member is not found by its name");
            names.push_back(key);
            walk(member, w);
        }
        std::sort(names.begin(), names.end());
        expect(std::adjacent_find(names.begin(), names.end()) == names.end(), "an object holds a member twice");
    }
    if (!v.is_object()) expect(v.find("") == nullptr, "a value that is no object has members");
}

// "…: number TOKEN is beyond a double's range": TOKEN (perhaps shortened to
// "PREFIX...") must be the first number that strtod finds too large.
inline void expect_really_out_of_range(const std::string& what, const std::string& first_overflow) {
    const std::string before = "number ", after = " is beyond a double's range";
    const auto from = what.rfind(before), to = what.rfind(after);
    expect(from != std::string::npos && to != std::string::npos && to > from, "unexpected range message: " + what);
    std::string shown = what.substr(from + before.size(), to - from - before.size());
    const bool shortened = shown.size() > 3 && shown.compare(shown.size() - 3, 3, "...") == 0;
    if (shortened) shown.resize(shown.size() - 3);
    expect(!first_overflow.empty() && (shortened ? first_overflow.rfind(shown, 0) == 0 : first_overflow == shown),
           "refused a number as beyond a double's range that strtod reads: " + what);
}

inline Outcome refused(const std::string& what, const std::string& source) {
    expect(!what.empty(), "a refusal without a message");
    expect(what.find(source) != std::string::npos, "a refusal that does not name the file: " + what);
    return {false, what};
}

}  // namespace detail

/// The JSON target's work on one input.
inline Outcome check_json(std::string_view text) {
    const std::string source = "fuzz.json";
    detail::Recogniser recogniser(text);
    const bool well_formed = recogniser.document();
    json::Value v;
    try {
        v = json::parse(text, source);
    } catch (const json::ParseError& e) {
        const std::string what = e.what();
        expect(e.line() >= 1 && e.line() <= detail::line_count(text), "an error's line lies outside the text: " + what);
        expect(what.rfind(source + ":" + std::to_string(e.line()) + ": ", 0) == 0, "an error names no file:line: " + what);
        if (well_formed) {
            if (what.find("is beyond a double's range") != std::string::npos)
                detail::expect_really_out_of_range(what, recogniser.first_overflow());
            else
                expect(what.find("\" appears twice") != std::string::npos, "refused a well-formed document: " + what);
        }
        return detail::refused(what, source);
    }
    expect(well_formed, "accepted a document that is not well-formed JSON");
    detail::Walk w{1, detail::line_count(text), recogniser.numbers()};
    detail::walk(v, w);
    expect(w.next_number == recogniser.numbers().size(), "fewer numbers in the tree than in the text");
    detail::Writer writer;
    writer.write(v);
    json::Value again;
    try {
        again = json::parse(writer.text(), source);
    } catch (const json::ParseError& e) {
        throw Finding(std::string("the tree written back does not parse: ") + e.what());
    }
    std::size_t next = 0;
    detail::expect_same(v, again, writer.lines(), next);
    return {true, {}};
}

namespace detail {

inline void expect_pose(const Pose& pose, const std::string& field) {
    require_finite_entries(field + ".position", pose.position);
    require_finite_entries(field + ".orientation", pose.orientation.coeffs());
    expect(std::abs(pose.orientation.norm() - 1.0) < 1e-9, field + ": the orientation is not a unit quaternion");
}

// The checks a scene meets later, in the library; InvalidInput from them is a
// finding (the file was accepted).
inline void expect_usable(const SceneFile& scene) {
    const AssemblyTask& task = scene.task;
    validate_boxes(scene.part, "part.boxes");
    validate_boxes(scene.environment, "environment.boxes");
    expect(!scene.part.empty() || !scene.part_meshes.empty(), "a part of nothing");
    expect(!scene.environment.empty() || !scene.environment_meshes.empty(), "an environment of nothing");
    for (const auto* meshes : {&scene.part_meshes, &scene.environment_meshes})
        for (const MeshRef& m : *meshes) {
            require_positive(m.field + ".scale", m.scale);
            expect_pose(m.pose, m.field);
        }
    for (std::size_t i = 0; i < scene.part.size(); ++i) expect_pose(scene.part[i].pose, "part.boxes[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < scene.environment.size(); ++i)
        expect_pose(scene.environment[i].pose, "environment.boxes[" + std::to_string(i) + "]");
    expect_pose(task.start, "start");
    expect_pose(task.goal.goal, "goal");

    require_positive("time_step_s", scene.time_step_s);
    require_positive("planner.time_step_s", scene.plan_time_step_s);
    require_positive("part.mass_kg", scene.part_mass_kg);
    scene.apparent_inertia.validate();
    require_non_negative("contact.friction", scene.contact.friction);
    for (const auto& [name, section] : scene.contact.sections)
        expect(section.is_object(), "contact." + name + " was kept but is not an object");
    expect(scene.particles >= 1, "planner.particles is 0");
    require_positive("planner.time_budget_s", scene.time_budget_s);
    require_positive("planner.time_rate_W", task.time_rate_W);
    task.goal.validate();
    task.noise.validate();
    task.contact_spread.validate();
    task.assembly.validate();
    task.sampler.validate(scene.time_step_s, "time_step_s");
    task.sampler.validate(scene.plan_time_step_s, "planner.time_step_s");
    task.planner.validate();
    task.margins.validate();
    task.planning_assembly().validate();
    task.planning_goal().validate();
    (void)task.start_belief(1, 1);  // one grasp, with the noise times planner.noise_scale

    const SceneFile planning = scene.planning_scene();
    expect(planning.time_step_s == scene.plan_time_step_s && planning.part.size() == scene.part.size() &&
               planning.environment.size() == scene.environment.size(),
           "the planning scene is not the scene at planner.time_step_s");
    // What the planner and every backend build from the file (mesh parts add
    // their vertices, which are not read here).
    (void)GridCellMap<6>(task.cell_size());
    if (scene.part_meshes.empty()) (void)Impedance(task.assembly.impedance, scene.driven_inertia());
}

// A backend's settings reader on an accepted scene: a refusal names a member
// of the backend's section and the file; what it accepts passes the bounds
// the backend checks (`validate`) again.
template <class Read>
void expect_settings_read(const std::string& backend, Read read) {
    try {
        const auto settings = read();
        try {
            settings.validate();
        } catch (const InvalidInput& e) {
            throw Finding("the " + backend + " settings were read, then refused: " + e.what());
        }
    } catch (const InvalidInput& e) {
        expect(e.field().rfind("contact." + backend, 0) == 0,
               "the " + backend + " settings reader refuses a field outside its section: " + e.field());
        expect(std::string(e.what()).find("fuzz/scene.json") != std::string::npos,
               "the " + backend + " settings reader refuses without the file: " + e.what());
    }
}

}  // namespace detail

/// The scene target's work on one input.
inline Outcome check_scene(std::string_view text) {
    const std::string source = "fuzz/scene.json";
    json::Value doc;
    try {
        doc = json::parse(text, source);
    } catch (const json::ParseError& e) {
        return detail::refused(e.what(), source);
    }
    SceneFile scene;
    try {
        scene = read_scene(doc, source);
    } catch (const InvalidInput& e) {
        expect(!e.field().empty() && !e.message().empty(), std::string("a refusal without field or message: ") + e.what());
        return detail::refused(e.what(), source);
    }
    try {
        detail::expect_usable(scene);
    } catch (const InvalidInput& e) {
        throw Finding(std::string("accepted, then refused by the library: ") + e.what());
    }
    try {
        (void)analytic::scene_from(scene);
    } catch (const InvalidInput& e) {
        expect(!std::string(e.what()).empty(), "the analytic backend refuses without a message");
    }
    // Each backend's own section, by that backend's reader: refused with the
    // member and the file, or accepted and then within its documented bounds.
    detail::expect_settings_read("bullet", [&] { return bullet::read_settings(scene); });
    detail::expect_settings_read("simbody", [&] { return simbody::read_settings(scene); });
    return {true, {}};
}

}  // namespace aobest::fuzz
