#version 330 core
// Simple studio lighting: one white key light, a sky/ground fill and a faint highlight. The
// lights are grey so that shading changes brightness, never the hue of a body part.

in vec3 v_world;
in vec3 v_normal;
in vec3 v_colour;

uniform vec3 u_light_direction;  // unit vector towards the key light
uniform vec3 u_eye;

out vec4 f_colour;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  float key = max(dot(n, u_light_direction), 0.0);
  float fill = 0.5 + 0.5 * n.y;
  float highlight = pow(max(dot(n, normalize(u_light_direction + to_eye)), 0.0), 32.0);
  vec3 lit = v_colour * (0.22 + 0.18 * fill + 0.65 * key) + vec3(0.10 * highlight);
  f_colour = vec4(lit, 1.0);
}
