// The values of a program's uniforms: computed per object from the pass's view and the scene's
// per-frame values, then set by meaning (UniformRole).
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

#include "gpu/pass.h"
#include "gpu/program.h"
#include "scene/scene.h"

namespace phong {

class ClusteredLights;

// What every object of a pass shares.
struct FrameValues {
  View view;
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  std::optional<Fog> fog;
  float farPlane = 500.0f;
  const std::vector<Light>* lights = nullptr;
  const ClusteredLights* clustered = nullptr;  // the clustered path's, when any object takes it
};

// Everything one object's uniforms take, computed before any is set.
struct ObjectValues {
  glm::mat4 wvp{1.0f}, world{1.0f}, view{1.0f}, projection{1.0f}, viewProjection{1.0f};
  glm::mat4 worldView{1.0f};
  glm::mat3 normal{1.0f};
  glm::vec3 eye{0.0f};
  float time = 0.0f, tiling = 1.0f;
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f, specularPower = 10.0f;
  float reflectivity = 0.0f, refractionIndex = 0.0f, fireDmax = 0.0f;  // the Object's
  Fog fog;
  glm::vec3 lightPosition{0.0f};  // the first light's
  int lightCount = 0;
  glm::mat4 clusterView{1.0f};  // the clustered path's
  glm::vec4 clusterFrame{1.0f};
  int maskRow = -1;
  // Per light, packed: 1, 3 or 2 floats each.
  std::vector<float> type, posDir, color, specularColor, spotDirection, spotCos, range, directional;
};

// `o`'s values in `frame`, lit by the scene lights `uniformLights` (indices into frame.lights);
// `maskRow`: its rows in the clusters' light mask (-1: it takes them all).
ObjectValues objectValues(const Object& o, const std::vector<int>& uniformLights, int maskRow,
                          const FrameValues& frame);

// Sets a non-sampler uniform from `v` by its meaning.
void setUniform(const UniformSlot& u, const ObjectValues& v);

}  // namespace phong
