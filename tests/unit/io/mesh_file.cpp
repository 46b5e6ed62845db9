// Mesh files as CAD exports them: STL (binary and ASCII), PLY and OBJ read as
// the closed surfaces they hold, in metres; what cannot be used is refused
// with the scene-file member, the file and the object.
#include "aobest/io/mesh_file.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace aobest;

namespace {

const std::string meshes = std::string(AOBEST_SCENE_DIR) + "/meshes/";

MeshRef ref_to(const std::string& path, double scale = 0.001, std::string field = "part.meshes[0]") {
    MeshRef ref;
    ref.path = path;
    ref.scale = scale;
    ref.field = std::move(field);
    return ref;
}

std::filesystem::path temp_dir() {
    const auto dir = std::filesystem::temp_directory_path() / "aobest-mesh-file-tests";
    std::filesystem::create_directories(dir);
    return dir;
}

std::string write_temp(const std::string& name, const std::string& bytes) {
    const auto path = temp_dir() / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path.string();
}

// A binary STL of `mesh`'s triangles (in millimetres, as `scale` 0.001 reads them).
std::string binary_stl(const TriangleMesh& mesh) {
    std::string bytes(80, ' ');
    const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : mesh.triangles) {
        float values[12] = {};
        for (int corner = 0; corner < 3; ++corner)
            for (int axis = 0; axis < 3; ++axis)
                values[3 + 3 * corner + axis] = static_cast<float>(mesh.vertices[static_cast<std::size_t>(t[corner])][axis] * 1e3);
        bytes.append(reinterpret_cast<const char*>(values), sizeof values);
        bytes.append(2, '\0');
    }
    return bytes;
}

std::string cube_obj(const std::string& name, double x) {
    std::string text = "o " + name + "\n";
    for (int i = 0; i < 8; ++i)
        text += "v " + std::to_string(x + (i & 1)) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string((i >> 2) & 1) + "\n";
    return text;
}

std::string cube_faces(int first) {
    const int f[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
    std::string text;
    for (const auto& face : f)
        text += "f " + std::to_string(first + face[0]) + " " + std::to_string(first + face[1]) + " " +
                std::to_string(first + face[2]) + " " + std::to_string(first + face[3]) + "\n";
    return text;
}

std::string refusal(const MeshRef& ref) {
    try {
        (void)read_mesh_file(ref);
    } catch (const InvalidInput& e) {
        CHECK(e.field() == ref.field + ".path");
        CHECK(std::string(e.what()).find(ref.path) != std::string::npos);
        return e.what();
    }
    FAIL("no refusal of " << ref.path);
    return "";
}

}  // namespace

TEST_CASE("an ASCII STL and the same solid as a binary STL read as the same closed surface") {
    const auto ascii = read_mesh_file(ref_to(meshes + "square-peg.stl"));
    REQUIRE(ascii.size() == 1);
    CHECK(ascii[0].name == "square-peg");
    CHECK(ascii[0].mesh.vertices.size() == 10);  // 8 corners and the two cap centres
    CHECK(enclosed_volume(ascii[0].mesh) == doctest::Approx(10e-3 * 10e-3 * 50e-3));
    const auto binary = read_mesh_file(ref_to(write_temp("square-peg-binary.stl", binary_stl(ascii[0].mesh))));
    REQUIRE(binary.size() == 1);
    auto sorted = [](std::vector<Vector3> v) {
        std::sort(v.begin(), v.end(), [](const Vector3& a, const Vector3& b) {
            return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
        });
        return v;
    };
    const auto a = sorted(ascii[0].mesh.vertices), b = sorted(binary[0].mesh.vertices);
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK((a[i] - b[i]).norm() < 1e-9);
    CHECK(enclosed_volume(binary[0].mesh) == doctest::Approx(enclosed_volume(ascii[0].mesh)));
}

TEST_CASE("the shipped STL parts and fixtures are closed solids of the sizes they are drawn at") {
    const auto peg = read_mesh_file(ref_to(meshes + "round-peg.stl"));
    REQUIRE(peg.size() == 1);
    Eigen::AlignedBox3d box;
    for (const Vector3& v : peg[0].mesh.vertices) box.extend(v);
    CHECK(box.sizes().x() == doctest::Approx(0.010));
    CHECK(box.sizes().z() == doctest::Approx(0.050));
    for (const char* fixture : {"round-hole-block.stl", "chamfered-hole-block.stl", "l-pocket-block.stl", "l-part.stl"}) {
        CAPTURE(fixture);
        const auto objects = read_mesh_file(ref_to(meshes + fixture));
        REQUIRE(objects.size() == 1);
        CHECK(enclosed_volume(objects[0].mesh) > 0.0);
    }
}

TEST_CASE("an OBJ with two objects gives two, named; a PLY reads too; the pose and scale place them") {
    MeshRef two = ref_to(write_temp("two-cubes.obj", cube_obj("left", 0) + cube_faces(0) + cube_obj("right", 3) + cube_faces(8)), 0.01);
    two.pose.position = Vector3(0.0, 0.0, 1.0);
    const auto objects = read_mesh_file(two);
    REQUIRE(objects.size() == 2);
    CHECK(objects[0].name == "left");
    CHECK(objects[1].name == "right");
    CHECK(enclosed_volume(objects[1].mesh) == doctest::Approx(1e-6));
    CHECK(objects[1].mesh.pose.position.z() == 1.0);
    double leftmost = 1.0;
    for (const Vector3& v : objects[1].mesh.vertices) leftmost = std::min(leftmost, v.x());
    CHECK(leftmost == doctest::Approx(0.03));

    std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    const auto tetrahedron = read_mesh_file(ref_to(write_temp("tetrahedron.ply", ply), 1.0));
    REQUIRE(tetrahedron.size() == 1);
    CHECK(enclosed_volume(tetrahedron[0].mesh) == doctest::Approx(1.0 / 6.0));
}

TEST_CASE("a surface wound inside out is turned round") {
    std::string inverted = cube_obj("inside-out", 0);
    const int f[6][4] = {{1, 2, 4, 3}, {5, 7, 8, 6}, {1, 5, 6, 2}, {3, 4, 8, 7}, {1, 3, 7, 5}, {2, 6, 8, 4}};
    for (const auto& face : f)
        inverted += "f " + std::to_string(face[0]) + " " + std::to_string(face[1]) + " " + std::to_string(face[2]) + " " +
                    std::to_string(face[3]) + "\n";
    const auto objects = read_mesh_file(ref_to(write_temp("inside-out.obj", inverted), 1.0));
    REQUIRE(objects.size() == 1);
    CHECK(enclosed_volume(objects[0].mesh) == doctest::Approx(1.0));
}

TEST_CASE("mesh files that cannot be used are refused with the member, the file and the object") {
    CHECK(refusal(ref_to("/nonexistent/part.stl")).find("is not a regular file") != std::string::npos);
    const std::string open = refusal(ref_to(write_temp("open.obj", cube_obj("lidless", 0) + "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\n"), 1.0));
    CHECK(open.find("object \"lidless\" is not a closed, consistently wound surface: 4 edges") != std::string::npos);
    std::string sheet = "o sheet\n";  // a closed box 1e-10 thick
    for (int i = 0; i < 8; ++i)
        sheet += "v " + std::to_string(i & 1) + " " + std::to_string((i >> 1) & 1) + " " + ((i >> 2) & 1 ? "1e-10" : "0") + "\n";
    const std::string flat = refusal(ref_to(write_temp("flat.obj", sheet + cube_faces(0)), 1.0));
    CHECK(flat.find("object \"sheet\" encloses no volume") != std::string::npos);
    const std::string nan = refusal(ref_to(write_temp("nan.obj", "o peg\nv 0 0 0\nv 1 0 0\nv nan 1 0\n"), 1.0));
    CHECK(nan.find("line 4: vertex coordinate 'nan'") != std::string::npos);
    const std::string abc = refusal(ref_to(write_temp("abc.stl", "solid s\n facet normal 0 0 1\n  outer loop\n   vertex 0 abc 0\n"), 1.0));
    CHECK(abc.find("line 4: vertex coordinate 'abc'") != std::string::npos);
    const std::string garbage = refusal(ref_to(write_temp("garbage.stl", std::string("\x01\x02\x03 not a mesh", 16)), 1.0));
    CHECK(garbage.find("cannot be read as a mesh file") != std::string::npos);
    CHECK_THROWS_WITH_AS((void)read_mesh_file(ref_to(meshes + "round-peg.stl", 0.0, "environment.meshes[1]")),
                         doctest::Contains("environment.meshes[1].scale"), InvalidInput);
}
