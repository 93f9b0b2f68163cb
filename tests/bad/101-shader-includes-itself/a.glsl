// tint(), with the helpers of b.glsl
#include "b.glsl"
vec4 tint() { return vec4(half(1.0)); }
