#include "render/mesh_primitives.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace ks::render {

std::vector<MeshVertex> make_limb_mesh(int sides, float tip_radius) {
  std::vector<MeshVertex> v;
  const glm::vec3 bottom(0.0f), top(0.0f, 1.0f, 0.0f);
  for (int i = 0; i < sides; ++i) {
    const float a0 = glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(sides);
    const float a1 = glm::two_pi<float>() * static_cast<float>(i + 1) / static_cast<float>(sides);
    const glm::vec3 d0(std::cos(a0), 0.0f, std::sin(a0));
    const glm::vec3 d1(std::cos(a1), 0.0f, std::sin(a1));
    // A cone side leans inwards by (1 - tip_radius) over a height of 1.
    const glm::vec3 n0 = glm::normalize(d0 + glm::vec3(0.0f, 1.0f - tip_radius, 0.0f));
    const glm::vec3 n1 = glm::normalize(d1 + glm::vec3(0.0f, 1.0f - tip_radius, 0.0f));
    const glm::vec3 b0 = d0, b1 = d1;
    const glm::vec3 t0 = top + d0 * tip_radius, t1 = top + d1 * tip_radius;
    v.insert(v.end(), {{b0, n0}, {t0, n0}, {t1, n1}, {b0, n0}, {t1, n1}, {b1, n1}});
    v.insert(v.end(), {{bottom, {0, -1, 0}}, {b1, {0, -1, 0}}, {b0, {0, -1, 0}}});
    v.insert(v.end(), {{top, {0, 1, 0}}, {t0, {0, 1, 0}}, {t1, {0, 1, 0}}});
  }
  return v;
}

std::vector<MeshVertex> make_sphere_mesh(int rings, int segments) {
  std::vector<MeshVertex> v;
  auto point = [&](int ring, int segment) {
    const float theta = glm::pi<float>() * static_cast<float>(ring) / static_cast<float>(rings);
    const float phi =
        glm::two_pi<float>() * static_cast<float>(segment) / static_cast<float>(segments);
    const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                      std::sin(theta) * std::sin(phi));
    return MeshVertex{p, p};
  };
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const MeshVertex a = point(r, s), b = point(r + 1, s);
      const MeshVertex c = point(r + 1, s + 1), d = point(r, s + 1);
      v.insert(v.end(), {a, b, c, a, c, d});
    }
  }
  return v;
}

}  // namespace ks::render
