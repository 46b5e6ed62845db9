// The tools' output files: written whole or not at all, and a path that
// cannot be written refused before any work.
#include "output_file.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using namespace aobest::bench;

namespace {

std::string scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "aobest-output-file-test";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::filesystem::remove(path);
    return path.string();
}

std::string contents(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("an output file appears whole at commit, and not at all when the program stops before") {
    const std::string path = scratch("plan.json");
    {
        OutputFile out(path, "--out");
        out.stream() << "{\"half\": ";
        CHECK_FALSE(std::filesystem::exists(path));  // a reader never sees the half
    }  // stopped before commit, as by an exception
    CHECK_FALSE(std::filesystem::exists(path));
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    {
        OutputFile out(path, "--out");
        out.stream() << "{\"whole\": true}\n";
        out.commit();
    }
    CHECK(contents(path) == "{\"whole\": true}\n");
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST_CASE("an output path that cannot be written is refused by its flag, leaving nothing") {
    const std::string missing_dir = scratch("no-such-dir") + "/plan.json";
    CHECK_THROWS_WITH_AS(require_writable(missing_dir, "--json", {}),
                         ("--json: cannot write '" + missing_dir + "' (is its directory there and writable?)").c_str(),
                         UsageError);
    const std::string dir = std::filesystem::temp_directory_path().string();
    CHECK_THROWS_WITH_AS(require_writable(dir, "--out", {}),
                         ("--out: '" + dir + "' is a directory, not a file to write").c_str(), UsageError);
    const std::string fine = scratch("fine.json");
    CHECK_NOTHROW(require_writable(fine, "--out", {}));
    CHECK_FALSE(std::filesystem::exists(fine));
    CHECK_FALSE(std::filesystem::exists(fine + ".partial"));
}

TEST_CASE("an output that is one of the inputs is refused, naming the flag and both paths, by any path to it") {
    const std::string scene = scratch("mine.json");
    { std::ofstream(scene) << "{}\n"; }
    const InputFiles inputs{{"the scene file", scene}};
    CHECK_THROWS_WITH_AS(require_writable(scene, "--out", inputs),
                         ("--out: '" + scene + "' is the scene file '" + scene +
                          "'; an output never replaces an input, choose another path")
                             .c_str(),
                         UsageError);
    const auto dir = std::filesystem::path(scene).parent_path();
    const std::string roundabout = (dir / "." / ".." / dir.filename() / "mine.json").string();
    CHECK_THROWS_AS(require_writable(roundabout, "--json", inputs), UsageError);
    const std::string link = scratch("link.json");
    std::filesystem::create_symlink(scene, link);
    CHECK_THROWS_AS(require_writable(link, "--html", inputs), UsageError);
    CHECK(contents(scene) == "{}\n");
    CHECK_NOTHROW(require_writable(scratch("other.json"), "--out", inputs));
}

TEST_CASE("a scene's inputs are the scene file and the meshes it names") {
    const std::string path = std::string(AOBEST_SCENE_DIR) + "/peg-3d-mesh.json";
    const aobest::SceneFile file = aobest::load_scene_file(path);
    const InputFiles inputs = scene_inputs(file);
    REQUIRE(inputs.size() == 1 + file.part_meshes.size() + file.environment_meshes.size());
    REQUIRE(inputs.size() > 1);
    CHECK(inputs.front().path == path);
    CHECK_THROWS_WITH_AS(require_writable(inputs.back().path, "--html", inputs),
                         doctest::Contains("is the mesh of "), UsageError);
}
