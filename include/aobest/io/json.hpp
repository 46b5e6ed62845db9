#pragma once
// A small JSON reader for scene files: a document tree whose every value
// remembers the line it started on, so that errors about a field can name
// the file, the line and the value. RFC 8259 syntax; numbers are doubles.

#include "aobest/errors.hpp"

#include <charconv>
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace aobest::json {

/// A syntax error: `line` is 1-based.
class ParseError : public std::runtime_error {
public:
    ParseError(const std::string& source, std::size_t line, const std::string& what)
        : std::runtime_error(source + ":" + std::to_string(line) + ": " + what), line_(line) {}
    [[nodiscard]] std::size_t line() const noexcept { return line_; }

private:
    std::size_t line_;
};

struct Value;
using Array = std::vector<Value>;
using Object = std::vector<std::pair<std::string, Value>>;  // in file order

struct Value {
    std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data;
    std::size_t line = 0;

    [[nodiscard]] bool is_null() const { return std::holds_alternative<std::nullptr_t>(data); }
    [[nodiscard]] bool is_number() const { return std::holds_alternative<double>(data); }
    [[nodiscard]] bool is_string() const { return std::holds_alternative<std::string>(data); }
    [[nodiscard]] bool is_bool() const { return std::holds_alternative<bool>(data); }
    [[nodiscard]] bool is_array() const { return std::holds_alternative<Array>(data); }
    [[nodiscard]] bool is_object() const { return std::holds_alternative<Object>(data); }

    /// The member `key` of an object, or nullptr.
    [[nodiscard]] const Value* find(std::string_view key) const {
        if (const auto* o = std::get_if<Object>(&data))
            for (const auto& [k, v] : *o)
                if (k == key) return &v;
        return nullptr;
    }

    /// The value as it reads in the file, shortened, for error messages.
    [[nodiscard]] std::string describe() const {
        struct Visitor {
            std::string operator()(std::nullptr_t) const { return "null"; }
            std::string operator()(bool b) const { return b ? "true" : "false"; }
            std::string operator()(double d) const { return detail::describe(d); }
            std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
            std::string operator()(const Array& a) const { return "an array of " + std::to_string(a.size()); }
            std::string operator()(const Object&) const { return "an object"; }
        };
        return std::visit(Visitor{}, data);
    }
};

class Parser {
public:
    Parser(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

    Value parse_document() {
        Value v = parse_value();
        skip_space();
        if (pos_ != text_.size()) fail("unexpected text after the document");
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& what) const { throw ParseError(source_, line_, what); }

    void skip_space() {
        while (pos_ < text_.size()) {
            const char c = text_[pos_];
            if (c == '\n') ++line_;
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return;
            ++pos_;
        }
    }

    char peek() {
        skip_space();
        if (pos_ >= text_.size()) fail("unexpected end of file");
        return text_[pos_];
    }

    void expect(char c) {
        if (peek() != c) fail(std::string("expected '") + c + "'");
        ++pos_;
    }

    Value parse_value() {
        const char c = peek();
        Value v;
        v.line = line_;
        if (c == '{') {
            v.data = parse_object();
        } else if (c == '[') {
            v.data = parse_array();
        } else if (c == '"') {
            v.data = parse_string();
        } else if (c == 't' || c == 'f' || c == 'n') {
            v.data = parse_literal();
        } else {
            v.data = parse_number();
        }
        return v;
    }

    Object parse_object() {
        expect('{');
        Object o;
        if (peek() == '}') {
            ++pos_;
            return o;
        }
        for (;;) {
            if (peek() != '"') fail("expected a member name in double quotes");
            std::string key = parse_string();
            for (const auto& [k, unused] : o)
                if (k == key) fail("member \"" + key + "\" appears twice");
            expect(':');
            o.emplace_back(std::move(key), parse_value());
            const char next = peek();
            ++pos_;
            if (next == '}') return o;
            if (next != ',') fail("expected ',' or '}'");
        }
    }

    Array parse_array() {
        expect('[');
        Array a;
        if (peek() == ']') {
            ++pos_;
            return a;
        }
        for (;;) {
            a.push_back(parse_value());
            const char next = peek();
            ++pos_;
            if (next == ']') return a;
            if (next != ',') fail("expected ',' or ']'");
        }
    }

    std::string parse_string() {
        expect('"');
        std::string s;
        while (pos_ < text_.size()) {
            const char c = text_[pos_++];
            if (c == '"') return s;
            if (c == '\n') fail("line break inside a string");
            if (c != '\\') {
                s += c;
                continue;
            }
            if (pos_ >= text_.size()) break;
            const char e = text_[pos_++];
            switch (e) {
                case '"': s += '"'; break;
                case '\\': s += '\\'; break;
                case '/': s += '/'; break;
                case 'n': s += '\n'; break;
                case 't': s += '\t'; break;
                case 'r': s += '\r'; break;
                case 'b': s += '\b'; break;
                case 'f': s += '\f'; break;
                default: fail(std::string("unsupported escape '\\") + e + "' in a string");
            }
        }
        fail("unterminated string");
    }

    bool parse_bool_or_null(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) fail("unknown literal (expected true, false or null)");
        pos_ += word.size();
        return true;
    }

    std::variant<std::nullptr_t, bool, double, std::string, Array, Object> parse_literal() {
        const char c = text_[pos_];
        if (c == 't' && parse_bool_or_null("true")) return true;
        if (c == 'f' && parse_bool_or_null("false")) return false;
        parse_bool_or_null("null");
        return nullptr;
    }

    double parse_number() {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && std::string_view("+-0123456789.eE").find(text_[pos_]) != std::string_view::npos)
            ++pos_;
        double v = 0.0;
        const auto [end, ec] = std::from_chars(text_.data() + start, text_.data() + pos_, v);
        if (start == pos_ || ec != std::errc{} || end != text_.data() + pos_)
            fail("expected a value, found '" + std::string(text_.substr(start, std::max<std::size_t>(pos_ - start, 1))) +
                 "'");
        return v;
    }

    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
};

[[nodiscard]] inline Value parse(std::string_view text, const std::string& source = "<json>") {
    return Parser(text, source).parse_document();
}

[[nodiscard]] inline Value parse_file(const std::string& path) {
    std::ifstream file(path);
    if (!file) throw InvalidInput("scene_file", "cannot open '" + path + "'");
    std::ostringstream buffer;
    buffer << file.rdbuf();
    return parse(buffer.str(), path);
}

}  // namespace aobest::json
