#include "gpu/uniform_values.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gpu/clustered_lights.h"
#include "gpu/gl.h"
#include "gpu/light_variants.h"
#include "gpu/renderer.h"
#include "gpu/shadow_maps.h"

namespace phong {

namespace {

// Sets a float/int/vector uniform (or array) from values of `components` floats each, adapting
// to how the shader declared it: a vec4 gets w = 1, an int is rounded. An array's elements past
// the data are zero (no light), so nothing is left over from the object drawn before.
void setValues(const UniformSlot& u, std::span<const float> data, int components) {
  const auto given = static_cast<int>(data.size() / static_cast<size_t>(components));
  const int count = u.size;
  auto at = [&](int i, int c) {
    if (i >= given) return 0.0f;
    return c < components ? data[static_cast<size_t>(i * components + c)] : (c == 3 ? 1.0f : 0.0f);
  };
  switch (u.type) {
    case GL_BOOL:
    case GL_INT: {
      std::vector<GLint> v;
      for (int i = 0; i < count; ++i)
        v.push_back(static_cast<GLint>(at(i, 0) + (at(i, 0) < 0 ? -0.5f : 0.5f)));
      glUniform1iv(u.location, count, v.data());
      return;
    }
    case GL_FLOAT:
    case GL_FLOAT_VEC2:
    case GL_FLOAT_VEC3:
    case GL_FLOAT_VEC4: {
      const int n = u.type == GL_FLOAT        ? 1
                    : u.type == GL_FLOAT_VEC2 ? 2
                    : u.type == GL_FLOAT_VEC3 ? 3
                                              : 4;
      std::vector<float> v;
      for (int i = 0; i < count; ++i)
        for (int c = 0; c < n; ++c) v.push_back(at(i, c));
      if (n == 1)
        glUniform1fv(u.location, count, v.data());
      else if (n == 2)
        glUniform2fv(u.location, count, v.data());
      else if (n == 3)
        glUniform3fv(u.location, count, v.data());
      else
        glUniform4fv(u.location, count, v.data());
      return;
    }
    default:
      return;  // ShaderProgram::build only keeps types that fit
  }
}

// A light field: the object's lights' values as an array, or the one light a struct array's
// member holds.
void setLightField(const UniformSlot& u, const Meaning& m, std::span<const LightUniforms> all,
                   std::span<const int> lights) {
  const int components = m.lightValue(LightUniforms{}).components;
  auto valueOf = [&](size_t k) { return m.lightValue(all[static_cast<size_t>(lights[k])]); };
  if (u.element >= 0) {
    if (static_cast<size_t>(u.element) >= lights.size()) return setValues(u, {}, components);
    const UniformValue v = valueOf(static_cast<size_t>(u.element));
    return setValues(u, {v.data, static_cast<size_t>(v.components)}, components);
  }
  std::vector<float> packed;
  const size_t count = std::min(lights.size(), static_cast<size_t>(std::max(u.size, 0)));
  packed.reserve(count * static_cast<size_t>(components));
  for (size_t k = 0; k < count; ++k) {
    const UniformValue v = valueOf(k);
    packed.insert(packed.end(), v.data, v.data + v.components);
  }
  setValues(u, packed, components);
}

LightUniforms lightUniforms(const Light& light, double seconds) {
  const LightState l = lightAt(light, seconds);
  const bool directional = l.type == LightType::Directional;
  LightUniforms v;
  v.type = lightTypeCode(l.type);
  v.posDir = directional ? l.direction : l.position;
  v.color = l.color;
  v.specularColor = l.specularColor;
  v.spotDirection = l.spotDirection;
  v.spotCos = {l.cosInner, l.cosOuter};
  v.range = l.range;
  v.directional = directional ? 1.0f : 0.0f;
  v.position = directional ? light.posDir : l.position;
  return v;
}

}  // namespace

FrameValues frameValues(const View& view, const std::vector<Light>& lights,
                        std::span<const int> uniformLights, glm::vec3 ambientColor,
                        float ambientWeight, const std::optional<Fog>& fog, float farPlane,
                        const ClusteredLights* clustered) {
  FrameValues v;
  v.frame.time = static_cast<float>(view.seconds);
  v.frame.ambientColor = ambientColor;
  v.frame.lights.resize(lights.size());
  std::vector<bool> done(lights.size(), false);
  for (int index : uniformLights) {
    const auto k = static_cast<size_t>(index);
    if (done[k]) continue;
    v.frame.lights[k] = lightUniforms(lights[k], view.seconds);
    done[k] = true;
  }
  v.pass.view = view.view;
  v.pass.projection = view.projection;
  v.pass.viewProjection = view.projection * view.view;
  v.pass.eye = view.eye;
  if (clustered) {
    v.pass.clusterView = clustered->view();
    v.pass.clusterFrame = clustered->frame();
  }
  v.clustered = clustered != nullptr;
  v.ambientWeight = ambientWeight;
  v.fog = fog ? *fog : Fog{kClearColour, farPlane * 1000.0f, 1.0f};
  return v;
}

ObjectUniforms objectValues(const Object& o, const std::vector<int>& uniformLights, int maskRow,
                            const FrameValues& frame, std::span<const int> shadowedLights) {
  ObjectUniforms v;
  v.world = o.world();
  v.wvp = frame.pass.viewProjection * v.world;
  v.worldView = frame.pass.view * v.world;
  v.normal = glm::inverseTranspose(glm::mat3(v.world));
  v.tiling = o.tiling;
  v.ambientWeight = o.ambientWeight.value_or(frame.ambientWeight);
  v.specularPower = o.specularPower;
  v.reflectivity = o.reflectivity;
  v.refractionIndex = o.refractionIndex;
  v.fireDmax = o.fireDmax;
  const Fog& fog = o.fog ? *o.fog : frame.fog;
  v.fogColor = fog.color;
  v.fogStart = fog.start;
  v.fogRange = fog.range;
  v.fogEnd = fog.start + fog.range;
  v.lights = uniformLights;
  v.lightCount = static_cast<float>(uniformLights.size());
  if (frame.clustered) v.maskRow = static_cast<float>(maskRow);
  if (frame.shadows && !shadowedLights.empty())
    if (const glm::mat4* m = frame.shadows->courseMatrix(shadowedLights.front())) v.lightSpace = *m;
  if (frame.shadows)
    for (int l : shadowedLights) {
      const ShadowLayout::Range maps = frame.shadows->mapsOf(l);
      for (int m = maps.first; m < maps.first + maps.count; ++m) {
        const auto matrix = frame.shadows->matrix(m), info = frame.shadows->info(m);
        v.shadowMatrices.insert(v.shadowMatrices.end(), matrix.begin(), matrix.end());
        v.shadowInfo.insert(v.shadowInfo.end(), info.begin(), info.end());
      }
    }
  return v;
}

void setUniform(const UniformSlot& u, const FrameValues& frame, const ObjectUniforms& object) {
  if (u.role == UniformRole::Unknown) return;
  const Meaning& m = meaningOf(u.role);
  if (m.lightValue) return setLightField(u, m, frame.frame.lights, object.lights);
  static const EffectUniforms kNoEffect;
  setUniform(u, {frame.frame, frame.pass, object, kNoEffect});
}

void setUniform(const UniformSlot& u, const UniformValues& values) {
  if (u.role == UniformRole::Unknown) return;
  const Meaning& m = meaningOf(u.role);
  if (!m.value) return;  // a sampler: its unit is fixed at link time, its texture bound apart
  UniformValue v = m.value(values);
  if (takesIndex(u.role)) {  // one number of several, from the slot's index on
    const int skip = std::clamp(u.index, 0, v.components);
    v.data += skip;
    v.components -= skip;
    return setValues(u, {v.data, static_cast<size_t>(v.components)}, 1);
  }
  switch (v.kind) {
    case UniformValue::Kind::Mat4:
      if (u.type == GL_FLOAT_MAT4) glUniformMatrix4fv(u.location, 1, GL_FALSE, v.data);
      return;
    case UniformValue::Kind::Mat3:
      if (u.type == GL_FLOAT_MAT3) {
        glUniformMatrix3fv(u.location, 1, GL_FALSE, v.data);
      } else if (u.type == GL_FLOAT_MAT4) {
        const glm::mat4 m4(glm::make_mat3(v.data));
        glUniformMatrix4fv(u.location, 1, GL_FALSE, glm::value_ptr(m4));
      }
      return;
    case UniformValue::Kind::Floats:
      return setValues(u, {v.data, static_cast<size_t>(v.components)},
                       v.elementSize > 0 ? v.elementSize : v.components);
  }
}

}  // namespace phong
