#include "scene/meanings.h"

#include <algorithm>
#include <cassert>
#include <string_view>

#include "scene/uniforms.h"

namespace phong {

namespace {

using Kind = UniformValue::Kind;
using V = const UniformValues&;
using L = const LightUniforms&;

UniformValue of(const float& f) { return {Kind::Floats, &f, 1}; }
UniformValue of(const glm::vec2& v) { return {Kind::Floats, &v.x, 2}; }
UniformValue of(const glm::vec3& v) { return {Kind::Floats, &v.x, 3}; }
UniformValue of(const glm::vec4& v) { return {Kind::Floats, &v.x, 4}; }
UniformValue of(const glm::mat3& m) { return {Kind::Mat3, &m[0].x, 9}; }
UniformValue of(const glm::mat4& m) { return {Kind::Mat4, &m[0].x, 16}; }

// An array of vec4s.
UniformValue vec4s(const std::vector<float>& v) {
  return {Kind::Floats, v.data(), static_cast<int>(v.size()), 4};
}

const glm::vec3 kNoLight{0.0f};
const glm::vec3& firstLightPosition(V v) {
  if (v.object.lights.empty()) return kNoLight;
  return v.frame.lights[static_cast<size_t>(v.object.lights.front())].position;
}

using S = Shape;
using C = Scope;
using R = UniformRole;

// clang-format off
const Meaning kMeanings[] = {
  {R::WorldViewProjection, "WORLD_VIEW_PROJECTION", S::Mat4, C::Object,
   {"u_WVP", "u_MVP", "MVP", "u_mvp", "u_wvp"}, false, [](V v) { return of(v.object.wvp); }},
  {R::World, "WORLD", S::Mat4, C::Object, {"u_W", "u_modelMatrix", "u_model", "u_world"}, false,
   [](V v) { return of(v.object.world); }},
  {R::View, "VIEW", S::Mat4, C::Pass, {"u_V", "u_view"}, false,
   [](V v) { return of(v.pass.view); }},
  {R::Projection, "PROJECTION", S::Mat4, C::Pass, {"u_P", "u_projection"}, false,
   [](V v) { return of(v.pass.projection); }},
  {R::ViewProjection, "VIEW_PROJECTION", S::Mat4, C::Pass, {"u_VP", "u_viewProjection"}, false,
   [](V v) { return of(v.pass.viewProjection); }},
  {R::WorldView, "WORLD_VIEW", S::Mat4, C::Object, {}, false,
   [](V v) { return of(v.object.worldView); }},
  {R::NormalMatrix, "NORMAL_MATRIX", S::Mat3, C::Object, {"u_normalMatrix"}, false,
   [](V v) { return of(v.object.normal); }},
  {R::CameraPosition, "CAMERA_POSITION", S::Vector, C::Pass,
   {"u_posCamW", "u_camPos", "u_camPosition", "u_cameraPosition", "viewPos", "camPos"}, false,
   [](V v) { return of(v.pass.eye); }},
  {R::Time, "TIME", S::Scalar, C::Frame, {"u_time"}, false, [](V v) { return of(v.frame.time); }},
  {R::Tiling, "TILING", S::Scalar, C::Object, {"u_tilingFactor", "u_tiling"}, false,
   [](V v) { return of(v.object.tiling); }},
  {R::Texture, "TEXTURE", S::Sampler2D, C::Object, {}},
  {R::CubeTexture, "CUBE_TEXTURE", S::SamplerCube, C::Object, {"u_cubeTexture"}},
  {R::FogColor, "FOG_COLOR", S::Vector, C::Object, {"u_fogColor", "fogColor"}, false,
   [](V v) { return of(v.object.fogColor); }},
  {R::FogStart, "FOG_START", S::Scalar, C::Object, {"u_fogStart"}, false,
   [](V v) { return of(v.object.fogStart); }},
  {R::FogRange, "FOG_RANGE", S::Scalar, C::Object, {"u_fogRange", "u_fogLength"}, false,
   [](V v) { return of(v.object.fogRange); }},
  {R::FogEnd, "FOG_END", S::Scalar, C::Object, {}, false, [](V v) { return of(v.object.fogEnd); }},
  {R::AmbientColor, "AMBIENT_COLOR", S::Vector, C::Frame, {"u_ambient_color", "u_ambientColor"},
   false, [](V v) { return of(v.frame.ambientColor); }},
  {R::AmbientWeight, "AMBIENT_WEIGHT", S::Scalar, C::Object,
   {"u_ambient_weight", "u_ambientWeight"}, false, [](V v) { return of(v.object.ambientWeight); }},
  {R::SpecularPower, "SPECULAR_POWER", S::Scalar, C::Object,
   {"u_specular_power", "u_specularPower"}, false, [](V v) { return of(v.object.specularPower); }},
  {R::Reflectivity, "REFLECTIVITY", S::Scalar, C::Object, {"u_reflectivity"}, false,
   [](V v) { return of(v.object.reflectivity); }},
  {R::RefractionIndex, "REFRACTION_INDEX", S::Scalar, C::Object, {"u_refractionIndex"}, false,
   [](V v) { return of(v.object.refractionIndex); }},
  {R::FireDmax, "FIRE_DMAX", S::Scalar, C::Object, {"u_dMax", "u_fireDmax"}, false,
   [](V v) { return of(v.object.fireDmax); }},
  {R::NumLights, "LIGHT_COUNT", S::Scalar, C::Object, {"u_numLights"}, false,
   [](V v) { return of(v.object.lightCount); }},
  {R::LightPosition, "LIGHT_POSITION", S::Vector, C::Object, {"u_lightPosition"}, false,
   [](V v) { return of(firstLightPosition(v)); }},
  {R::LightType, "LIGHT_TYPE", S::Scalar, C::Light, {"u_light_type"}, false, nullptr,
   [](L l) { return of(l.type); }},
  {R::LightPosDir, "LIGHT_POS_DIR", S::Vector, C::Light, {"u_pos_dir"}, false, nullptr,
   [](L l) { return of(l.posDir); }},
  {R::LightColor, "LIGHT_COLOR", S::Vector, C::Light, {"u_color"}, false, nullptr,
   [](L l) { return of(l.color); }},
  {R::LightSpecularColor, "LIGHT_SPECULAR_COLOR", S::Vector, C::Light, {"u_specular_color"},
   false, nullptr, [](L l) { return of(l.specularColor); }},
  {R::LightSpotDirection, "LIGHT_SPOT_DIRECTION", S::Vector, C::Light, {"u_spot_dir"}, false,
   nullptr, [](L l) { return of(l.spotDirection); }},
  {R::LightSpotCos, "LIGHT_SPOT_COS", S::Vector, C::Light, {"u_spot_cos"}, false, nullptr,
   [](L l) { return of(l.spotCos); }},
  {R::LightRange, "LIGHT_RANGE", S::Scalar, C::Light, {"u_range"}, false, nullptr,
   [](L l) { return of(l.range); }},
  {R::LightIsDirectional, "LIGHT_IS_DIRECTIONAL", S::Scalar, C::Light, {}, false, nullptr,
   [](L l) { return of(l.directional); }},
  {R::ClusterLists, "CLUSTER_LISTS", S::USampler2D, C::Pass, {"u_clusterLists"}, true},
  {R::LightMask, "LIGHT_MASK", S::USampler2D, C::Frame, {"u_lightMask"}, true},
  {R::ClusterView, "CLUSTER_VIEW", S::Mat4, C::Pass, {"u_clusterView"}, true,
   [](V v) { return of(v.pass.clusterView); }},
  {R::ClusterFrame, "CLUSTER_FRAME", S::Vector, C::Pass, {"u_clusterFrame"}, true,
   [](V v) { return of(v.pass.clusterFrame); }},
  {R::LightMaskRow, "LIGHT_MASK_ROW", S::Scalar, C::Object, {"u_lightMaskRow"}, true,
   [](V v) { return of(v.object.maskRow); }},
  {R::ShadowMaps, "SHADOW_MAPS", S::ShadowArray, C::Frame, {"u_shadowMaps"}, true},
  {R::ShadowMatrices, "SHADOW_MATRICES", S::Vector, C::Object, {"u_shadowMatrix"}, true,
   [](V v) { return vec4s(v.object.shadowMatrices); }},
  {R::ShadowInfo, "SHADOW_INFO", S::Vector, C::Object, {"u_shadowInfo"}, true,
   [](V v) { return vec4s(v.object.shadowInfo); }},
  {R::LightSpaceMatrix, "LIGHT_SPACE_MATRIX", S::Mat4, C::Object,
   {"u_LightSpaceMatrix", "u_lightSpaceMatrix", "lightSpaceMatrix", "u_lightVP", "u_lightSpace"},
   false, [](V v) { return of(v.object.lightSpace); }},
  {R::ShadowMap, "SHADOW_MAP", S::Sampler2D, C::Object,
   {"u_ShadowMap", "u_shadowMap", "shadowMap", "u_shadow_map", "u_shadowTexture"}, false},
  {R::EffectInput, "INPUT", S::Sampler2D, C::Effect, {}},
  {R::EffectColor, "INPUT_COLOR", S::Sampler2D, C::Effect, {}},
  {R::EffectDepth, "INPUT_DEPTH", S::Sampler2D, C::Effect, {}},
  {R::EffectBlur, "INPUT_BLUR", S::Sampler2D, C::Effect, {}},
  {R::EffectStep, "EFFECT_STEP", S::Vector, C::Effect, {"u_step"}, false,
   [](V v) { return of(v.effect.step); }},
  {R::EffectData, "EFFECT_DATA", S::Scalar, C::Effect, {"u_limit", "u_mix", "u_threshold"}, false,
   [](V v) { return UniformValue{Kind::Floats, v.effect.data.data(),
                                 static_cast<int>(v.effect.data.size())}; }},
  {R::EffectNear, "EFFECT_NEAR", S::Scalar, C::Effect, {"u_near"}, false,
   [](V v) { return of(v.effect.nearPlane); }},
  {R::EffectFar, "EFFECT_FAR", S::Scalar, C::Effect, {"u_far"}, false,
   [](V v) { return of(v.effect.farPlane); }},
  {R::EffectFade, "EFFECT_FADE", S::Scalar, C::Effect, {"u_fade"}, false,
   [](V v) { return of(v.effect.fade); }},
  {R::EffectClarity, "EFFECT_CLARITY", S::Scalar, C::Effect, {"u_clarity"}, false,
   [](V v) { return of(v.effect.clarity); }},
  {R::EffectResolution, "EFFECT_RESOLUTION", S::Vector, C::Effect,
   {"u_resolution", "u_screenSize"}, false,
   [](V v) { return of(v.effect.resolution); }},
  {R::EffectCell, "EFFECT_CELL", S::Scalar, C::Effect, {"u_cell"}, true,
   [](V v) { return of(v.effect.cell); }},
};
// clang-format on

constexpr size_t kMeaningCount = static_cast<size_t>(UniformRole::Unknown);
static_assert(std::size(kMeanings) == kMeaningCount, "one row per UniformRole");

}  // namespace

std::span<const Meaning> meanings() { return kMeanings; }

const Meaning& meaningOf(UniformRole role) {
  assert(role != UniformRole::Unknown && kMeanings[static_cast<size_t>(role)].role == role);
  return kMeanings[static_cast<size_t>(role)];
}

const Meaning* meaningByAlias(std::string_view name) {
  for (const Meaning& m : kMeanings)
    if (std::find(m.aliases.begin(), m.aliases.end(), name) != m.aliases.end()) return &m;
  return nullptr;
}

bool isSamplerShape(Shape shape) {
  return shape == Shape::Sampler2D || shape == Shape::SamplerCube || shape == Shape::USampler2D ||
         shape == Shape::ShadowArray;
}

bool takesIndex(UniformRole role) {
  return role == UniformRole::Texture || role == UniformRole::CubeTexture ||
         role == UniformRole::EffectInput || role == UniformRole::EffectData;
}

bool takesArray(UniformRole role) {
  return role == UniformRole::EffectData || role == UniformRole::ShadowMatrices ||
         role == UniformRole::ShadowInfo;
}

}  // namespace phong
