// The values the uniform meanings take (scene/meanings), grouped by how often they change: once
// a frame, per pass (its view), per object, per light and per post effect pass. No GL here: gpu/uniform_values fills
// them and sets each uniform from the one value its meaning reads.
#pragma once

#include <cstddef>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

namespace phong {

// One light's uniforms at one moment.
struct LightUniforms {
  float type = 0.0f;  // 0 directional, 1 point, 2 spot
  glm::vec3 posDir{0.0f};
  glm::vec3 color{0.0f}, specularColor{0.0f}, spotDirection{0.0f};
  glm::vec2 spotCos{0.0f};
  float range = 0.0f, directional = 0.0f;
  glm::vec3 position{0.0f};  // LIGHT_POSITION where it is an object's first light
};

struct FrameUniforms {
  float time = 0.0f;
  glm::vec3 ambientColor{0.0f};
  std::vector<LightUniforms> lights;  // the scene's, in its order (zero where no object's take it)
};

struct PassUniforms {
  glm::mat4 view{1.0f}, projection{1.0f}, viewProjection{1.0f};
  glm::vec3 eye{0.0f};
  glm::mat4 clusterView{1.0f};  // the clustered path's
  glm::vec4 clusterFrame{1.0f};
};

struct ObjectUniforms {
  glm::mat4 world{1.0f}, wvp{1.0f}, worldView{1.0f};
  glm::mat3 normal{1.0f};
  float tiling = 1.0f, ambientWeight = 0.0f, specularPower = 10.0f;
  float reflectivity = 0.0f, refractionIndex = 0.0f, fireDmax = 0.0f;
  glm::vec3 fogColor{0.0f};
  float fogStart = 0.0f, fogRange = 0.0f, fogEnd = 0.0f;
  std::span<const int> lights;  // the lights its uniforms hold, in FrameUniforms::lights
  float lightCount = 0.0f;      // lights.size()
  float maskRow = -1.0f;
  // Per map of the lights whose shadows it takes (shaders/shadows.fs.glsl): 16 and 4 floats.
  std::vector<float> shadowMatrices, shadowInfo;
  glm::mat4 lightSpace{1.0f};  // LIGHT_SPACE_MATRIX
};

// One post effect pass's: its target's size, its OtherData, what depth of field reads from them.
struct EffectUniforms {
  glm::vec4 step{0.0f};
  std::vector<float> data;  // OtherData as written
  float nearPlane = 0.1f, farPlane = 500.0f, fade = 1.0f, clarity = 0.0f;
  glm::vec4 resolution{1.0f};
  float cell = 0.0f;  // PassDraw::AddGrid's, in pixels
};

struct UniformValues {
  const FrameUniforms& frame;
  const PassUniforms& pass;
  const ObjectUniforms& object;
  const EffectUniforms& effect;
};

// A value as the uniform setter takes it: `components` floats (a mat3 or mat4 column by column).
struct UniformValue {
  enum class Kind { Floats, Mat3, Mat4 } kind = Kind::Floats;
  const float* data = nullptr;
  int components = 0;
  int elementSize = 0;  // an array's: floats per element; 0: one element of `components`
};

}  // namespace phong
