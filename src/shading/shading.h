// docs/DESIGN.md's lighting model in plain C++: the reference the GPU's pixels are checked against.
#pragma once

#include <array>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "scene/scene.h"

namespace phong {

struct Fragment {
  glm::vec3 position{0.0f};            // world
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // world, need not be unit
  glm::vec4 texel{1.0f};               // texture sample, 0..1
};

struct Surroundings {
  glm::vec3 camera{0.0f};
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  float specularPower = 10.0f;
};

// rgb = (A * w + sum(D) * (1 - w)) * T.rgb + sum(S), alpha = T.a; unclamped.
glm::vec4 shade(const Fragment& f, const Surroundings& s, std::span<const LightState> lights);

// The course's terrain texel (shaders/terrain.fs): (r T1 + g T2 + b T3) / (r + g + b), with r, g, b
// the blend map's sample; opaque black where the blend map is black (r + g + b = 0).
glm::vec4 terrainTexel(glm::vec3 blend, glm::vec4 t1, glm::vec4 t2, glm::vec4 t3);

// Linear fog at `distance` from the camera: factor = clamp((distance - start) / range, 0, 1),
// rgb = mix(rgb, fog colour, factor); alpha is kept.
glm::vec4 fogged(glm::vec4 colour, const Fog& fog, float distance);

// ---- Cube textures and the sky's materials (docs/MATERIALS.md) ---------------------------------

// Where a direction samples a cube texture, by OpenGL's rule (the ES 3.0 spec's cube map table):
// `face` 0..5 is +X, -X, +Y, -Y, +Z, -Z (the axis of the largest component; on a tie X before
// Y before Z); `st` in [0, 1]^2, with t = 0 at the face image's first row as uploaded (the
// loader's first row, the bottom one of a TGA). `edge`: how far st is from the face's border,
// min(s, 1 - s, t, 1 - t); near 0 a GPU may pick the neighbouring face.
struct CubeCoord {
  int face = 0;
  glm::vec2 st{0.5f};
  float edge = 0.5f;
};
CubeCoord cubeCoord(glm::vec3 direction);
// The inverse: a direction (on the cube of half size 1) that samples `face` at `st`.
glm::vec3 cubeDirection(int face, glm::vec2 st);

// The colour a cube texture gives along a direction.
using Sky = std::function<glm::vec4(glm::vec3 direction)>;

// A cube texture whose faces are flat colours, in the order of CubeCoord::face.
struct FlatCube {
  std::array<glm::vec4, 6> faces{};
  glm::vec4 operator()(glm::vec3 direction) const {
    return faces[static_cast<size_t>(cubeCoord(direction).face)];
  }
};

// The mirror (shaders/mirror.fs): rgb = sky(reflect(-V, N)), alpha = 1; V = normalize(C - P).
glm::vec4 mirror(const Fragment& f, glm::vec3 camera, const Sky& sky);

// Car paint (shaders/paint.fs): ambient and diffuse as in shade, the specular term replaced by
// the sky's reflection: rgb = mix((A w + sum(D)(1 - w)) T.rgb, sky(reflect(-V, N)).rgb,
// reflectivity), alpha = T.a.
glm::vec4 paint(const Fragment& f, const Surroundings& s, std::span<const LightState> lights,
                const Sky& sky, float reflectivity);

// Schlick's approximation of the reflected share: F0 + (1 - F0)(1 - cosTheta)^5, with
// F0 = ((eta - 1) / (eta + 1))^2 and cosTheta = max(dot(N, V), 0).
float fresnel(float cosTheta, float eta);

// Glass and water (shaders/glass.fs): rgb = mix(sky(refract(-V, N, 1 / eta)), sky(reflect(-V, N)),
// F) with F = fresnel(max(dot(N, V), 0), eta); past the critical angle (refract gives 0, only
// for eta < 1) the reflection alone. alpha = 1. eta: the object's REFRACTION_INDEX.
glm::vec4 glass(const Fragment& f, glm::vec3 camera, const Sky& sky, float eta);

// The value written to an 8-bit framebuffer: clamp to [0, 1], times 255.
glm::vec4 toPixel(glm::vec4 colour);

}  // namespace phong
