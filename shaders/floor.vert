#version 330 core
// A square of floor centred under the dancer, at the floor height.

layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2

uniform mat4 u_view_projection;
uniform vec3 u_centre;
uniform float u_half_size;

out vec3 v_world;

void main() {
  v_world = u_centre + vec3(a_corner.x, 0.0, a_corner.y) * u_half_size;
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
