#version 330 core
// Procedural floor: anti-aliased grid lines (fine and major), fading with distance, with a
// soft contact shadow under the dancer.

in vec3 v_world;

uniform vec3 u_centre;
uniform float u_half_size;
uniform float u_cell;          // fine grid spacing in metres
uniform int u_major_every;     // a major line every this many cells
uniform vec3 u_floor_colour;
uniform vec3 u_line_colour;
uniform vec2 u_shadow_centre;  // on the floor (x, z)
uniform float u_shadow_radius;
uniform float u_shadow_strength;

out vec4 f_colour;

// Coverage of grid lines of a given spacing at this fragment, about one pixel wide.
float grid_lines(vec2 p, float spacing) {
  vec2 q = p / spacing;
  vec2 width = fwidth(q);
  vec2 distance_to_line = abs(fract(q - 0.5) - 0.5) / max(width, vec2(1e-6));
  float line = 1.0 - min(min(distance_to_line.x, distance_to_line.y), 1.0);
  // Far away, lines denser than a pixel would shimmer: fade them out instead.
  float density = max(width.x, width.y);
  return line * (1.0 - smoothstep(0.3, 0.6, density));
}

void main() {
  vec2 p = v_world.xz;
  float fine = grid_lines(p, u_cell);
  float major = grid_lines(p, u_cell * float(u_major_every));
  vec3 colour = mix(u_floor_colour, u_line_colour, max(fine * 0.35, major * 0.8));

  float r = length(p - u_shadow_centre) / max(u_shadow_radius, 1e-4);
  float shadow = u_shadow_strength * (1.0 - smoothstep(0.0, 1.0, r));
  colour *= 1.0 - 0.7 * shadow;

  float edge = length(p - u_centre.xz) / u_half_size;
  float alpha = 1.0 - smoothstep(0.6, 1.0, edge);
  f_colour = vec4(colour, alpha);
}
