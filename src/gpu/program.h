// A linked shader program and what the engine knows of its interface: every active uniform and
// attribute, bound to what it feeds by scene/shader_binding (exact name, words, order, RM.txt).
#pragma once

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

struct UniformSlot {
  UniformRole role = UniformRole::Unknown;
  std::string name;  // as GL reports it, without a trailing "[0]"
  GLint location = -1;
  GLenum type = 0;   // GL_FLOAT_VEC3, GL_SAMPLER_2D...
  GLint size = 1;    // array length
  int index = 0;     // Texture, CubeTexture: which of the object's
  int element = -1;  // a member of a struct array: the light it holds
  int unit = -1;     // samplers: the texture unit it reads
};

struct AttributeSlot {
  AttributeRole role = AttributeRole::Unknown;
  GLint location = -1;
};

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
  // The attributes the engine feeds from the mesh.
  std::span<const AttributeSlot> attributes() const { return attributes_; }
  // The location of the first attribute of `role`, or -1 when the program has none.
  GLint attribute(AttributeRole role) const;
  // What each active uniform and attribute was bound to, and how: phong check's table.
  const ShaderBindings& bindings() const { return bindings_; }
  // The most lights one object drawn with this program can take.
  int maxLights() const { return maxLights_; }
  bool glsl100() const { return glsl100_; }
  // Texture units in use: 0..unitCount()-1.
  int unitCount() const { return unitCount_; }

 private:
  gl::Program program_;
  std::string name_;
  std::vector<UniformSlot> uniforms_;
  std::vector<AttributeSlot> attributes_;
  ShaderBindings bindings_;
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
