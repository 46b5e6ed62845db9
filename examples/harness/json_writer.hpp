#pragma once
// A minimal streaming JSON writer for the harness's result files: objects,
// arrays, strings, numbers (shortest round-trip form; non-finite as null),
// booleans. Commas and indentation are handled here so callers write values
// in order and nothing else.

#include <charconv>
#include <cmath>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace aobest::bench {

class JsonWriter {
public:
    explicit JsonWriter(std::ostream& out) : out_(out) {}

    JsonWriter& begin_object() { return open('{'); }
    JsonWriter& end_object() { return close('}'); }
    JsonWriter& begin_array() { return open('['); }
    JsonWriter& end_array() { return close(']'); }

    JsonWriter& key(std::string_view name) {
        separate();
        write_string(name);
        out_ << ": ";
        after_key_ = true;
        return *this;
    }

    JsonWriter& value(double v) {
        separate();
        if (!std::isfinite(v)) {
            out_ << "null";
        } else {
            char buffer[64];
            const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
            out_ << std::string_view(buffer, static_cast<std::size_t>(end - buffer));
        }
        return *this;
    }
    JsonWriter& value(std::size_t v) {
        separate();
        out_ << v;
        return *this;
    }
    JsonWriter& value(bool v) {
        separate();
        out_ << (v ? "true" : "false");
        return *this;
    }
    JsonWriter& value(std::string_view v) {
        separate();
        write_string(v);
        return *this;
    }
    JsonWriter& value(const char* v) { return value(std::string_view(v)); }

    template <class T>
    JsonWriter& field(std::string_view name, const T& v) {
        key(name);
        return value(v);
    }

private:
    JsonWriter& open(char bracket) {
        separate();
        out_ << bracket;
        first_.push_back(true);
        return *this;
    }
    JsonWriter& close(char bracket) {
        const bool empty = first_.back();
        first_.pop_back();
        if (!empty) newline();
        out_ << bracket;
        if (first_.empty()) out_ << '\n';
        return *this;
    }
    // Writes the comma and line break that come before a value or key.
    void separate() {
        if (after_key_) {
            after_key_ = false;
            return;
        }
        if (first_.empty()) return;
        if (!first_.back()) out_ << ',';
        first_.back() = false;
        newline();
    }
    void newline() { out_ << '\n' << std::string(2 * first_.size(), ' '); }
    void write_string(std::string_view s) {
        out_ << '"';
        for (const char c : s) {
            switch (c) {
                case '"': out_ << "\\\""; break;
                case '\\': out_ << "\\\\"; break;
                case '\n': out_ << "\\n"; break;
                case '\t': out_ << "\\t"; break;
                default:
                    if (static_cast<unsigned char>(c) < 0x20) {
                        constexpr char hex[] = "0123456789abcdef";
                        out_ << "\\u00" << hex[(c >> 4) & 0xF] << hex[c & 0xF];
                    } else {
                        out_ << c;
                    }
            }
        }
        out_ << '"';
    }

    std::ostream& out_;
    std::vector<bool> first_;
    bool after_key_ = false;
};

}  // namespace aobest::bench
