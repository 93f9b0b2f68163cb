// A linked shader program and what the engine knows of its interface: every active uniform and
// attribute, mapped by name (with the aliases of DESIGN.md "Shader interface") to what it feeds.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "gpu/gl.h"
#include "scene/scene.h"

namespace phong {

// What the engine puts in a uniform.
enum class UniformRole {
  WorldViewProjection,  // u_WVP, u_MVP, MVP, u_mvp, u_wvp
  World,                // u_W, u_modelMatrix, u_model, u_world
  View,                 // u_V, u_view
  Projection,           // u_P, u_projection
  ViewProjection,       // u_VP, u_viewProjection
  NormalMatrix,         // u_normalMatrix: transpose(inverse(mat3(W)))
  CameraPosition,       // u_posCamW, u_camPos, u_camPosition, u_cameraPosition, viewPos, camPos
  Time,                 // u_time, seconds
  Tiling,               // u_tilingFactor, u_tiling
  // u_texture0..N, u_texture, u_s_texture(0..N) (index: the object's texture); also, with a
  // warning, any other sampler2D whose name ends in a number k (text1: texture 1)
  Texture,
  // u_cubeTexture; with a warning, a samplerCube of any other name (u_samplerCubeMap,
  // uTextureCube0, u_texture): index from a trailing number, the first cube when it has fewer,
  // the scene's first when the object names none
  CubeTexture,
  FogColor,            // u_fogColor, fogColor
  FogStart,            // u_fogStart
  FogRange,            // u_fogRange, u_fogLength
  AmbientColor,        // u_ambient_color, u_ambientColor
  AmbientWeight,       // u_ambient_weight, u_ambientWeight
  SpecularPower,       // u_specular_power, u_specularPower
  Reflectivity,        // u_reflectivity: the object's REFLECTIVITY (default 0.5)
  RefractionIndex,     // u_refractionIndex: its REFRACTION_INDEX (default 1.33)
  FireDmax,            // u_dMax, u_fireDmax: its FIRE_DMAX (default 0.1)
  NumLights,           // u_numLights
  LightPosition,       // u_lightPosition: the first light's position (directional: its POS/DIR)
  LightType,           // u_light_type[]: 0 directional, 1 point, 2 spot
  LightPosDir,         // u_pos_dir[]: directional: unit direction of travel; else the position
  LightColor,          // u_color[]
  LightSpecularColor,  // u_specular_color[]
  LightSpotDirection,  // u_spot_dir[]
  LightSpotCos,        // u_spot_cos[]: cos(inner), cos(outer)
  LightRange,          // u_range[]: 0 is infinite
  Unknown,             // a sampler the engine does not know: it gets a blank texture
};

struct UniformSlot {
  UniformRole role = UniformRole::Unknown;
  std::string name;  // as GL reports it, without a trailing "[0]"
  GLint location = -1;
  GLenum type = 0;  // GL_FLOAT_VEC3, GL_SAMPLER_2D...
  GLint size = 1;   // array length
  int index = 0;    // Texture: which of the object's textures
  int unit = -1;    // samplers: the texture unit it reads
};

enum class AttributeRole { Position, Uv, Normal, Binormal, Tangent };
inline constexpr size_t kAttributeRoles = 5;

// The GLSL ES 1.00 course shaders' light arrays: an object lit by one takes at most this many.
inline constexpr int kGlsl100MaxLights = 10;

class ShaderProgram {
 public:
  // Compiles and links `shader`'s sources. Compiler messages are mapped to the shader files
  // ("phong.fs:12:5: error: ..."); uniforms and attributes the engine does not know are warnings.
  static std::optional<ShaderProgram> build(const Shader& shader, Diagnostics& out);

  GLuint id() const { return program_.get(); }
  const std::string& name() const { return name_; }  // "phong.vs + phong.fs"
  std::span<const UniformSlot> uniforms() const { return uniforms_; }
  // The attribute's location, or -1 when the program has none.
  GLint attribute(AttributeRole role) const { return attributes_[static_cast<size_t>(role)]; }
  // The most lights one object drawn with this program can take.
  int maxLights() const { return maxLights_; }
  bool glsl100() const { return glsl100_; }
  // Texture units in use: 0..unitCount()-1.
  int unitCount() const { return unitCount_; }

 private:
  gl::Program program_;
  std::string name_;
  std::vector<UniformSlot> uniforms_;
  std::array<GLint, kAttributeRoles> attributes_{-1, -1, -1, -1, -1};
  int maxLights_ = std::numeric_limits<int>::max();
  bool glsl100_ = false;
  int unitCount_ = 0;
};

// Maps one GL info log to diagnostics against `file` (whose text, its includes expanded as
// `map` records, is `source`). Understands Mesa's "0:12(5): error: ...", and "ERROR: 0:12: ..."
// and "0(12) : error C0000: ..." of others; a line of none of these forms is reported against
// the file as a whole. Exposed for tests.
void reportInfoLog(std::string_view log, const std::string& file, std::string_view source,
                   bool failed, Diagnostics& out, const SourceMap& map = {});

// True when the source has no "#version 300 es" (or later) directive: GLSL ES 1.00.
bool isGlsl100(std::string_view source);

// The marker line of the engine's phong.fs: a fragment shader with a line holding only
// "// phong:specialise-lights" is compiled once per light signature of its objects, with
// PHONG_LIGHTS defined (see shaders/phong.fs and Renderer::create).
inline constexpr std::string_view kSpecialiseLightsMarker = "// phong:specialise-lights";
bool specialisesLights(std::string_view fragmentSource);

// `source` with `lines` (each ending in '\n') inserted after its #version directive, or at the
// top when it has none.
std::string insertAfterVersion(std::string_view source, std::string_view lines);

}  // namespace phong
