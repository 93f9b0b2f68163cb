#include "gpu/program.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <map>
#include <regex>
#include <set>

#include "formats/em.h"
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

// ---- The interface ---------------------------------------------------------------------

InputType inputType(GLenum type) {
  switch (type) {
    case GL_FLOAT:
      return InputType::Float;
    case GL_INT:
      return InputType::Int;
    case GL_BOOL:
      return InputType::Bool;
    case GL_FLOAT_VEC2:
      return InputType::Vec2;
    case GL_FLOAT_VEC3:
      return InputType::Vec3;
    case GL_FLOAT_VEC4:
      return InputType::Vec4;
    case GL_FLOAT_MAT3:
      return InputType::Mat3;
    case GL_FLOAT_MAT4:
      return InputType::Mat4;
    case GL_SAMPLER_2D:
      return InputType::Sampler2D;
    case GL_SAMPLER_CUBE:
      return InputType::SamplerCube;
    case GL_SAMPLER_3D:
    case GL_SAMPLER_2D_ARRAY:
    case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_2D_ARRAY_SHADOW:
    case GL_UNSIGNED_INT_SAMPLER_2D:
    case GL_INT_SAMPLER_2D:
      return InputType::OtherSampler;
    default:
      return InputType::Other;
  }
}

bool isSampler(GLenum type) {
  return inputType(type) >= InputType::Sampler2D && inputType(type) <= InputType::OtherSampler;
}

// "u_light[2].color" is declared as "u_light".
std::string declaredName(const std::string& name) { return name.substr(0, name.find('[')); }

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

// Where uniform `name` is declared, as an offset through both stages (vertex first): the first
// whole-word `name` on a line that says `uniform` before it. Orders the samplers that take the
// object's textures in declaration order: a string search rather than findDeclaration's regex,
// as it runs for every sampler of every program built.
int declarationOrder(const Shader& shader, std::string_view name) {
  auto wordChar = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  size_t base = 0;
  for (const std::string* source : {&shader.vsSource, &shader.fsSource}) {
    const std::string_view text(*source);
    for (size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
      const size_t end = at + name.size();
      if ((at > 0 && wordChar(text[at - 1])) || (end < text.size() && wordChar(text[end])))
        continue;
      const size_t newline = text.rfind('\n', at);
      const size_t lineStart = newline == std::string_view::npos ? 0 : newline + 1;
      if (text.substr(lineStart, at - lineStart).find("uniform") != std::string_view::npos)
        return static_cast<int>(base + at);
    }
    base += text.size() + 1;
  }
  return static_cast<int>(base);
}

void warnAt(const Shader& shader, std::string_view keyword, const std::string& name,
            const std::string& message, Diagnostics& out) {
  const std::string declared = declaredName(name);
  Declaration d = findDeclaration(shader, keyword, declared);
  SourceReporter(out, d.file, d.source)
      .warning(d.line, d.col, static_cast<int>(declared.size()), message);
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

GLint ShaderProgram::attribute(AttributeRole role) const {
  for (const AttributeSlot& a : attributes_)
    if (a.role == role) return a.location;
  return -1;
}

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

  // The active inputs, as GL reports them.
  GLint count = 0, longest = 0;
  glGetProgramiv(p.id(), GL_ACTIVE_ATTRIBUTES, &count);
  glGetProgramiv(p.id(), GL_ACTIVE_ATTRIBUTE_MAX_LENGTH, &longest);
  std::string buffer(static_cast<size_t>(std::max(longest, 1)) + 1, '\0');
  std::vector<ShaderInput> attributes, uniforms;
  std::map<std::string, GLenum> glTypes;  // the uniforms' GL types, by name
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveAttrib(p.id(), static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length,
                      &size, &type, buffer.data());
    std::string name(buffer.data(), static_cast<size_t>(length));
    if (name.rfind("gl_", 0) == 0) continue;
    attributes.push_back({std::move(name), inputType(type), size, 0});
  }
  glGetProgramiv(p.id(), GL_ACTIVE_UNIFORMS, &count);
  glGetProgramiv(p.id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
  buffer.assign(static_cast<size_t>(std::max(longest, 1)) + 1, '\0');
  for (GLint i = 0; i < count; ++i) {
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    glGetActiveUniform(p.id(), static_cast<GLuint>(i), static_cast<GLsizei>(buffer.size()), &length,
                       &size, &type, buffer.data());
    std::string name(buffer.data(), static_cast<size_t>(length));
    if (name.size() > 3 && name.ends_with("[0]")) name.resize(name.size() - 3);
    if (name.rfind("gl_", 0) == 0) continue;
    // Samplers that name nothing take the object's textures in declaration order.
    const int declared = isSampler(type) ? declarationOrder(shader, declaredName(name)) : 0;
    glTypes[name] = type;
    uniforms.push_back({std::move(name), inputType(type), size, declared});
  }
  p.bindings_ = bindShaderInputs(uniforms, attributes, shader.bindings, shader.kind);
  const bool effect = shader.kind == ShaderKind::Effect;

  const std::string fix = " (if it is one the engine has, say which in shader " +
                          std::to_string(shader.head.id) + "'s record of " +
                          (effect ? "EM.txt" : "RM.txt") + ": ";
  for (const AttributeBinding& a : p.bindings_.attributes) {
    if (a.rule == BindRule::Unset)
      warnAt(shader, "(?:attribute|in)", a.input.name,
             "attribute '" + a.input.name +
                 "' is not fed: " + (a.why.empty() ? "its words name no vertex field" : a.why) +
                 ", so it reads a constant" + fix + "ATTRIBUTE " + a.input.name +
                 " POSITION|UV|NORMAL|BINORMAL|TANGENT)",
             out);
    if (a.role == AttributeRole::Unknown || a.role == AttributeRole::VertexColor) continue;
    p.attributes_.push_back({a.role, glGetAttribLocation(p.id(), a.input.name.c_str())});
  }

  std::vector<UniformSlot> samplers;
  std::set<std::string> warned;  // a struct array's member once, not once per element
  bool takesLights = false;
  int structLights = 0;  // a struct array holds as many lights as its highest element
  for (const UniformBinding& b : p.bindings_.uniforms) {
    UniformSlot u;
    u.role = b.role;
    u.name = b.input.name;
    u.location = glGetUniformLocation(p.id(), u.name.c_str());
    u.type = glTypes.at(b.input.name);
    u.size = b.input.size;
    u.index = b.index;
    u.element = b.element;
    if (b.rule == BindRule::Unset && warned.insert(withoutIndices(u.name)).second)
      warnAt(shader, "uniform", u.name,
             "uniform '" + u.name + "' is left unset: " + b.why +
                 (b.unsupported ? std::string()
                                : fix + "UNIFORM " + withoutIndices(u.name) +
                                      " <MEANING>, see docs/SHADERS.md)"),
             out);
    if (isSampler(u.type)) {
      samplers.push_back(std::move(u));  // every sampler needs a unit of its own
      continue;
    }
    if (u.role == UniformRole::Unknown) continue;
    if (isLightField(u.role) && u.role != UniformRole::LightPosition) {
      if (u.element < 0) p.maxLights_ = std::min(p.maxLights_, static_cast<int>(u.size));
      structLights = std::max(structLights, u.element + 1);
      takesLights = true;
    }
    p.uniforms_.push_back(std::move(u));
  }
  if (structLights > 0) p.maxLights_ = std::min(p.maxLights_, structLights);
  // The lesson's arrays hold 10: a course shader takes no more, whatever it declares.
  if (p.glsl100_ && takesLights) p.maxLights_ = std::min(p.maxLights_, kGlsl100MaxLights);

  // Explicit bindings that name nothing active: misspelt, or optimised away.
  for (const ExplicitBinding& e : shader.bindings) {
    const bool used =
        std::any_of(uniforms.begin(), uniforms.end(),
                    [&](const ShaderInput& u) {
                      return !e.attribute && withoutIndices(u.name) == withoutIndices(e.name);
                    }) ||
        std::any_of(attributes.begin(), attributes.end(),
                    [&](const ShaderInput& a) { return e.attribute && a.name == e.name; });
    if (!used)
      SourceReporter(out, shader.rmPath, shader.rmText)
          .warning(e.line, e.col, e.length,
                   std::string(e.attribute ? "attribute" : "uniform") + " '" + e.name +
                       "' is not an active input of " + p.name_ +
                       " (misspelt, or unused so the compiler removed it): the line does nothing");
  }

  // Texture units: u_texture<k> reads unit k, the cube the unit after the last of those, and
  // samplers the engine does not know the units after that (each its own: two sampler types on
  // one unit is an error at draw time). An effect's inputs take units 0..2.
  int next = effect ? static_cast<int>(kPassInputs) : 0;
  for (const UniformSlot& s : samplers)
    if (s.role == UniformRole::Texture) next = std::max(next, s.index + 1);
  for (UniformSlot& s : samplers) {
    if (s.role == UniformRole::Texture)
      s.unit = s.index;
    else if (s.role == UniformRole::CubeTexture)
      s.unit = next++;
  }
  for (UniformSlot& s : samplers)
    if (s.unit < 0 && !isEffectMeaning(s.role)) s.unit = next++;
  // An effect's samplers read the pass's inputs, on units 0..2, chosen per pass.
  if (effect) {
    for (UniformSlot& s : samplers)
      if (isEffectMeaning(s.role)) p.uniforms_.push_back(std::move(s));
    std::erase_if(samplers, [](const UniformSlot& s) { return isEffectMeaning(s.role); });
    p.unitCount_ = static_cast<int>(kPassInputs);
  }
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
