// The engine's effect shaders in plain C++: the fire's uv displacement (shaders/fire.fs) and the
// normal-mapped normal (shaders/normalmap.fs), the reference their pixels are checked against.
// Lighting and fog are those of shading.h. docs/EFFECTS.md gives the formulas.
#pragma once

#include <functional>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "formats/rm.h"
#include "formats/tga.h"

namespace phong {

// A texture lookup at uv, as the shader's texture() gives it: 0..1 per channel.
using Sample2D = std::function<glm::vec4(glm::vec2 uv)>;

// ---- Fire: u_texture0 colour, u_texture1 displacement map, u_texture2 alpha mask ----------

// Where the displacement map is read: (uv.x, uv.y + time), so it scrolls along v with time.
glm::vec2 fireDisplacementUv(glm::vec2 uv, float time);
// offset = (2 * displacement.rg - 1) * dMax: each of r, g moves the colour lookup by up to dMax.
glm::vec2 fireOffset(glm::vec2 displacement, float dMax);
// alpha = colour.a * mask.r, the mask read at the undisplaced uv.
float fireAlpha(float colourAlpha, float maskRed);
// The fire's colour before fog: (colour(uv + offset).rgb, fireAlpha(colour(uv + offset).a,
// mask(uv).r)), with offset from the displacement map at fireDisplacementUv(uv, time).
glm::vec4 fireTexel(glm::vec2 uv, float time, float dMax, const Sample2D& colour,
                    const Sample2D& displacement, const Sample2D& mask);

// ---- Normal map: u_texture0 colour, u_texture1 tangent-space normal map ------------------

// A surface's tangent (d pos / du), binormal (d pos / dv) and normal; need not be unit.
struct TangentFrame {
  glm::vec3 tangent{1.0f, 0.0f, 0.0f};
  glm::vec3 binormal{0.0f, 1.0f, 0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

// The mesh's frame in world space: tangent and binormal (directions along the surface) by
// mat3(world), the normal by transpose(inverse(mat3(world))), as normalmap.vs does.
TangentFrame worldFrame(const glm::mat4& world, const TangentFrame& local);
// A normal map texel's tangent-space normal: rgb * 2 - 1.
glm::vec3 tangentNormal(glm::vec3 rgb);
// normalize(mat3(T, B, N) * (2 rgb - 1)), with T, B, N the frame's vectors each normalised.
glm::vec3 normalMapNormal(const TangentFrame& frame, glm::vec3 rgb);

// ---- Sampling --------------------------------------------------------------------------

// The texel GL's NEAREST filter picks at uv (rows bottom-up, as the TGA loader gives them),
// with `wrap` applied to both coordinates; 0..1 per channel, alpha 1 for an RGB image.
glm::vec4 sampleNearest(const Image& image, glm::vec2 uv, Wrap wrap);

}  // namespace phong
