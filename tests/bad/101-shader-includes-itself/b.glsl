#include "a.glsl" // a mistake: a.glsl includes this file
float half(float x) { return 0.5 * x; }
