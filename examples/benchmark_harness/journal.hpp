#pragma once
// A campaign's journal: every finished task (a query planned, a plan rolled
// out) is appended as one line the moment it ends, so that a campaign killed
// after hours resumes (--resume) where it stopped instead of starting over,
// and a finished one can be extended (more queries or plans per line).
//
// The first line describes the campaign; a journal of another campaign is
// refused, never mixed in. Each further line is a task's key, a tab, and its
// result as numbers written shortest-round-trip (std::to_chars), so resumed
// plans are bit-identical to the planned ones.

#include "cli.hpp"

#include <charconv>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace aobest::bench {

class Journal {
public:
    /// Opens `path` for `header`'s campaign. With `resume`, reads the tasks an
    /// earlier run of the same campaign recorded there (none if there is no
    /// file); otherwise starts the file afresh.
    Journal(std::string path, const std::string& header, bool resume) : path_(std::move(path)) {
        if (resume) read(header);
        // Written anew, also on resume: a line the kill cut short is gone, and
        // the next one does not continue it.
        file_.open(path_, std::ios::trunc);
        if (!file_) throw UsageError("journal: cannot write '" + path_ + "'");
        file_ << header << '\n' << std::flush;
        for (const auto& [key, values] : entries_) append(key, values);
    }

    [[nodiscard]] const std::string& path() const noexcept { return path_; }
    [[nodiscard]] std::size_t resumed() const noexcept { return entries_.size(); }

    /// The result recorded for `key` by an earlier run, if any.
    [[nodiscard]] std::optional<std::vector<double>> find(const std::string& key) const {
        if (const auto it = entries_.find(key); it != entries_.end()) return it->second;
        return std::nullopt;
    }

    /// Records a finished task (any thread); the line is on disk on return.
    void append(const std::string& key, const std::vector<double>& values) {
        std::string line = key + '\t';
        char buffer[64];
        for (const double v : values) {
            const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
            line.append(buffer, end).push_back(' ');
        }
        line.back() = '\n';
        const std::lock_guard lock(mutex_);
        file_ << line << std::flush;
    }

private:
    void read(const std::string& header) {
        std::ifstream in(path_);
        if (!in) return;
        std::string line;
        if (!std::getline(in, line)) return;
        if (line != header)
            throw UsageError("--resume: journal '" + path_ + "' is of another campaign: it was started as\n  " + line +
                             "\nand this run is\n  " + header);
        std::size_t number = 1;
        while (std::getline(in, line)) {
            ++number;
            // A line cut by the kill that stopped the run has no newline: std::getline
            // returns it at the end of the file, and it is dropped there.
            if (in.eof()) break;
            const std::size_t tab = line.find('\t');
            if (tab == std::string::npos) throw malformed(number, line);
            entries_[line.substr(0, tab)] = numbers(std::string_view(line).substr(tab + 1), number, line);
        }
    }

    [[nodiscard]] std::vector<double> numbers(std::string_view text, std::size_t number,
                                              const std::string& line) const {
        std::vector<double> out;
        const char* p = text.data();
        const char* const end = text.data() + text.size();
        while (p < end) {
            double v = 0.0;
            const auto [next, ec] = std::from_chars(p, end, v);
            if (ec != std::errc{} || (next != end && *next != ' ')) throw malformed(number, line);
            out.push_back(v);
            p = next + 1;
        }
        return out;
    }

    [[nodiscard]] UsageError malformed(std::size_t number, const std::string& line) const {
        return UsageError("--resume: journal '" + path_ + "' line " + std::to_string(number) + " is not a task: '" +
                          line.substr(0, 80) + "'");
    }

    std::string path_;
    std::map<std::string, std::vector<double>> entries_;
    std::ofstream file_;
    std::mutex mutex_;
};

}  // namespace aobest::bench
