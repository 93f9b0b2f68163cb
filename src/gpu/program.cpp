#include "gpu/program.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <regex>

#include "scene/paths.h"

namespace phong {

namespace {

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

int toInt(const std::string& s) {
  int v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

// ---- Compiling and linking ---------------------------------------------------------------

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  if (isProgram)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return {};
  std::string log(static_cast<size_t>(length), '\0');
  GLsizei written = 0;
  if (isProgram)
    glGetProgramInfoLog(object, length, &written, log.data());
  else
    glGetShaderInfoLog(object, length, &written, log.data());
  log.resize(static_cast<size_t>(std::max(written, 0)));
  return log;
}

gl::Shader compile(GLenum stage, const std::string& file, const std::string& source,
                   const SourceMap& map, Diagnostics& out) {
  gl::Shader shader(glCreateShader(stage));
  const char* text = source.c_str();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader.get(), 1, &text, &length);
  glCompileShader(shader.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
  const bool failed = ok != GL_TRUE;
  std::string log = infoLog(shader.get(), false);
  if (failed && trim(log).empty())
    log = std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
          " shader compilation failed";
  reportInfoLog(log, file, source, failed, out, map);
  if (failed) shader.reset();
  return shader;
}

// ---- The interface: names the engine knows -----------------------------------------------

// How a uniform's value is shaped, to check the shader's declaration against.
enum class Shape { Mat4, Mat3, Vector, Float, Int, Sampler2D, SamplerCube };

struct KnownName {
  const char* name;
  UniformRole role;
  Shape shape;
  bool array;
};

constexpr KnownName kKnown[] = {
    {"u_WVP", UniformRole::WorldViewProjection, Shape::Mat4, false},
    {"u_MVP", UniformRole::WorldViewProjection, Shape::Mat4, false},
    {"MVP", UniformRole::WorldViewProjection, Shape::Mat4, false},
    {"u_mvp", UniformRole::WorldViewProjection, Shape::Mat4, false},
    {"u_wvp", UniformRole::WorldViewProjection, Shape::Mat4, false},
    {"u_W", UniformRole::World, Shape::Mat4, false},
    {"u_modelMatrix", UniformRole::World, Shape::Mat4, false},
    {"u_model", UniformRole::World, Shape::Mat4, false},
    {"u_world", UniformRole::World, Shape::Mat4, false},
    {"u_V", UniformRole::View, Shape::Mat4, false},
    {"u_view", UniformRole::View, Shape::Mat4, false},
    {"u_P", UniformRole::Projection, Shape::Mat4, false},
    {"u_projection", UniformRole::Projection, Shape::Mat4, false},
    {"u_VP", UniformRole::ViewProjection, Shape::Mat4, false},
    {"u_viewProjection", UniformRole::ViewProjection, Shape::Mat4, false},
    {"u_normalMatrix", UniformRole::NormalMatrix, Shape::Mat3, false},
    {"u_posCamW", UniformRole::CameraPosition, Shape::Vector, false},
    {"u_camPos", UniformRole::CameraPosition, Shape::Vector, false},
    {"u_camPosition", UniformRole::CameraPosition, Shape::Vector, false},
    {"u_cameraPosition", UniformRole::CameraPosition, Shape::Vector, false},
    {"viewPos", UniformRole::CameraPosition, Shape::Vector, false},
    {"camPos", UniformRole::CameraPosition, Shape::Vector, false},
    {"u_lightPosition", UniformRole::LightPosition, Shape::Vector, false},
    {"u_time", UniformRole::Time, Shape::Float, false},
    {"u_tilingFactor", UniformRole::Tiling, Shape::Float, false},
    {"u_tiling", UniformRole::Tiling, Shape::Float, false},
    {"u_cubeTexture", UniformRole::CubeTexture, Shape::SamplerCube, false},
    {"u_fogColor", UniformRole::FogColor, Shape::Vector, false},
    {"fogColor", UniformRole::FogColor, Shape::Vector, false},
    {"u_fogStart", UniformRole::FogStart, Shape::Float, false},
    {"u_fogRange", UniformRole::FogRange, Shape::Float, false},
    {"u_fogLength", UniformRole::FogRange, Shape::Float, false},
    {"u_ambient_color", UniformRole::AmbientColor, Shape::Vector, false},
    {"u_ambientColor", UniformRole::AmbientColor, Shape::Vector, false},
    {"u_ambient_weight", UniformRole::AmbientWeight, Shape::Float, false},
    {"u_ambientWeight", UniformRole::AmbientWeight, Shape::Float, false},
    {"u_specular_power", UniformRole::SpecularPower, Shape::Float, false},
    {"u_specularPower", UniformRole::SpecularPower, Shape::Float, false},
    {"u_reflectivity", UniformRole::Reflectivity, Shape::Float, false},
    {"u_refractionIndex", UniformRole::RefractionIndex, Shape::Float, false},
    {"u_dMax", UniformRole::FireDmax, Shape::Float, false},
    {"u_fireDmax", UniformRole::FireDmax, Shape::Float, false},
    {"u_numLights", UniformRole::NumLights, Shape::Int, false},
    {"u_light_type", UniformRole::LightType, Shape::Int, true},
    {"u_pos_dir", UniformRole::LightPosDir, Shape::Vector, true},
    {"u_color", UniformRole::LightColor, Shape::Vector, true},
    {"u_specular_color", UniformRole::LightSpecularColor, Shape::Vector, true},
    {"u_spot_dir", UniformRole::LightSpotDirection, Shape::Vector, true},
    {"u_spot_cos", UniformRole::LightSpotCos, Shape::Vector, true},
    {"u_range", UniformRole::LightRange, Shape::Float, true},
};

bool isLightArray(UniformRole r) {
  return r >= UniformRole::LightType && r <= UniformRole::LightRange;
}

bool fits(Shape shape, GLenum type) {
  switch (shape) {
    case Shape::Mat4:
      return type == GL_FLOAT_MAT4;
    case Shape::Mat3:
      return type == GL_FLOAT_MAT3 || type == GL_FLOAT_MAT4;
    case Shape::Vector:
      return type == GL_FLOAT_VEC2 || type == GL_FLOAT_VEC3 || type == GL_FLOAT_VEC4;
    case Shape::Float:
    case Shape::Int:
      return type == GL_FLOAT || type == GL_INT;
    case Shape::Sampler2D:
      return type == GL_SAMPLER_2D;
    case Shape::SamplerCube:
      return type == GL_SAMPLER_CUBE;
  }
  return false;
}

const char* shapeName(Shape shape) {
  switch (shape) {
    case Shape::Mat4:
      return "a mat4";
    case Shape::Mat3:
      return "a mat3";
    case Shape::Vector:
      return "a vector";
    case Shape::Float:
      return "a float";
    case Shape::Int:
      return "an int";
    case Shape::Sampler2D:
      return "a sampler2D";
    case Shape::SamplerCube:
      return "a samplerCube";
  }
  return "?";
}

// u_texture<k>, u_s_texture<k>, u_texture and u_s_texture (k = 0): the object's k-th texture.
std::optional<int> textureIndex(std::string_view name) {
  if (name == "u_texture" || name == "u_s_texture") return 0;
  for (std::string_view prefix : {std::string_view("u_texture"), std::string_view("u_s_texture")}) {
    if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) continue;
    std::string_view digits = name.substr(prefix.size());
    if (digits.size() > 3 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    return toInt(std::string(digits));
  }
  return std::nullopt;
}

// The number a name ends in ("text2": 2, "uTextureCube0": 0), if it ends in one.
std::optional<int> trailingNumber(std::string_view name) {
  size_t digits = 0;
  while (digits < name.size() && digits < 3 && name[name.size() - 1 - digits] >= '0' &&
         name[name.size() - 1 - digits] <= '9')
    ++digits;
  if (digits == 0 || digits == name.size()) return std::nullopt;
  return toInt(std::string(name.substr(name.size() - digits)));
}

// Names of shadow-mapping inputs seen in course shaders: the engine renders no shadow maps.
bool isShadowInput(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("shadowmap") != std::string::npos ||
         lower.find("lightspace") != std::string::npos;
}

// Calls fn(number, text) for each line of `source` until it returns true.
template <class Fn>
void forEachLine(std::string_view source, Fn fn) {
  int number = 1;
  for (size_t pos = 0; pos <= source.size(); ++number) {
    size_t end = source.find('\n', pos);
    if (end == std::string_view::npos) end = source.size();
    std::string_view text = source.substr(pos, end - pos);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (fn(number, text)) return;
    pos = end + 1;
  }
}

std::string regexEscape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::strchr("\\^$.|?*+()[]{}", c) != nullptr) out += '\\';
    out += c;
  }
  return out;
}

struct Declaration {
  std::string file;
  std::string_view source;  // the whole of that file
  int line = 0, col = 0;
};

// Where `keyword ... name` is declared in either stage, for pointing a message at it.
Declaration findDeclaration(const Shader& shader, std::string_view keyword,
                            const std::string& name) {
  const std::regex pattern("\\b" + std::string(keyword) + "\\b[^;]*\\b(" + regexEscape(name) +
                           ")\\b");
  struct Stage {
    const std::string& path;
    const std::string& source;
    const SourceMap& map;
  };
  for (const Stage& stage : {Stage{shader.vsPath, shader.vsSource, shader.vsMap},
                             Stage{shader.fsPath, shader.fsSource, shader.fsMap}}) {
    std::optional<Declaration> found;
    forEachLine(stage.source, [&](int number, std::string_view text) {
      std::match_results<std::string_view::const_iterator> m;
      if (!std::regex_search(text.begin(), text.end(), m, pattern)) return false;
      const SourcePlace at = placeOf(stage.path, stage.source, stage.map, number);
      found = Declaration{at.path, at.text, at.line, static_cast<int>(m.position(1)) + 1};
      return true;
    });
    if (found) return *found;
  }
  return {shader.vsPath, shader.vsSource, 0, 0};
}

void warnAt(const Shader& shader, std::string_view keyword, const std::string& name,
            const std::string& message, Diagnostics& out) {
  Declaration d = findDeclaration(shader, keyword, name);
  SourceReporter(out, d.file, d.source)
      .warning(d.line, d.col, static_cast<int>(name.size()), message);
}

}  // namespace

// ---- Info logs -----------------------------------------------------------------------------

void reportInfoLog(std::string_view log, const std::string& file, std::string_view source,
                   bool failed, Diagnostics& out, const SourceMap& map) {
  static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*(error|warning|note|info)\s*:\s*(.*)$)",
                               std::regex::icase);
  static const std::regex khronos(R"(^\s*(error|warning)\s*:\s*\d+:(\d+):\s*(.*)$)",
                                  std::regex::icase);
  static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(error|warning)\s*\w*\s*:\s*(.*)$)",
                                 std::regex::icase);
  SourceReporter whole(out, file, source);
  bool reportedError = false;
  auto add = [&](std::string severity, int line, int col, std::string message) {
    std::transform(severity.begin(), severity.end(), severity.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const SourcePlace at = placeOf(file, source, map, line);
    SourceReporter report(out, at.path, at.text);
    line = at.line;
    if (severity == "error") {
      report.error(line, col, 1, std::move(message));
      reportedError = true;
    } else if (severity == "warning") {
      report.warning(line, col, 1, std::move(message));
    } else {
      report.note(line, col, 1, std::move(message));
    }
  };
  size_t pos = 0;
  while (pos <= log.size()) {
    size_t end = log.find('\n', pos);
    if (end == std::string_view::npos) end = log.size();
    std::string line = trim(log.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty()) continue;
    std::smatch m;
    if (std::regex_match(line, m, mesa))
      add(m[3], toInt(m[1]), toInt(m[2]), m[4]);
    else if (std::regex_match(line, m, khronos))
      add(m[1], toInt(m[2]), 0, m[3]);
    else if (std::regex_match(line, m, nvidia))
      add(m[2], toInt(m[1]), 0, m[3]);
    else if (failed)
      add("error", 0, 0, line);
  }
  if (failed && !reportedError) whole.error("compilation failed");
}

bool isGlsl100(std::string_view source) {
  static const std::regex version(R"(^\s*#\s*version\s+(\d+))");
  bool glsl100 = true;
  bool inComment = false;
  forEachLine(source, [&](int, std::string_view text) {
    std::string line(text);
    std::smatch m;
    if (!inComment && std::regex_search(line, m, version)) {
      glsl100 = toInt(m[1]) < 300;
      return true;
    }
    // #version must come first: anything but blanks and comments before it means there is none.
    const std::string t = trim(line);
    if (inComment) {
      inComment = t.find("*/") == std::string::npos;
      return false;
    }
    if (t.empty() || t.rfind("//", 0) == 0) return false;
    if (t.rfind("/*", 0) == 0) {
      inComment = t.find("*/", 2) == std::string::npos;
      return false;
    }
    return true;
  });
  return glsl100;
}

bool specialisesLights(std::string_view fragmentSource) {
  bool found = false;
  forEachLine(fragmentSource, [&](int, std::string_view text) {
    found = trim(text) == kSpecialiseLightsMarker;
    return found;
  });
  return found;
}

std::string insertAfterVersion(std::string_view source, std::string_view lines) {
  size_t at = 0;  // where the inserted lines go: the start of the line after #version
  forEachLine(source, [&](int, std::string_view text) {
    std::string_view t = text;
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
    if (t.empty() || t.front() != '#') return false;
    t.remove_prefix(1);
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
    if (t.substr(0, 7) != "version") return false;
    const size_t end = source.find('\n', static_cast<size_t>(text.data() - source.data()));
    at = end == std::string_view::npos ? source.size() : end + 1;
    return true;
  });
  std::string out(source.substr(0, at));
  if (!out.empty() && out.back() != '\n') out += '\n';
  out += lines;
  out += source.substr(at);
  return out;
}

// ---- ShaderProgram -------------------------------------------------------------------------

std::optional<ShaderProgram> ShaderProgram::build(const Shader& shader, Diagnostics& out) {
  const size_t errorsBefore = out.errorCount();
  gl::Shader vs = compile(GL_VERTEX_SHADER, shader.vsPath, shader.vsSource, shader.vsMap, out);
  gl::Shader fs = compile(GL_FRAGMENT_SHADER, shader.fsPath, shader.fsSource, shader.fsMap, out);
  if (!vs || !fs) return std::nullopt;

  ShaderProgram p;
  p.name_ = fileName(shader.vsPath) + " + " + fileName(shader.fsPath);
  p.program_ = gl::Program::create();
  glAttachShader(p.id(), vs.get());
  glAttachShader(p.id(), fs.get());
  glLinkProgram(p.id());
  GLint linked = GL_FALSE;
  glGetProgramiv(p.id(), GL_LINK_STATUS, &linked);
  glDetachShader(p.id(), vs.get());
  glDetachShader(p.id(), fs.get());
  if (linked != GL_TRUE) {
    SourceReporter report(out, shader.vsPath, shader.vsSource);
    std::string log = trim(infoLog(p.id(), true));
    report.error("cannot link " + p.name_ + (log.empty() ? std::string() : ": " + log));
    return std::nullopt;
  }
  p.glsl100_ = isGlsl100(shader.vsSource) || isGlsl100(shader.fsSource);

  // Attributes.
  GLint count = 0, longest = 0;
  glGetProgramiv(p.id(), GL_ACTIVE_ATTRIBUTES, &count);
  glGetProgramiv(p.id(), GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, &longest);
  std::string buffer(static_cast<size_t>(std::max(longest, 1)) + 1, '\0');
  static constexpr std::pair<const char*, AttributeRole> kAttributes[] = {
      {"a_posL", AttributeRole::Position},
      {"a_position", AttributeRole::Position},
      {"a_uv", AttributeRole::Uv},
      {"a_UV", AttributeRole::Uv},
      {"a_normL", AttributeRole::Normal},
      {"a_norm", AttributeRole::Normal},
      {"a_normal", AttributeRole::Normal},
      {"a_binormL", AttributeRole::Binormal},
      {"a_binorm", AttributeRole::Binormal},
      {"a_bitangent", AttributeRole::Binormal},
      {"a_tangentL", AttributeRole::Tangent},
      {"a_tgt", AttributeRole::Tangent},
      {"a_tangent", AttributeRole::Tangent},
  };
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveAttrib(p.id(), static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length,
                      &size, &type, buffer.data());
    const std::string name(buffer.data(), static_cast<size_t>(length));
    if (name.rfind("gl_", 0) == 0) continue;
    auto known = std::find_if(std::begin(kAttributes), std::end(kAttributes),
                              [&](const auto& k) { return name == k.first; });
    if (known == std::end(kAttributes)) {
      warnAt(shader, "(attribute|in)", name,
             "attribute '" + name +
                 "' is not one the engine feeds (a_posL, a_uv, a_normL, a_binormL, a_tangentL): it "
                 "reads a constant",
             out);
      continue;
    }
    p.attributes_[static_cast<size_t>(known->second)] = glGetAttribLocation(p.id(), name.c_str());
  }

  // Uniforms.
  glGetProgramiv(p.id(), GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(p.id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  buffer.assign(static_cast<size_t>(std::max(longest, 1)) + 1, '\0');
  std::vector<UniformSlot> samplers;
  bool takesLights = false;
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    UniformSlot u;
    glGetActiveUniform(p.id(), static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length,
                       &u.size, &u.type, buffer.data());
    u.name.assign(buffer.data(), static_cast<size_t>(length));
    if (u.name.size() > 3 && u.name.ends_with("[0]")) u.name.resize(u.name.size() - 3);
    if (u.name.rfind("gl_", 0) == 0) continue;
    u.location = glGetUniformLocation(p.id(), u.name.c_str());
    const bool sampler = u.type == GL_SAMPLER_2D || u.type == GL_SAMPLER_CUBE ||
                         u.type == GL_SAMPLER_3D || u.type == GL_SAMPLER_2D_ARRAY ||
                         u.type == GL_SAMPLER_2D_SHADOW;

    std::optional<Shape> shape;
    bool array = false;
    if (u.type == GL_SAMPLER_CUBE && u.name != "u_cubeTexture") {
      // A cube sampler of any other name: the object's cube texture, by its trailing number.
      u.role = UniformRole::CubeTexture;
      u.index = trailingNumber(u.name).value_or(0);
      warnAt(shader, "uniform", u.name,
             "samplerCube '" + u.name +
                 "' is not a name the engine knows (u_cubeTexture): "
                 "assumed to be the object's cube texture " +
                 std::to_string(u.index) + (u.index > 0 ? " (its first when it has fewer)" : "") +
                 ", or the scene's first when the object has none",
             out);
      samplers.push_back(std::move(u));
      continue;
    }
    if (auto k = textureIndex(u.name)) {
      u.role = UniformRole::Texture;
      u.index = *k;
      shape = Shape::Sampler2D;
    } else if (auto number = trailingNumber(u.name);
               number && u.type == GL_SAMPLER_2D && !isShadowInput(u.name)) {
      // An unknown 2D sampler ending in a number k ("text1"): the object's texture k.
      u.role = UniformRole::Texture;
      u.index = *number;
      warnAt(shader, "uniform", u.name,
             "sampler2D '" + u.name +
                 "' is not a name the engine knows (u_texture0..N): "
                 "assumed to be the object's texture " +
                 std::to_string(u.index) + " (white when it has fewer)",
             out);
      samplers.push_back(std::move(u));
      continue;
    } else if (auto known = std::find_if(std::begin(kKnown), std::end(kKnown),
                                         [&](const KnownName& n) { return u.name == n.name; });
               known != std::end(kKnown)) {
      u.role = known->role;
      shape = known->shape;
      array = known->array;
    }
    if (!shape) {
      std::string what = "it keeps its default";
      if (isShadowInput(u.name))
        what = "shadow maps are not supported, so " +
               std::string(sampler ? "it reads a white texture (nothing in shadow)"
                                   : "it keeps its default (zero)");
      else if (sampler)
        what = "it reads a white texture";
      warnAt(shader, "uniform", u.name,
             "uniform '" + u.name + "' is not one the engine sets: " + what, out);
      if (sampler)
        samplers.push_back(std::move(u));  // still needs a unit of its own, and a texture
      continue;
    }
    if (!fits(*shape, u.type) || (u.size > 1 && !array)) {
      warnAt(shader, "uniform", u.name,
             "uniform '" + u.name + "' should be " + shapeName(*shape) + (array ? " array" : "") +
                 ": the engine leaves it unset",
             out);
      u.role = UniformRole::Unknown;
      if (sampler) samplers.push_back(std::move(u));
      continue;
    }
    if (isLightArray(u.role)) {
      p.maxLights_ = std::min(p.maxLights_, static_cast<int>(u.size));
      takesLights = true;
    }
    if (sampler)
      samplers.push_back(std::move(u));
    else
      p.uniforms_.push_back(std::move(u));
  }
  // The lesson's arrays hold 10: a course shader takes no more, whatever it declares.
  if (p.glsl100_ && takesLights) p.maxLights_ = std::min(p.maxLights_, kGlsl100MaxLights);

  // Texture units: u_texture<k> reads unit k, the cube the unit after the last of those, and
  // samplers the engine does not know the units after that (each its own: two sampler types on
  // one unit is an error at draw time).
  int next = 0;
  for (const UniformSlot& s : samplers)
    if (s.role == UniformRole::Texture) next = std::max(next, s.index + 1);
  for (UniformSlot& s : samplers) {
    if (s.role == UniformRole::Texture)
      s.unit = s.index;
    else if (s.role == UniformRole::CubeTexture)
      s.unit = next++;
  }
  for (UniformSlot& s : samplers)
    if (s.unit < 0) s.unit = next++;
  GLint maxUnits = 0;
  glGetIntegerv(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS, &maxUnits);
  glUseProgram(p.id());
  for (UniformSlot& s : samplers) {
    if (s.unit >= maxUnits) {
      Declaration d = findDeclaration(shader, "uniform", s.name);
      SourceReporter(out, d.file, d.source)
          .error(d.line, d.col, static_cast<int>(s.name.size()),
                 "sampler '" + s.name + "' needs texture unit " + std::to_string(s.unit) +
                     "; this GL has " + std::to_string(maxUnits));
      continue;
    }
    glUniform1i(s.location, s.unit);
    p.unitCount_ = std::max(p.unitCount_, s.unit + 1);
    p.uniforms_.push_back(std::move(s));
  }
  glUseProgram(0);
  if (out.errorCount() > errorsBefore) return std::nullopt;
  return p;
}

}  // namespace phong
