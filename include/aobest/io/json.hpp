#pragma once
// A small JSON reader for scene files: a document tree whose every value
// remembers the line it started on, so that errors about a field can name
// the file, the line and the value (Debian 12's nlohmann 3.11 gives no
// per-value lines). RFC 8259 syntax, all of it: \u escapes (surrogate pairs
// included) become UTF-8, and strings must be valid UTF-8 without raw
// control characters. Numbers are doubles; one beyond a double's range is
// refused, one too close to zero to be a double reads as zero (as strtod
// reads it). One refusal beyond the RFC: a member name given twice in one
// object (the RFC leaves its meaning open; a scene file would silently lose
// one value). Tested against nlohmann's parser on valid documents
// (tests/unit/io/json_against_nlohmann.cpp). Limits that keep a hostile
// file from taking the process down:
// nesting at most `max_depth` levels, files at most `max_file_bytes`, and
// only regular files are read (a FIFO or a device would block or never end).

#include "aobest/errors.hpp"

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace aobest::json {

/// Deepest nesting of arrays and objects a document may have.
inline constexpr std::size_t max_depth = 256;
/// Largest file `parse_file` reads (scene files are a few kB).
inline constexpr std::uintmax_t max_file_bytes = 16U << 20U;

/// A syntax error: `line` is 1-based.
class ParseError : public std::runtime_error {
public:
    ParseError(const std::string& source, std::size_t line, const std::string& what)
        : std::runtime_error(source + ":" + std::to_string(line) + ": " + what), line_(line) {}
    [[nodiscard]] std::size_t line() const noexcept { return line_; }

private:
    std::size_t line_;
};

/// The length of the well-formed UTF-8 sequence at `s[i]` (no overlong
/// form, no surrogate, nothing past U+10FFFF), or 0 if there is none.
[[nodiscard]] inline std::size_t utf8_length(std::string_view s, std::size_t i) {
    const auto at = [&](std::size_t k) { return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0U; };
    const unsigned lead = at(0);
    const std::size_t length = i >= s.size() ? 0
                               : lead < 0x80  ? 1
                               : lead < 0xC2  ? 0  // a continuation byte, or an overlong 2-byte form
                               : lead < 0xE0  ? 2
                               : lead < 0xF0  ? 3
                               : lead < 0xF5  ? 4
                                              : 0;
    if (length <= 1) return length;
    std::uint32_t cp = lead & (0x7FU >> length);
    for (std::size_t k = 1; k < length; ++k) {
        if ((at(k) & 0xC0U) != 0x80U) return 0;
        cp = (cp << 6U) | (at(k) & 0x3FU);
    }
    const std::uint32_t least = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
    return cp < least || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) ? 0 : length;
}

/// `text` as an error message may show it: `"`, `\` and control characters
/// escaped as JSON writes them, bytes that are not UTF-8 as \xHH, and at most
/// `max_bytes` of it, then "...". A name or value from a file can thus not
/// cut a message short (a NUL ends what()) or reach the terminal as a
/// control sequence.
[[nodiscard]] inline std::string printable(std::string_view text, std::size_t max_bytes = 80) {
    static constexpr char hex[] = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < text.size();) {
        if (out.size() >= max_bytes) return out + "...";
        const auto c = static_cast<unsigned char>(text[i]);
        const std::size_t n = utf8_length(text, i);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c < 0x20 || c == 0x7F) {
            out += "\\u00";
            out += hex[c >> 4U];
            out += hex[c & 0xFU];
        } else if (n == 0) {
            out += "\\x";
            out += hex[c >> 4U];
            out += hex[c & 0xFU];
        } else {
            out.append(text.substr(i, n));
            i += n;
            continue;
        }
        ++i;
    }
    return out;
}

struct Value;
using Array = std::vector<Value>;
using Object = std::vector<std::pair<std::string, Value>>;  // in file order

struct Value {
    using Data = std::variant<std::nullptr_t, bool, double, std::string, Array, Object>;
    Data data;
    std::size_t line = 0;

    // Declared here and defined below, once Value is complete: in C++20 an
    // implicit destructor is constexpr, and Clang deciding whether it is
    // instantiates std::variant's destructor while std::pair<std::string,
    // Value> (Object's element) is still incomplete, which does not compile.
    Value(Data value = nullptr, std::size_t at_line = 0);
    Value(const Value&);
    Value(Value&&) noexcept;
    Value& operator=(const Value&);
    Value& operator=(Value&&) noexcept;
    ~Value();

    [[nodiscard]] bool is_null() const { return std::holds_alternative<std::nullptr_t>(data); }
    [[nodiscard]] bool is_number() const { return std::holds_alternative<double>(data); }
    [[nodiscard]] bool is_string() const { return std::holds_alternative<std::string>(data); }
    [[nodiscard]] bool is_bool() const { return std::holds_alternative<bool>(data); }
    [[nodiscard]] bool is_array() const { return std::holds_alternative<Array>(data); }
    [[nodiscard]] bool is_object() const { return std::holds_alternative<Object>(data); }

    /// The member `key` of an object, or nullptr.
    [[nodiscard]] const Value* find(std::string_view key) const;

    /// The value as it reads in the file, for error messages: a string
    /// quoted, escaped and shortened (`printable`), a container by its size.
    [[nodiscard]] std::string describe() const;
};

inline Value::Value(Data value, std::size_t at_line) : data(std::move(value)), line(at_line) {}
inline Value::Value(const Value&) = default;
inline Value::Value(Value&&) noexcept = default;
inline Value& Value::operator=(const Value&) = default;
inline Value& Value::operator=(Value&&) noexcept = default;
inline Value::~Value() = default;

inline const Value* Value::find(std::string_view key) const {
    if (const auto* o = std::get_if<Object>(&data))
        for (const auto& [k, v] : *o)
            if (k == key) return &v;
    return nullptr;
}

inline std::string Value::describe() const {
    struct Visitor {
        std::string operator()(std::nullptr_t) const { return "null"; }
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(double d) const { return detail::describe(d); }
        std::string operator()(const std::string& s) const { return "\"" + printable(s) + "\""; }
        std::string operator()(const Array& a) const { return "an array of " + std::to_string(a.size()); }
        std::string operator()(const Object&) const { return "an object"; }
    };
    return std::visit(Visitor{}, data);
}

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
        if (c == '{' || c == '[') {
            if (depth_ == max_depth) fail("arrays and objects nest deeper than " + std::to_string(max_depth) + " levels");
            ++depth_;
            if (c == '{')
                v.data = parse_object();
            else
                v.data = parse_array();
            --depth_;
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
        // The members so far, as indices into `o` ordered by name: a name
        // given twice is found in O(log n), so that an object of a million
        // members (the file size allows that many) takes seconds, not hours.
        const auto by_name = [&o](std::size_t a, std::size_t b) { return o[a].first < o[b].first; };
        std::set<std::size_t, decltype(by_name)> names(by_name);
        for (;;) {
            if (peek() != '"') fail("expected a member name in double quotes");
            o.emplace_back(parse_string(), Value{});
            if (!names.insert(o.size() - 1).second) fail("member \"" + printable(o.back().first) + "\" appears twice");
            expect(':');
            o.back().second = parse_value();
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
            const auto c = static_cast<unsigned char>(text_[pos_]);
            if (c == '"') {
                ++pos_;
                return s;
            }
            if (c == '\n') fail("line break inside a string");
            if (c < 0x20) fail("control character " + std::to_string(c) + " inside a string (write it escaped)");
            if (c >= 0x80) {
                append_utf8_sequence(s);
                continue;
            }
            ++pos_;
            if (c != '\\') {
                s += static_cast<char>(c);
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
                case 'u': append_code_point(s, parse_escaped_code_point()); break;
                default: fail("unknown escape '\\" + printable(std::string_view(&e, 1)) + "' in a string");
            }
        }
        fail("unterminated string");
    }

    // Four hex digits after "\u".
    std::uint32_t parse_hex4() {
        if (pos_ + 4 > text_.size()) fail("\\u needs four hex digits");
        std::uint32_t v = 0;
        for (int k = 0; k < 4; ++k) {
            const char h = text_[pos_++];
            v <<= 4U;
            if (h >= '0' && h <= '9')
                v |= static_cast<std::uint32_t>(h - '0');
            else if (h >= 'a' && h <= 'f')
                v |= static_cast<std::uint32_t>(h - 'a' + 10);
            else if (h >= 'A' && h <= 'F')
                v |= static_cast<std::uint32_t>(h - 'A' + 10);
            else
                fail("\\u needs four hex digits");
        }
        return v;
    }

    // The code point of "\uXXXX", or of a surrogate pair "\uD8XX\uDCXX".
    std::uint32_t parse_escaped_code_point() {
        const std::uint32_t first = parse_hex4();
        if (first >= 0xDC00 && first <= 0xDFFF) fail("\\u escape is a lone low surrogate");
        if (first < 0xD800 || first > 0xDBFF) return first;
        if (text_.substr(pos_, 2) != "\\u") fail("\\u escape is a high surrogate without its low half");
        pos_ += 2;
        const std::uint32_t second = parse_hex4();
        if (second < 0xDC00 || second > 0xDFFF) fail("\\u escape is a high surrogate without its low half");
        return 0x10000 + ((first - 0xD800) << 10U) + (second - 0xDC00);
    }

    static void append_code_point(std::string& s, std::uint32_t cp) {
        const auto byte = [&](std::uint32_t b) { s += static_cast<char>(b); };
        if (cp < 0x80) {
            byte(cp);
        } else if (cp < 0x800) {
            byte(0xC0 | (cp >> 6U));
            byte(0x80 | (cp & 0x3FU));
        } else if (cp < 0x10000) {
            byte(0xE0 | (cp >> 12U));
            byte(0x80 | ((cp >> 6U) & 0x3FU));
            byte(0x80 | (cp & 0x3FU));
        } else {
            byte(0xF0 | (cp >> 18U));
            byte(0x80 | ((cp >> 12U) & 0x3FU));
            byte(0x80 | ((cp >> 6U) & 0x3FU));
            byte(0x80 | (cp & 0x3FU));
        }
    }

    // One UTF-8 encoded character from the text, checked (`utf8_length`),
    // appended as it is.
    void append_utf8_sequence(std::string& s) {
        const std::size_t length = utf8_length(text_, pos_);
        if (length == 0) fail("invalid UTF-8 in a string");
        s.append(text_.substr(pos_, length));
        pos_ += length;
    }

    bool parse_bool_or_null(std::string_view word) {
        if (text_.substr(pos_, word.size()) != word) fail("unknown literal (expected true, false or null)");
        pos_ += word.size();
        return true;
    }

    Value::Data parse_literal() {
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
        const std::string_view token = text_.substr(start, pos_ - start);
        if (!is_json_number(token))
            fail("expected a value, found '" + printable(text_.substr(start, std::max<std::size_t>(token.size(), 1))) +
                 "'");
        double v = 0.0;
        const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
        if (ec == std::errc::result_out_of_range) {
            // from_chars says so of a number too close to zero as well: that
            // one is zero (of its sign), as strtod reads it.
            if (!is_below_one(token)) fail("number " + printable(token) + " is beyond a double's range");
            return token.front() == '-' ? -0.0 : 0.0;
        }
        if (ec != std::errc{} || end != token.data() + token.size())
            fail("expected a value, found '" + printable(token) + "'");
        return v;
    }

    // Whether a JSON number's magnitude is below 1 (its first nonzero digit
    // stands after the decimal point once the exponent is applied): an
    // out-of-range number is then an underflow, else an overflow.
    static bool is_below_one(std::string_view t) {
        const std::size_t end = std::min(t.find_first_of("eE"), t.size());
        const std::size_t point = std::min(t.find('.'), end);
        const std::size_t first = t.find_first_of("123456789");
        if (first >= end) return false;  // zero, never out of range
        // The power of ten of the first nonzero digit, before the e part.
        const long long digit = first < point ? static_cast<long long>(point - first) - 1
                                              : -static_cast<long long>(first - point);
        long long exponent = 0;
        std::size_t k = end + 1;
        const bool negative = k < t.size() && t[k] == '-';
        if (k < t.size() && (t[k] == '-' || t[k] == '+')) ++k;
        for (; k < t.size(); ++k)  // saturating, far beyond any double's exponent
            if (exponent < 1'000'000'000'000LL) exponent = exponent * 10 + (t[k] - '0');
        return digit + (negative ? -exponent : exponent) < 0;
    }

    // RFC 8259: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    static bool is_json_number(std::string_view t) {
        std::size_t i = 0;
        const auto digits = [&] {
            const std::size_t from = i;
            while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i;
            return i - from;
        };
        if (i < t.size() && t[i] == '-') ++i;
        if (i < t.size() && t[i] == '0')
            ++i;
        else if (digits() == 0)
            return false;
        if (i < t.size() && t[i] == '.') {
            ++i;
            if (digits() == 0) return false;
        }
        if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
            ++i;
            if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
            if (digits() == 0) return false;
        }
        return i == t.size();
    }

    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    std::size_t line_ = 1;
    std::size_t depth_ = 0;
};

[[nodiscard]] inline Value parse(std::string_view text, const std::string& source = "<json>") {
    return Parser(text, source).parse_document();
}

[[nodiscard]] inline Value parse_file(const std::string& path) {
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (error || !std::filesystem::exists(status)) throw InvalidInput("scene_file", "cannot open '" + path + "'");
    if (!std::filesystem::is_regular_file(status))
        throw InvalidInput("scene_file", "'" + path + "' is not a regular file (a directory, FIFO or device)");
    const std::uintmax_t bytes = std::filesystem::file_size(path, error);
    if (error || bytes > max_file_bytes)
        throw InvalidInput("scene_file", "'" + path + "' is larger than " + std::to_string(max_file_bytes) + " bytes");
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InvalidInput("scene_file", "cannot open '" + path + "'");
    std::ostringstream buffer;
    buffer << file.rdbuf();
    return parse(buffer.str(), path);
}

}  // namespace aobest::json
