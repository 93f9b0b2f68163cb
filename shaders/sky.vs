#version 300 es
// The sky: a cube texture on a box that follows the camera, drawn behind everything. The box's
// local position, turned by the object's rotation and scale, is the world direction the fragment
// looks along; the box is centred on the camera and written at depth 1 (z = w), where the
// renderer's LEQUAL depth test lets it through only where nothing else was drawn.
precision highp float;

in vec3 a_posL;

uniform mat4 u_W;
uniform mat4 u_VP;
uniform vec3 u_posCamW;

out vec3 v_dirW;

void main() {
  vec3 d = mat3(u_W) * a_posL;
  v_dirW = d;
  gl_Position = (u_VP * vec4(u_posCamW + d, 1.0)).xyww;
}
