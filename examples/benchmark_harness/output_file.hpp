#pragma once
// Output files of the tools, written whole or not at all: the text goes to
// PATH.partial beside PATH and `commit()` renames it over PATH, so a kill or
// a SIGINT mid-write leaves no half-written PATH. `require_writable` checks a
// path before any planning, so a bad --out or --json fails in a second, not
// after the run; and refuses an output that is one of the tool's inputs (the
// scene file, its meshes, a plan), which the rename would replace.

#include "cli.hpp"

#include <aobest/io/scene_file.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

namespace aobest::bench {

/// A file a tool reads, and what it is to the user ("the scene file").
struct InputFile {
    std::string role;
    std::string path;
};
using InputFiles = std::vector<InputFile>;

/// The scene file and the mesh files it names.
[[nodiscard]] inline InputFiles scene_inputs(const SceneFile& file) {
    InputFiles inputs{{"the scene file", file.source}};
    for (const auto* meshes : {&file.part_meshes, &file.environment_meshes})
        for (const MeshRef& mesh : *meshes) inputs.push_back({"the mesh of " + mesh.field, mesh.path});
    return inputs;
}

/// The inputs of the scene file at `path`: it and, when it reads, its meshes
/// (a file that does not read is refused by the read that follows, with
/// its error).
[[nodiscard]] inline InputFiles scene_file_inputs(const std::string& path) {
    try {
        return scene_inputs(load_scene_file(path));
    } catch (const InvalidInput&) {
        return {{"the scene file", path}};
    }
}

/// True when `a` and `b` name the same file: the same one on disk (through
/// links too), or the same path once made absolute and normal.
[[nodiscard]] inline bool same_file(const std::string& a, const std::string& b) {
    std::error_code error;
    if (std::filesystem::equivalent(a, b, error)) return true;
    const auto absolute_a = std::filesystem::weakly_canonical(a, error);
    if (error) return false;
    const auto absolute_b = std::filesystem::weakly_canonical(b, error);
    return !error && absolute_a == absolute_b;
}

/// Refuses, naming `flag` and both paths, an output at one of `inputs`:
/// writing it would replace what the tool reads.
inline void require_not_an_input(const std::string& path, const std::string& flag, const InputFiles& inputs) {
    for (const InputFile& input : inputs)
        if (same_file(path, input.path))
            throw UsageError(flag + ": '" + path + "' is " + input.role + " '" + input.path +
                             "'; an output never replaces an input, choose another path");
}

/// Refuses, naming `flag`, a path the program could not write: one of
/// `inputs`, a directory, or one in a directory that is missing or not
/// writable. Leaves nothing behind.
inline void require_writable(const std::string& path, const std::string& flag, const InputFiles& inputs) {
    require_not_an_input(path, flag, inputs);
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
