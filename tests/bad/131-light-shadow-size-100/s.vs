attribute vec3 a_posL;
void main() { gl_Position = vec4(a_posL, 1.0); }
