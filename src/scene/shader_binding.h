// What a shader's uniforms and attributes mean, decided from their names and GLSL types (no GL
// here): an exact engine name, the words of any other name, the declaration order of samplers
// that name nothing, or an explicit `UNIFORM name MEANING` line of the RM.txt shader record.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/meanings.h"

namespace phong {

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

// A scene shader draws objects; an effect shader (EM.txt) draws a post effect pass's quad.
enum class ShaderKind { Scene, Effect };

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

// Decides every input's meaning. `explicitBindings` must have passed parseMeaning. An effect
// shader's samplers are the pass's inputs (INPUT k, or the input its words name, resolved per
// pass by effectInputPosition); scene shaders take no effect meaning, effect shaders no
// object's or light's.
ShaderBindings bindShaderInputs(std::span<const ShaderInput> uniforms,
                                std::span<const ShaderInput> attributes,
                                std::span<const ExplicitBinding> explicitBindings,
                                ShaderKind kind = ShaderKind::Scene);

// Whether `role` is a meaning of an effect pass, and whether a shader of `kind` takes it.
bool isEffectMeaning(UniformRole role);
bool takesMeaning(ShaderKind kind, UniformRole role);

// A meaning as written in RM.txt ("WORLD_VIEW_PROJECTION", "TEXTURE 1", "TEXTURE1", "NONE"), or
// nothing when it names none. For attributes, only the attribute meanings.
struct ParsedMeaning {
  UniformRole uniform = UniformRole::Unknown;
  AttributeRole attribute = AttributeRole::Unknown;
  int index = 0;
};
std::optional<ParsedMeaning> parseMeaning(std::string_view text, bool attribute);
// The meanings a shader record of `kind` (RM.txt's, EM.txt's) may name, for messages: "WORLD,
// VIEW, ...".
std::string meaningList(bool attribute, ShaderKind kind = ShaderKind::Scene);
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
