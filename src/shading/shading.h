// The lighting model of DESIGN.md in plain C++: the reference the GPU's pixels are checked against.
#pragma once

#include <span>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "scene/scene.h"

namespace phong {

struct Fragment {
  glm::vec3 position{0.0f};  // world
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // world, need not be unit
  glm::vec4 texel{1.0f};     // texture sample, 0..1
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

// The value written to an 8-bit framebuffer: clamp to [0, 1], times 255.
glm::vec4 toPixel(glm::vec4 colour);

}  // namespace phong
