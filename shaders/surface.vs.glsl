// The vertex stage of the sky's materials (glass.vs and mirror.vs include it): world-space
// position and normal for the fragment stage, as phong.vs computes them.
in vec3 a_posL;
in vec3 a_normL;

uniform mat4 u_WVP;
uniform mat4 u_W;
// transpose(inverse(mat3(u_W))), set by the engine: right for a non-uniform SCALE too.
uniform mat3 u_normalMatrix;

out vec3 v_posW;
out vec3 v_normW;

void main() {
  v_posW = (u_W * vec4(a_posL, 1.0)).xyz;
  v_normW = u_normalMatrix * a_normL;
  gl_Position = u_WVP * vec4(a_posL, 1.0);
}
