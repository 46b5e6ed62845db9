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
    CHECK_THROWS_WITH_AS(require_writable(missing_dir, "--json"),
                         ("--json: cannot write '" + missing_dir + "' (is its directory there and writable?)").c_str(),
                         UsageError);
    const std::string dir = std::filesystem::temp_directory_path().string();
    CHECK_THROWS_WITH_AS(require_writable(dir, "--out"),
                         ("--out: '" + dir + "' is a directory, not a file to write").c_str(), UsageError);
    const std::string fine = scratch("fine.json");
    CHECK_NOTHROW(require_writable(fine, "--out"));
    CHECK_FALSE(std::filesystem::exists(fine));
    CHECK_FALSE(std::filesystem::exists(fine + ".partial"));
}
