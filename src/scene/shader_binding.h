// What a shader's uniforms and attributes mean, decided from their names and GLSL types (no GL
// here): an exact engine name, the words of any other name, the declaration order of samplers
// that name nothing, or an explicit `UNIFORM name MEANING` line of the RM.txt shader record.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace phong {

// What the engine puts in a uniform.
enum class UniformRole {
  WorldViewProjection,  // u_WVP, u_mvpMatrix, u_modelViewProjection
  World,                // u_W, u_Model, u_maWorld
  View,                 // u_View, m_lookAt
  Projection,           // u_Projection, u_proj
  ViewProjection,       // u_VP, u_viewProj
  WorldView,            // u_maViewModel, u_modelView
  NormalMatrix,         // u_normalMatrix: transpose(inverse(mat3(W)))
  CameraPosition,       // u_posCamW, u_cameraPos, viewPos, u_eye
  Time,                 // u_time, seconds
  Tiling,               // u_tilingFactor, u_tiling
  Texture,              // sampler2D: the object's texture `index`
  CubeTexture,          // samplerCube: the object's cube `index` (its first, or the scene's first)
  FogColor,             // u_fogColor, fogColor
  FogStart,             // u_fogStart
  FogRange,             // u_fogRange, u_fogLength
  FogEnd,               // u_fogEnd: start + range
  AmbientColor,         // u_ambient_color, u_ambientColor, light_ambient
  AmbientWeight,        // u_ambient_weight, u_ambientWeight
  SpecularPower,        // u_specular_power, material_shininess
  Reflectivity,         // u_reflectivity: the object's REFLECTIVITY (default 0.5)
  RefractionIndex,      // u_refractionIndex: its REFRACTION_INDEX (default 1.33)
  FireDmax,             // u_dMax, u_fireDmax: its FIRE_DMAX (default 0.1)
  NumLights,            // u_numLights
  LightPosition,        // u_lightPosition: the first light's position (directional: its POS/DIR)
  // Per light (an array, one member of a struct array, or a single value for the first light):
  LightType,           // u_light_type[]: 0 directional, 1 point, 2 spot
  LightPosDir,         // u_pos_dir[]: directional: unit direction of travel; else the position
  LightColor,          // u_color[], u_light[i].color, light_diffuse
  LightSpecularColor,  // u_specular_color[], light_specular
  LightSpotDirection,  // u_spot_dir[]
  LightSpotCos,        // u_spot_cos[]: cos(inner), cos(outer)
  LightRange,          // u_range[]: 0 is infinite
  LightIsDirectional,  // u_light[i].isDirection: 1 for a directional light, else 0
  // The clustered path's own inputs (lighting.fs.glsl), by their exact names only:
  ClusterLists,   // u_clusterLists: usampler2D, per cluster its lights' values
  LightMask,      // u_lightMask: usampler2D, per object which of them it lists
  ClusterView,    // u_clusterView: the view matrix the clusters are cut with
  ClusterFrame,   // u_clusterFrame: 1/tan(half fov x), 1/tan(half fov y), first depth, slices/ln(range)
  LightMaskRow,   // u_lightMaskRow: the object's first row in u_lightMask
  Unknown,             // left unset (a sampler reads a blank texture)
};

// What the engine feeds an attribute from the mesh (VertexColor: nothing, a constant).
enum class AttributeRole { Position, Uv, Normal, Binormal, Tangent, VertexColor, Unknown };
inline constexpr size_t kFedAttributeRoles = 5;  // Position..Tangent

// The GLSL type of an input, as far as binding cares.
enum class InputType {
  Float,
  Int,
  Bool,
  Vec2,
  Vec3,
  Vec4,
  Mat3,
  Mat4,
  Sampler2D,
  SamplerCube,
  OtherSampler,
  Other
};

// How a binding was decided.
enum class BindRule { Exact, Words, Order, Explicit, Unset };

// One active uniform or attribute as the linked program reports it.
struct ShaderInput {
  std::string name;  // as GL reports it, without a trailing "[0]"; "u_light[2].color" for a member
  InputType type = InputType::Other;
  int size = 1;      // array length
  int declared = 0;  // declaration order across both stages (for samplers that name nothing)
};

// An explicit `UNIFORM name MEANING` / `ATTRIBUTE name MEANING` of the shader record.
struct ExplicitBinding {
  bool attribute = false;
  std::string name;     // a struct array member may be written "u_light[].color" or "u_light.color"
  std::string meaning;  // as written: "WORLD", "TEXTURE 2", "NONE"...
  int line = 0, col = 0, length = 0;  // where the name is written in RM.txt
};

struct UniformBinding {
  ShaderInput input;
  UniformRole role = UniformRole::Unknown;
  int index = 0;     // Texture, CubeTexture: which of the object's
  int element = -1;  // a struct array member: the light it holds; -1 for a whole array
  BindRule rule = BindRule::Unset;
  std::string why;           // Unset: why nothing is set; a guess: a remark ("numbered from 1")
  bool matters = false;      // Unset and the picture depends on it: a matrix, a sampler, a light
  bool unsupported = false;  // Unset because the engine has no such value (shadow maps...)
};

struct AttributeBinding {
  ShaderInput input;
  AttributeRole role = AttributeRole::Unknown;
  BindRule rule = BindRule::Unset;
  std::string why;
};

struct ShaderBindings {
  std::vector<UniformBinding> uniforms;
  std::vector<AttributeBinding> attributes;
};

// Decides every input's meaning. `explicitBindings` must have passed parseMeaning.
ShaderBindings bindShaderInputs(std::span<const ShaderInput> uniforms,
                                std::span<const ShaderInput> attributes,
                                std::span<const ExplicitBinding> explicitBindings);

// A meaning as written in RM.txt ("WORLD_VIEW_PROJECTION", "TEXTURE 1", "TEXTURE1", "NONE"), or
// nothing when it names none. For attributes, only the attribute meanings.
struct ParsedMeaning {
  UniformRole uniform = UniformRole::Unknown;
  AttributeRole attribute = AttributeRole::Unknown;
  int index = 0;
};
std::optional<ParsedMeaning> parseMeaning(std::string_view text, bool attribute);
// The meanings RM.txt may name, for messages: "WORLD, VIEW, ...".
std::string meaningList(bool attribute);
// The RM.txt spelling of a meaning ("WORLD_VIEW_PROJECTION", "TEXTURE 2").
std::string meaningName(UniformRole role, int index = 0);
std::string meaningName(AttributeRole role);
const char* ruleName(BindRule rule);   // "exact", "by words", "by order", "explicit", "unset"
const char* typeName(InputType type);  // "mat4", "sampler2D", ...

// Per-light fields: an array, a struct array's member, or a single value for the first light.
bool isLightField(UniformRole role);
// A name without its array indices: "u_light[2].color" -> "u_light.color".
std::string withoutIndices(std::string_view name);

// The words of a name: split at underscores, digits and case changes, lower case
// ("u_mvpMatrix" -> u, mvp, matrix; "u_posCamW" -> u, pos, cam, w; "uTextureCube0" -> u,
// texture, cube, 0). Exposed for tests.
std::vector<std::string> nameWords(std::string_view name);

}  // namespace phong
