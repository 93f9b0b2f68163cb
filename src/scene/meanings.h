// The uniform meanings: per meaning, its RM.txt name, the GLSL types it takes, how often its
// value changes, the exact names that always mean it, and where its value is (no GL here).
// shader_binding decides meanings from these; gpu/uniform_values sets any of them from these.
#pragma once

#include <initializer_list>
#include <span>
#include <string_view>

namespace phong {

// What the engine puts in a uniform; kMeanings in meanings.cpp says the rest, in this order.
enum class UniformRole {
  WorldViewProjection,
  World,
  View,
  Projection,
  ViewProjection,
  WorldView,
  NormalMatrix,  // transpose(inverse(mat3(W)))
  CameraPosition,
  Time,
  Tiling,
  Texture,      // the object's texture `index`
  CubeTexture,  // the object's cube `index` (its first, or the scene's first)
  FogColor,
  FogStart,
  FogRange,
  FogEnd,  // start + range
  AmbientColor,
  AmbientWeight,
  SpecularPower,
  Reflectivity,     // the object's REFLECTIVITY (default 0.5)
  RefractionIndex,  // its REFRACTION_INDEX (default 1.33)
  FireDmax,         // its FIRE_DMAX (default 0.1)
  NumLights,
  LightPosition,  // the first light's position (directional: its POS/DIR)
  // Per light (an array, one member of a struct array, or a single value for the first light):
  LightType,    // 0 directional, 1 point, 2 spot
  LightPosDir,  // directional: unit direction of travel; else the position
  LightColor,
  LightSpecularColor,
  LightSpotDirection,
  LightSpotCos,        // cos(inner), cos(outer)
  LightRange,          // 0 is infinite
  LightIsDirectional,  // 1 for a directional light, else 0
  // The clustered path's own inputs (lighting.fs.glsl):
  ClusterLists,  // per cluster its lights' values
  LightMask,     // per object which of them it lists
  ClusterView,   // the view matrix the clusters are cut with
  ClusterFrame,  // 1/tan(half fov x), 1/tan(half fov y), first depth, slices/ln(range)
  LightMaskRow,  // the object's first row in u_lightMask
  // The shadows of the engine's lit shaders (shadows.fs.glsl), per map of the object's lights:
  ShadowMaps,      // the depth texture array
  ShadowMatrices,  // world to the map, four columns each
  ShadowInfo,      // layer, normal offset, filter step, cascades
  // A course shader's shadow, of the object's first shadowed directional or spot light:
  LightSpaceMatrix,  // world to the clip space of its map (projection times view)
  ShadowMap,         // its map's depths: a 2D depth texture, no comparison
  // An effect pass's (post effects' shaders only):
  EffectInput,       // INPUT k: the pass's input k
  EffectColor,       // its first colour input (the picture)
  EffectDepth,       // its first depth input
  EffectBlur,        // its last colour input (a blurred picture, beside the picture)
  EffectStep,        // OtherData[0] * (1/w, 1/h, sqrt(2)/2/w, sqrt(2)/2/h)
  EffectData,        // OtherData[k]
  EffectNear,        // depth of field: the depth texture's near plane
  EffectFar,         // and far plane
  EffectFade,        // the distance over which sharp turns to blurred
  EffectClarity,     // the distance in focus
  EffectResolution,  // the target's (w, h, 1/w, 1/h)
  EffectCell,        // PassDraw::AddGrid's cell, in target pixels
  Unknown,       // left unset (a sampler reads a blank texture)
};

// Which GLSL types a meaning takes.
enum class Shape { Mat4, Mat3, Vector, Scalar, Sampler2D, SamplerCube, USampler2D, ShadowArray };

// How often a meaning's value changes: once a frame, per pass (its view), per object drawn, or
// per light (an array, a struct array's member, or a single value for the first light), or per
// post effect pass (its inputs, size and OtherData).
enum class Scope { Frame, Pass, Object, Light, Effect };

// What the meanings take (scene/uniforms.h).
struct UniformValues;
struct LightUniforms;
struct UniformValue;

// ---- Meanings ------------------------------------------------------------------------------

struct Meaning {
  UniformRole role;
  const char* name;  // as RM.txt writes it, and messages; TEXTURE and CUBE_TEXTURE take a k
  Shape shape;
  Scope scope;
  std::initializer_list<const char*> aliases;  // exact names that mean it
  bool engineOnly = false;  // the engine's own input: bound by its exact name only, not in RM.txt
  // Its value: for light scope, one light's (value is null); samplers have neither, their
  // textures are bound by the renderer.
  UniformValue (*value)(const UniformValues&) = nullptr;
  UniformValue (*lightValue)(const LightUniforms&) = nullptr;
};

// Every meaning, in UniformRole's order (Unknown has none).
std::span<const Meaning> meanings();
const Meaning& meaningOf(UniformRole role);  // role must not be Unknown
// The meaning `name` is an exact alias of, or nullptr.
const Meaning* meaningByAlias(std::string_view name);
bool isSamplerShape(Shape shape);
// TEXTURE k, CUBE_TEXTURE k: the object's k-th texture or cube; INPUT k, EFFECT_DATA k: the
// pass's k-th input or number.
bool takesIndex(UniformRole role);
// EFFECT_DATA and the shadows' per map values: an array of its values, not one.
bool takesArray(UniformRole role);

}  // namespace phong
