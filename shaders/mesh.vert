#version 330 core
// Instanced lit geometry: one unit mesh (bone or joint) placed by a per-instance matrix.

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 a_model;  // takes locations 2 to 5
layout(location = 6) in vec3 a_colour;

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_colour;

void main() {
  vec4 world = a_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  // Bones are scaled unevenly (thin and long), so normals need the inverse transpose.
  v_normal = transpose(inverse(mat3(a_model))) * a_normal;
  v_colour = a_colour;
  gl_Position = u_view_projection * world;
}
