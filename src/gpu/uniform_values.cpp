#include "gpu/uniform_values.h"

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <span>

#include "gpu/clustered_lights.h"
#include "gpu/gl.h"
#include "gpu/light_variants.h"
#include "gpu/renderer.h"

namespace phong {

namespace {

void pack(std::vector<float>& to, glm::vec3 v) { to.insert(to.end(), {v.x, v.y, v.z}); }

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

void setValue(const UniformSlot& u, float v) { setValues(u, std::span<const float>(&v, 1), 1); }
void setValue(const UniformSlot& u, glm::vec3 v) {
  setValues(u, std::span<const float>(&v.x, 3), 3);
}

void setMatrix(const UniformSlot& u, const glm::mat4& m) {
  if (u.type == GL_FLOAT_MAT4) glUniformMatrix4fv(u.location, 1, GL_FALSE, glm::value_ptr(m));
}

// A light field: the whole array, or the one light a struct array's member holds.
void setLightValues(const UniformSlot& u, const std::vector<float>& v, int components) {
  if (u.element < 0) return setValues(u, std::span<const float>(v), components);
  const auto from = static_cast<size_t>(u.element * components);
  const std::span<const float> all(v);
  setValues(u, from < v.size() ? all.subspan(from, static_cast<size_t>(components)) : all.first(0),
            components);
}

}  // namespace

void setUniform(const UniformSlot& u, const ObjectValues& v) {
  switch (u.role) {
    case UniformRole::WorldViewProjection:
      return setMatrix(u, v.wvp);
    case UniformRole::World:
      return setMatrix(u, v.world);
    case UniformRole::View:
      return setMatrix(u, v.view);
    case UniformRole::Projection:
      return setMatrix(u, v.projection);
    case UniformRole::ViewProjection:
      return setMatrix(u, v.viewProjection);
    case UniformRole::WorldView:
      return setMatrix(u, v.worldView);
    case UniformRole::NormalMatrix:
      if (u.type == GL_FLOAT_MAT3)
        glUniformMatrix3fv(u.location, 1, GL_FALSE, glm::value_ptr(v.normal));
      else
        setMatrix(u, glm::mat4(v.normal));
      return;
    case UniformRole::CameraPosition:
      return setValue(u, v.eye);
    case UniformRole::Time:
      return setValue(u, v.time);
    case UniformRole::Tiling:
      return setValue(u, v.tiling);
    case UniformRole::FogColor:
      return setValue(u, v.fog.color);
    case UniformRole::FogStart:
      return setValue(u, v.fog.start);
    case UniformRole::FogRange:
      return setValue(u, v.fog.range);
    case UniformRole::FogEnd:
      return setValue(u, v.fog.start + v.fog.range);
    case UniformRole::AmbientColor:
      return setValue(u, v.ambientColor);
    case UniformRole::AmbientWeight:
      return setValue(u, v.ambientWeight);
    case UniformRole::SpecularPower:
      return setValue(u, v.specularPower);
    case UniformRole::Reflectivity:
      return setValue(u, v.reflectivity);
    case UniformRole::RefractionIndex:
      return setValue(u, v.refractionIndex);
    case UniformRole::FireDmax:
      return setValue(u, v.fireDmax);
    case UniformRole::NumLights:
      return setValue(u, static_cast<float>(v.lightCount));
    case UniformRole::LightPosition:
      return setValue(u, v.lightPosition);
    case UniformRole::LightType:
      return setLightValues(u, v.type, 1);
    case UniformRole::LightPosDir:
      return setLightValues(u, v.posDir, 3);
    case UniformRole::LightColor:
      return setLightValues(u, v.color, 3);
    case UniformRole::LightSpecularColor:
      return setLightValues(u, v.specularColor, 3);
    case UniformRole::LightSpotDirection:
      return setLightValues(u, v.spotDirection, 3);
    case UniformRole::LightSpotCos:
      return setLightValues(u, v.spotCos, 2);
    case UniformRole::LightRange:
      return setLightValues(u, v.range, 1);
    case UniformRole::LightIsDirectional:
      return setLightValues(u, v.directional, 1);
    case UniformRole::ClusterView:
      return setMatrix(u, v.clusterView);
    case UniformRole::ClusterFrame:
      if (u.type == GL_FLOAT_VEC4) glUniform4fv(u.location, 1, glm::value_ptr(v.clusterFrame));
      return;
    case UniformRole::LightMaskRow:
      return setValue(u, static_cast<float>(v.maskRow));
    case UniformRole::ClusterLists:
    case UniformRole::LightMask:
    case UniformRole::Texture:
    case UniformRole::CubeTexture:
    case UniformRole::Unknown:
      return;  // samplers: their units are fixed at link time
  }
}

ObjectValues objectValues(const Object& o, const std::vector<int>& uniformLights, int maskRow,
                          const FrameValues& frame) {
  const View& view = frame.view;
  ObjectValues v;
  v.world = o.world();
  v.view = view.view;
  v.projection = view.projection;
  v.viewProjection = view.projection * view.view;
  v.wvp = v.viewProjection * v.world;
  v.worldView = view.view * v.world;
  v.normal = glm::inverseTranspose(glm::mat3(v.world));
  v.eye = view.eye;
  v.time = static_cast<float>(view.seconds);
  v.tiling = o.tiling;
  v.ambientColor = frame.ambientColor;
  v.ambientWeight = o.ambientWeight.value_or(frame.ambientWeight);
  v.specularPower = o.specularPower;
  v.reflectivity = o.reflectivity;
  v.refractionIndex = o.refractionIndex;
  v.fireDmax = o.fireDmax;
  // No fog: it starts far beyond anything drawn.
  v.fog = o.fog       ? *o.fog
          : frame.fog ? *frame.fog
                      : Fog{kClearColour, frame.farPlane * 1000.0f, 1.0f};
  if (frame.clustered) {
    v.clusterView = frame.clustered->view();
    v.clusterFrame = frame.clustered->frame();
    v.maskRow = maskRow;
  }
  const std::vector<Light>& lights = *frame.lights;
  for (int index : uniformLights) {
    const LightState l = lightAt(lights[static_cast<size_t>(index)], view.seconds);
    if (v.lightCount == 0)
      v.lightPosition =
          l.type == LightType::Directional ? lights[static_cast<size_t>(index)].posDir : l.position;
    v.type.push_back(lightTypeCode(l.type));
    pack(v.posDir, l.type == LightType::Directional ? l.direction : l.position);
    pack(v.color, l.color);
    pack(v.specularColor, l.specularColor);
    pack(v.spotDirection, l.spotDirection);
    v.spotCos.insert(v.spotCos.end(), {l.cosInner, l.cosOuter});
    v.range.push_back(l.range);
    v.directional.push_back(l.type == LightType::Directional ? 1.0f : 0.0f);
    ++v.lightCount;
  }
  return v;
}

}  // namespace phong
