#version 330 core
// The path already travelled is solid; the path still ahead is faint.

in float v_phase;

uniform float u_current_phase;
uniform vec3 u_colour;

out vec4 f_colour;

void main() {
  float travelled = 1.0 - smoothstep(u_current_phase, u_current_phase + 0.002, v_phase);
  f_colour = vec4(u_colour, mix(0.25, 0.85, travelled));
}
