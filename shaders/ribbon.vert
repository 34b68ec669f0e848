#version 330 core
// The root's path as a flat ribbon; `a_phase` is the time along the clip in [0, 1].

layout(location = 0) in vec3 a_position;
layout(location = 1) in float a_phase;

uniform mat4 u_view_projection;

out float v_phase;

void main() {
  v_phase = a_phase;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
