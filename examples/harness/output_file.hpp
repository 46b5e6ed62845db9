#pragma once
// Output files of the tools, written whole or not at all: the text goes to
// PATH.partial beside PATH and `commit()` renames it over PATH, so a kill or
// a SIGINT mid-write leaves no half-written PATH. `require_writable` checks a
// path before any planning, so a bad --out or --json fails in a second, not
// after the run.

#include "cli.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace aobest::bench {

/// Refuses, naming `flag`, a path the program could not write: a directory,
/// or one in a directory that is missing or not writable. Leaves nothing
/// behind.
inline void require_writable(const std::string& path, const std::string& flag) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
        throw UsageError(flag + ": '" + path + "' is a directory, not a file to write");
    const std::string probe = path + ".partial";
    if (std::FILE* f = std::fopen(probe.c_str(), "wb")) {
        std::fclose(f);
        std::remove(probe.c_str());
        return;
    }
    throw UsageError(flag + ": cannot write '" + path + "' (is its directory there and writable?)");
}

class OutputFile {
public:
    OutputFile(std::string path, std::string flag)
        : path_(std::move(path)), flag_(std::move(flag)), partial_(path_ + ".partial"), out_(partial_) {
        if (!out_) throw UsageError(flag_ + ": cannot write '" + path_ + "'");
    }
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    ~OutputFile() {
        if (committed_) return;
        out_.close();
        std::remove(partial_.c_str());
    }

    [[nodiscard]] std::ostream& stream() { return out_; }

    /// The whole text is written: PATH now holds it.
    void commit() {
        out_.close();
        std::error_code error;
        if (out_.fail()) throw UsageError(flag_ + ": writing '" + path_ + "' failed");
        std::filesystem::rename(partial_, path_, error);
        if (error) throw UsageError(flag_ + ": cannot write '" + path_ + "': " + error.message());
        committed_ = true;
    }

private:
    std::string path_;
    std::string flag_;
    std::string partial_;
    std::ofstream out_;
    bool committed_ = false;
};

}  // namespace aobest::bench
