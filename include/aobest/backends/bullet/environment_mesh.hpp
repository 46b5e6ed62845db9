#pragma once
// How an environment's mesh files enter a Bullet scene (the scene file's
// `contact.bullet.environment_mesh`): each closed surface as one static
// triangle mesh, or as the convex pieces it is cut into (io/mesh_pieces.hpp).
// Its own header, Bullet-free, so that the settings reader (settings.hpp)
// and the engine (bullet_engine.hpp) name the same choice.

#include <string_view>

namespace aobest::bullet {

enum class EnvironmentMesh { pieces, triangles };

[[nodiscard]] constexpr std::string_view to_string(EnvironmentMesh how) noexcept {
    return how == EnvironmentMesh::pieces ? "pieces" : "triangles";
}

}  // namespace aobest::bullet
