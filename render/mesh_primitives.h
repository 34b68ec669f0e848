#pragma once
// Unit meshes the skeleton drawer instances: a limb segment and a sphere, as plain triangles.

#include <vector>

#include <glm/glm.hpp>

namespace ks::render {

/// One vertex of a lit mesh.
struct MeshVertex {
  /// Position in the mesh's own space.
  glm::vec3 position;
  /// Outward unit normal in the mesh's own space.
  glm::vec3 normal;
};

/// A closed, tapered tube along +y from y = 0 (radius 1) to y = 1 (radius `tip_radius`), as a
/// triangle list with `sides` faces around.
std::vector<MeshVertex> make_limb_mesh(int sides, float tip_radius);

/// A sphere of radius 1 around the origin, as a triangle list.
std::vector<MeshVertex> make_sphere_mesh(int rings, int segments);

}  // namespace ks::render
