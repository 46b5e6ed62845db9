// Mesh files as convex pieces: a convex object is one piece, a concave one is
// cut (its figures reported, its pieces kept beside the file and read back
// bit for bit) or refused with its concavity; never its hull.
#include "aobest/io/mesh_pieces.hpp"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

using namespace aobest;

namespace {

const std::string meshes = std::string(AOBEST_SCENE_DIR) + "/meshes/";

// A copy of a shipped mesh in a fresh directory, without its kept pieces.
MeshRef fresh_copy(const std::string& name, const std::string& directory) {
    const auto dir = std::filesystem::temp_directory_path() / directory;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(meshes + name, dir / name);
    MeshRef ref;
    ref.path = (dir / name).string();
    ref.scale = 0.001;
    ref.field = "part.meshes[0]";
    return ref;
}

}  // namespace

TEST_CASE("a convex part is one piece, its own vertices, and nothing is reported or kept") {
    const MeshRef peg = fresh_copy("round-peg.stl", "aobest-pieces-convex");
    const MeshPieces read = convex_pieces_of(peg);
    REQUIRE(read.pieces.size() == 1);
    CHECK(read.pieces[0].vertices.size() == 66);
    CHECK(read.decompositions.empty());
    CHECK_FALSE(std::filesystem::exists(peg.path + ".pieces.json"));
}

TEST_CASE("the L part is cut into two pieces, reported with its figures, kept, and read back bit for bit") {
    const MeshRef l = fresh_copy("l-part.stl", "aobest-pieces-l");
    const MeshPieces first = convex_pieces_of(l);
    REQUIRE(first.pieces.size() == 2);
    REQUIRE(first.decompositions.size() == 1);
    const MeshDecompositionReport& report = first.decompositions[0];
    CHECK(report.concavity_m == doctest::Approx(0.010));
    CHECK(report.pieces == 2);
    CHECK(std::abs(report.volume_error) < 1e-9);
    CHECK_FALSE(report.from_kept_file);
    CHECK(report.not_kept_because.empty());
    CHECK(report.sentence().find("part.meshes[0] \"" + l.path + "\": object \"object 1\" is not convex (reaches 10 mm") !=
          std::string::npos);
    REQUIRE(std::filesystem::exists(l.path + ".pieces.json"));

    const MeshPieces second = convex_pieces_of(l);
    REQUIRE(second.decompositions.size() == 1);
    CHECK(second.decompositions[0].from_kept_file);
    REQUIRE(second.pieces.size() == first.pieces.size());
    for (std::size_t k = 0; k < first.pieces.size(); ++k) CHECK(second.pieces[k].vertices == first.pieces[k].vertices);

    // Another scale is another part: cut again, and the kept file follows it.
    MeshRef larger = l;
    larger.scale = 0.002;
    const MeshPieces scaled = convex_pieces_of(larger);
    CHECK_FALSE(scaled.decompositions[0].from_kept_file);
    CHECK(scaled.decompositions[0].concavity_m == doctest::Approx(0.020));
}

TEST_CASE("a kept file of another mesh is not believed; one that cannot be written is said") {
    const MeshRef l = fresh_copy("l-part.stl", "aobest-pieces-stale");
    std::ofstream(l.path + ".pieces.json") << R"({"version": 1, "source": "0000000000000000", "scale": 0.001, "objects": []})";
    const MeshPieces read = convex_pieces_of(l);
    CHECK_FALSE(read.decompositions[0].from_kept_file);
    CHECK(read.pieces.size() == 2);
    std::filesystem::remove(l.path + ".pieces.json");
    std::filesystem::create_directory(l.path + ".pieces.json");  // a directory where the file would go
    const MeshPieces unkept = convex_pieces_of(l);
    CHECK(unkept.pieces.size() == 2);
    CHECK(unkept.decompositions[0].not_kept_because.find("cannot replace") != std::string::npos);
    CHECK(unkept.decompositions[0].sentence().find("(not kept: cannot replace") != std::string::npos);
}

TEST_CASE("\"concave\": \"refuse\" refuses the L with its concavity, naming the member, the file and the object") {
    MeshRef l = fresh_copy("l-part.stl", "aobest-pieces-refuse");
    l.concave = ConcavePolicy::refuse;
    try {
        (void)convex_pieces_of(l);
        FAIL("no refusal");
    } catch (const InvalidInput& e) {
        CHECK(e.field() == "part.meshes[0].path");
        const std::string what = e.what();
        CHECK(what.find(l.path) != std::string::npos);
        CHECK(what.find("object \"object 1\" is not convex") != std::string::npos);
        CHECK(what.find("lies 10 mm outside the plane of its face") != std::string::npos);
    }
}

namespace {

// The thinnest extent of a piece: its spread along its points' least principal axis.
double thickness(const std::vector<Vector3>& piece) {
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    Vector3 mean = Vector3::Zero();
    for (const Vector3& v : piece) mean += v / static_cast<double>(piece.size());
    for (const Vector3& v : piece) scatter += (v - mean) * (v - mean).transpose();
    const Vector3 axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(0);
    double lo = 1e300, hi = -1e300;
    for (const Vector3& v : piece) {
        lo = std::min(lo, axis.dot(v));
        hi = std::max(hi, axis.dot(v));
    }
    return hi - lo;
}

}  // namespace

TEST_CASE("the round hole's block is cut into fat sectors, none thinner than 10 mm, not wedges") {
    MeshRef ref;
    ref.path = meshes + "round-hole-block.stl";
    ref.scale = 0.001;
    ref.field = "environment.meshes[0]";
    const MeshPieces read = convex_pieces_of(ref);
    CHECK(read.pieces.size() == 33);
    for (const ConvexPiece& piece : read.pieces) CHECK(thickness(piece.vertices) > 0.0099);  // the floor is 10 mm
}

TEST_CASE("the shipped concave meshes' kept pieces are current") {
    for (const char* name : {"l-part.stl", "l-pocket-block.stl", "round-hole-block.stl", "chamfered-hole-block.stl"}) {
        CAPTURE(name);
        MeshRef ref;
        ref.path = meshes + name;
        ref.scale = 0.001;
        ref.field = "environment.meshes[0]";
        const MeshPieces read = convex_pieces_of(ref);
        REQUIRE(read.decompositions.size() == 1);
        CHECK(read.decompositions[0].from_kept_file);
        CHECK(std::abs(read.decompositions[0].volume_error) < 1e-9);
    }
}
