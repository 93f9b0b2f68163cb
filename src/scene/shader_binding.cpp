#include "scene/shader_binding.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <initializer_list>
#include <map>
#include <set>

namespace phong {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isUpper(char c) { return c >= 'A' && c <= 'Z'; }
bool isLower(char c) { return c >= 'a' && c <= 'z'; }

int toInt(std::string_view s) {
  int v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

std::string upperCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// ---- Shapes: which GLSL types a meaning takes (scene/meanings) ---------------------------

Shape shapeOf(UniformRole role) { return meaningOf(role).shape; }

bool fits(Shape shape, InputType type) {
  switch (shape) {
    case Shape::Mat4:
      return type == InputType::Mat4;
    case Shape::Mat3:
      return type == InputType::Mat3 || type == InputType::Mat4;
    case Shape::Vector:
      return type == InputType::Vec2 || type == InputType::Vec3 || type == InputType::Vec4;
    case Shape::Scalar:
      return type == InputType::Float || type == InputType::Int || type == InputType::Bool;
    case Shape::Sampler2D:
      return type == InputType::Sampler2D;
    case Shape::SamplerCube:
      return type == InputType::SamplerCube;
    case Shape::USampler2D:
    case Shape::ShadowArray:
      return type == InputType::OtherSampler;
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
    case Shape::Scalar:
      return "a float, int or bool";
    case Shape::Sampler2D:
      return "a sampler2D";
    case Shape::SamplerCube:
      return "a samplerCube";
    case Shape::USampler2D:
      return "a usampler2D";
    case Shape::ShadowArray:
      return "a sampler2DArrayShadow";
  }
  return "?";
}

bool isMatrix(InputType t) { return t == InputType::Mat3 || t == InputType::Mat4; }
bool isSampler(InputType t) {
  return t == InputType::Sampler2D || t == InputType::SamplerCube || t == InputType::OtherSampler;
}

// ---- Attributes as RM.txt names them (uniforms: scene/meanings) ------------------------------

struct AttributeMeaningName {
  const char* name;
  AttributeRole role;
};
constexpr AttributeMeaningName kAttributeMeanings[] = {
    {"POSITION", AttributeRole::Position}, {"UV", AttributeRole::Uv},
    {"NORMAL", AttributeRole::Normal},     {"BINORMAL", AttributeRole::Binormal},
    {"TANGENT", AttributeRole::Tangent},   {"NONE", AttributeRole::Unknown},
};

// ---- Exact attribute names ------------------------------------------------------------------

constexpr std::pair<const char*, AttributeRole> kExactAttributes[] = {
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

// u_texture<k>, u_s_texture<k>, u_texture and u_s_texture (k = 0): the object's k-th texture.
std::optional<int> exactTextureIndex(std::string_view name) {
  if (name == "u_texture" || name == "u_s_texture") return 0;
  for (std::string_view prefix : {std::string_view("u_texture"), std::string_view("u_s_texture")}) {
    if (name.size() <= prefix.size() || name.substr(0, prefix.size()) != prefix) continue;
    std::string_view digits = name.substr(prefix.size());
    if (digits.size() > 3 || !std::all_of(digits.begin(), digits.end(), isDigit)) continue;
    return toInt(digits);
  }
  return std::nullopt;
}

// ---- Words ------------------------------------------------------------------------------------

// "u_light[2].color": base "u_light", element 2, member "color".
struct NameParts {
  std::string base;
  int element = -1;
  std::string member;
};

NameParts splitMember(std::string_view name) {
  NameParts p;
  const size_t open = name.find('[');
  const size_t dot = name.find('.');
  if (open == std::string_view::npos || dot == std::string_view::npos || dot < open) {
    p.base = std::string(name);
    return p;
  }
  p.base = std::string(name.substr(0, open));
  const size_t close = name.find(']', open);
  if (close != std::string_view::npos) p.element = toInt(name.substr(open + 1, close - open - 1));
  p.member = std::string(name.substr(dot + 1));
  return p;
}

class Words {
 public:
  explicit Words(std::vector<std::string> words) : words_(std::move(words)) {}
  bool has(std::initializer_list<const char*> any) const {
    for (const std::string& w : words_)
      for (const char* a : any)
        if (w == a) return true;
    return false;
  }
  bool hasPrefix(std::initializer_list<const char*> any) const {
    for (const std::string& w : words_)
      for (const char* a : any)
        if (w.rfind(a, 0) == 0) return true;
    return false;
  }
  const std::vector<std::string>& all() const { return words_; }

 private:
  std::vector<std::string> words_;
};

// The words of a name without its array indices, a prefix word (u_, a_, m_, g_) and digits.
Words meaningfulWords(std::string_view name) {
  std::vector<std::string> words = nameWords(withoutIndices(name));
  std::erase_if(words, [](const std::string& w) { return isDigit(w[0]); });
  static const std::set<std::string> prefixes = {"u", "a", "m", "g", "in", "attr", "uniform"};
  if (words.size() > 1 && prefixes.count(words[0])) words.erase(words.begin());
  return Words(std::move(words));
}

// The trailing number of a name, if it ends in one: "text2" -> 2, "uTextureCube0" -> 0.
std::optional<int> trailingNumber(std::string_view name) {
  size_t digits = 0;
  while (digits < name.size() && digits < 3 && isDigit(name[name.size() - 1 - digits])) ++digits;
  if (digits == 0 || digits == name.size()) return std::nullopt;
  return toInt(name.substr(name.size() - digits));
}

// The name without a trailing number: the stem that groups numbered samplers.
std::string stemOf(std::string_view name) {
  while (!name.empty() && isDigit(name.back())) name.remove_suffix(1);
  return upperCase(name);
}

bool isShadowInput(const Words& w) {
  return w.has({"shadow", "shadowmap", "lightspace", "depthmap"}) ||
         (w.has({"light"}) && w.has({"space"}));
}

// ---- Matrices by words ---------------------------------------------------------------------

// The factors of a transform a word names: 'W' world, 'V' view, 'P' projection.
std::string matrixFactors(const std::string& word) {
  static const std::map<std::string, std::string> kWords = {{"world", "W"},
                                                            {"model", "W"},
                                                            {"mdl", "W"},
                                                            {"object", "W"},
                                                            {"obj", "W"},
                                                            {"w", "W"},
                                                            {"m", "W"},
                                                            {"view", "V"},
                                                            {"v", "V"},
                                                            {"camera", "V"},
                                                            {"cam", "V"},
                                                            {"look", "V"},
                                                            {"lookat", "V"},
                                                            {"eye", "V"},
                                                            {"projection", "P"},
                                                            {"proj", "P"},
                                                            {"p", "P"},
                                                            {"perspective", "P"},
                                                            {"persp", "P"},
                                                            {"modelview", "WV"},
                                                            {"worldview", "WV"},
                                                            {"viewproj", "VP"},
                                                            {"viewprojection", "VP"},
                                                            {"modelviewprojection", "WVP"},
                                                            {"worldviewprojection", "WVP"},
                                                            {"modelviewproj", "WVP"},
                                                            {"worldviewproj", "WVP"}};
  if (auto it = kWords.find(word); it != kWords.end()) return it->second;
  // Initials run together: mvp, wvp, mv, vp, pvm.
  if (word.size() >= 2 && word.size() <= 3) {
    std::string out;
    for (char c : word) {
      const char f = c == 'm' || c == 'w' ? 'W' : c == 'v' ? 'V' : c == 'p' ? 'P' : 0;
      if (f == 0 || out.find(f) != std::string::npos) return {};
      out += f;
    }
    return out;
  }
  return {};
}

struct Guess {
  UniformRole role = UniformRole::Unknown;
  std::string why;  // why nothing was decided (empty: the words name nothing known)
  bool unsupported = false;
};

std::string factorsOf(const Words& w) {
  std::string factors;
  for (const std::string& word : w.all())
    for (char f : matrixFactors(word))
      if (factors.find(f) == std::string::npos) factors += f;
  return factors;
}

Guess matrixByWords(const Words& w) {
  if (w.has({"normal", "norm", "nrm", "normalmatrix", "normalmat"}))
    return {UniformRole::NormalMatrix, {}};
  if (w.has({"bias", "biased", "texture", "tex", "uv"}) && (isShadowInput(w) || w.has({"light"})))
    return {UniformRole::Unknown,
            "a shadow map's transform into texture space: the engine gives "
            "LIGHT_SPACE_MATRIX, into clip space",
            true};
  if (isShadowInput(w) || w.has({"light"})) {
    // The light's projection times its view: what the words say, or a light's matrix alone.
    const std::string factors = factorsOf(w);
    const bool viewProjection = factors.size() == 2 && factors.find('W') == std::string::npos;
    const bool plain = factors.empty() || (factors == "W" && !w.has({"model", "world"}));
    if (viewProjection || plain) return {UniformRole::LightSpaceMatrix, {}};
    return {UniformRole::Unknown,
            "a light's transform other than its projection times its view: the engine gives "
            "LIGHT_SPACE_MATRIX",
            true};
  }
  if (w.has(
          {"inverse", "inv", "prev", "previous", "old", "last", "bone", "bones", "texture", "tex"}))
    return {UniformRole::Unknown, "no transform the engine computes"};
  if (w.has({"transform", "xform", "trans", "matrix", "mat"}) && w.all().size() == 1)
    return {UniformRole::Unknown, "ambiguous: it could be WORLD or WORLD_VIEW_PROJECTION"};
  const std::string factors = factorsOf(w);
  const bool world = factors.find('W') != std::string::npos;
  const bool view = factors.find('V') != std::string::npos;
  const bool projection = factors.find('P') != std::string::npos;
  if (world && view && projection) return {UniformRole::WorldViewProjection, {}};
  if (world && view) return {UniformRole::WorldView, {}};
  if (view && projection) return {UniformRole::ViewProjection, {}};
  if (world && projection)
    return {UniformRole::Unknown, "ambiguous: world and projection without view"};
  if (world) return {UniformRole::World, {}};
  if (view) return {UniformRole::View, {}};
  if (projection) return {UniformRole::Projection, {}};
  return {};
}

// ---- Values by words -----------------------------------------------------------------------

bool isScalar(InputType t) {
  return t == InputType::Float || t == InputType::Int || t == InputType::Bool;
}

Guess lightFieldByWords(const Words& w, InputType type, bool perLight) {
  const bool vector = !isScalar(type);
  if (w.has({"ambient", "amb"}))
    return {vector ? UniformRole::AmbientColor : UniformRole::AmbientWeight, {}};
  if (w.has({"num", "count", "number", "nb", "nr", "amount", "total", "n"}) && !vector)
    return {UniformRole::NumLights, {}};
  if (w.has({"isdirection", "isdirectional", "directional", "isdir"}) ||
      (w.has({"is"}) && w.has({"dir", "direction", "directional"})))
    return {UniformRole::LightIsDirectional, {}};
  if (w.has({"type", "kind", "mode"})) return {UniformRole::LightType, {}};
  if (w.hasPrefix({"att"}) || w.has({"constant", "linear", "quadratic", "falloff"}))
    return {UniformRole::Unknown,
            "attenuation is not part of the lesson's lighting model (use RANGE)", true};
  if (w.has({"spot", "cone"})) {
    if (w.has({"cos", "cutoff", "angle", "angles", "cosine"}))
      return {UniformRole::LightSpotCos, {}};
    if (w.has({"dir", "direction"})) return {UniformRole::LightSpotDirection, {}};
  }
  if (w.has({"range", "radius", "reach", "distance"}) && !vector)
    return {UniformRole::LightRange, {}};
  if (w.has({"specular", "spec"}) && vector) return {UniformRole::LightSpecularColor, {}};
  if (w.has({"color", "colour", "col", "diffuse", "diff", "rgb", "intensity"}) && vector)
    return {UniformRole::LightColor, {}};
  if (w.has({"posdir", "pd"}) || (w.has({"pos", "position"}) && w.has({"dir", "direction"})))
    return {UniformRole::LightPosDir, {}};
  if (w.has({"pos", "position", "location", "loc", "p"}) && vector)
    return {perLight ? UniformRole::LightPosDir : UniformRole::LightPosition, {}};
  if (w.has({"dir", "direction", "vector", "vec"}) && vector) return {UniformRole::LightPosDir, {}};
  return {UniformRole::Unknown, "a light field the engine does not know"};
}

Guess valueByWords(const Words& w, InputType type, bool perLight) {
  const bool vector = !isScalar(type);
  if (w.has({"fog"})) {
    if (w.has({"color", "colour", "col", "clr", "rgb"}) || (vector && w.all().size() == 1))
      return {UniformRole::FogColor, {}};
    if (w.has({"start", "begin", "near", "min", "from"})) return {UniformRole::FogStart, {}};
    if (w.has({"range", "length", "len", "dist", "distance", "size"}))
      return {UniformRole::FogRange, {}};
    if (w.has({"end", "far", "max", "stop", "to"})) return {UniformRole::FogEnd, {}};
    if (w.has({"density", "exp", "exp2"}))
      return {UniformRole::Unknown, "the engine's fog is linear (START, RANGE), not exponential",
              true};
    return {UniformRole::Unknown, "ambiguous: a fog value, but which one"};
  }
  if (perLight || w.has({"light", "lights", "lamp", "lamps", "lgt"}))
    return lightFieldByWords(w, type, perLight);
  if (w.has({"ambient", "amb"}))
    return {vector ? UniformRole::AmbientColor : UniformRole::AmbientWeight, {}};
  if (vector && !w.has({"dir", "direction", "forward", "up", "right"}) &&
      (w.has({"eye", "camera", "viewer", "observer"}) ||
       (w.has({"cam", "view"}) &&
        w.has({"pos", "position", "loc", "location", "p", "w", "world"}))))
    return {UniformRole::CameraPosition, {}};
  if (!vector) {
    if (w.has({"time", "timer", "elapsed", "seconds", "sec", "clock"}))
      return {UniformRole::Time, {}};
    if (w.has({"tiling", "tile", "tiles", "tilingfactor", "repeat"}) ||
        (w.has({"uv"}) && w.has({"scale"})))
      return {UniformRole::Tiling, {}};
    if (w.has({"shininess", "shine", "shiny", "gloss", "glossiness", "exponent", "specpower"}) ||
        (w.has({"power"}) && !w.has({"fire"})))
      return {UniformRole::SpecularPower, {}};
    if (w.has({"refraction", "refract", "ior", "eta"})) return {UniformRole::RefractionIndex, {}};
    if (w.has({"reflectivity", "reflectance", "reflection", "reflect", "refl"}))
      return {UniformRole::Reflectivity, {}};
    if (w.has({"dmax"}) || (w.has({"d", "displacement", "disp"}) && w.has({"max"})))
      return {UniformRole::FireDmax, {}};
  }
  return {};
}

// An effect pass's values: its step, size, OtherData and depth of field's four numbers.
Guess effectValueByWords(const Words& w, InputType type) {
  if (!isScalar(type)) {
    if (w.has({"resolution", "res", "viewport", "dimensions", "dimension"}) ||
        (w.has({"screen", "frame", "target", "texture", "tex"}) && w.has({"size"})))
      return {UniformRole::EffectResolution, {}};
    if (w.has({"step", "steps", "offset", "offsets", "delta", "texel", "pixel", "blur"}))
      return {UniformRole::EffectStep, {}};
    return {};
  }
  if (w.has({"near", "znear"})) return {UniformRole::EffectNear, {}};
  if (w.has({"far", "zfar"})) return {UniformRole::EffectFar, {}};
  if (w.has({"fade", "falloff", "transition"})) return {UniformRole::EffectFade, {}};
  if (w.has({"clarity", "focus", "focal", "sharp", "sharpness"}))
    return {UniformRole::EffectClarity, {}};
  if (w.has({"limit", "threshold", "cutoff", "mix", "offset", "step", "amount", "strength",
             "intensity", "factor", "data", "param", "params", "weight", "power", "exposure",
             "level", "scale", "radius", "k", "value"}))
    return {UniformRole::EffectData, {}};
  return {};
}

AttributeRole attributeByWords(const Words& w, std::string& why) {
  std::set<AttributeRole> found;
  for (const std::string& word : w.all()) {
    if (word == "pos" || word == "position" || word == "posl" || word == "vertex" ||
        word == "vert" || word == "p" || word == "xyz")
      found.insert(AttributeRole::Position);
    else if (word.rfind("uv", 0) == 0 || word == "texcoord" || word == "texcoords" ||
             word == "tc" || word == "st" || word == "coord" || word == "coords")
      found.insert(AttributeRole::Uv);
    else if (word == "normal" || word == "norm" || word == "norml" || word == "n" || word == "nrm")
      found.insert(AttributeRole::Normal);
    else if (word == "binormal" || word == "binorm" || word == "bitangent" || word == "bitan" ||
             word == "btg" || word == "b")
      found.insert(AttributeRole::Binormal);
    else if (word == "tangent" || word == "tgt" || word == "tan" || word == "t")
      found.insert(AttributeRole::Tangent);
    else if (word == "color" || word == "colour" || word == "col" || word == "rgb" ||
             word == "rgba")
      found.insert(AttributeRole::VertexColor);
  }
  // "texcoord" as two words: tex + coord.
  if (found.count(AttributeRole::Uv) && w.has({"tex", "texture"}))
    found.erase(AttributeRole::Tangent);
  if (found.size() == 1) return *found.begin();
  if (found.size() > 1) why = "ambiguous: its words name more than one vertex field";
  return AttributeRole::Unknown;
}

bool matters(const UniformBinding& b) {
  if (isMatrix(b.input.type) || isSampler(b.input.type)) return true;
  const Words w = meaningfulWords(b.input.name);
  return b.element >= 0 || w.has({"light", "lights", "lamp", "lgt"});
}

}  // namespace

bool isLightField(UniformRole r) {
  return r != UniformRole::Unknown && meaningOf(r).scope == Scope::Light;
}

std::string withoutIndices(std::string_view name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '[') {
      const size_t close = name.find(']', i);
      if (close == std::string_view::npos) break;
      i = close;
      continue;
    }
    out += name[i];
  }
  return out;
}

std::vector<std::string> nameWords(std::string_view name) {
  std::vector<std::string> words;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) words.push_back(current);
    current.clear();
  };
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (!isDigit(c) && !isUpper(c) && !isLower(c)) {
      flush();
      continue;
    }
    if (!current.empty()) {
      const char prev = name[i - 1];
      const bool next_lower = i + 1 < name.size() && isLower(name[i + 1]);
      if (isDigit(c) != isDigit(prev) || (isUpper(c) && isLower(prev)) ||
          (isUpper(c) && isUpper(prev) && next_lower))
        flush();
    }
    current += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  flush();
  return words;
}

namespace {

const ExplicitBinding* explicitFor(std::span<const ExplicitBinding> lines, const ShaderInput& in,
                                   bool attribute) {
  const std::string plain = withoutIndices(in.name);
  for (const ExplicitBinding& e : lines)
    if (e.attribute == attribute && (e.name == in.name || withoutIndices(e.name) == plain))
      return &e;
  return nullptr;
}

AttributeBinding bindAttribute(const ShaderInput& in, const ExplicitBinding* line) {
  AttributeBinding b;
  b.input = in;
  if (line) {
    b.role = parseMeaning(line->meaning, true).value_or(ParsedMeaning{}).attribute;
    b.rule = BindRule::Explicit;
  } else if (auto k = std::find_if(std::begin(kExactAttributes), std::end(kExactAttributes),
                                   [&](const auto& x) { return in.name == x.first; });
             k != std::end(kExactAttributes)) {
    b.role = k->second;
    b.rule = BindRule::Exact;
  } else {
    b.role = attributeByWords(meaningfulWords(in.name), b.why);
    b.rule = BindRule::Words;
    if (b.role == AttributeRole::VertexColor) b.why = "meshes carry no vertex colours";
    if (b.role == AttributeRole::Unknown || b.role == AttributeRole::VertexColor)
      b.rule = BindRule::Unset;
  }
  return b;
}

// A uniform an RM.txt line names: its meaning, if its type takes it.
const char* notTakenWhy(ShaderKind kind) {
  return kind == ShaderKind::Effect ? "an effect pass draws no object and has no lights"
                                    : "a post effect pass's meaning: only EM.txt shaders take it";
}

UniformBinding bindExplicit(UniformBinding b, const ExplicitBinding& line, ShaderKind kind) {
  const ParsedMeaning m = parseMeaning(line.meaning, false).value_or(ParsedMeaning{});
  b.role = m.uniform;
  b.index = m.index;
  b.rule = BindRule::Explicit;
  const char* file = kind == ShaderKind::Effect ? "EM.txt" : "RM.txt";
  if (b.role == UniformRole::Unknown) {
    b.why = std::string(file) + " says NONE";
  } else if (!takesMeaning(kind, b.role)) {
    b.why = std::string(file) + " binds it to " + meaningName(b.role, b.index) + ": " +
            notTakenWhy(kind);
    b.role = UniformRole::Unknown;
    b.rule = BindRule::Unset;
    b.matters = true;
  } else if (!fits(shapeOf(b.role), b.input.type)) {
    b.why = std::string(file) + " binds it to " + meaningName(b.role, b.index) + ", which takes " +
            shapeName(shapeOf(b.role)) + ", but it is a " + typeName(b.input.type);
    b.role = UniformRole::Unknown;
    b.rule = BindRule::Unset;
    b.matters = true;
  }
  return b;
}

// A uniform that is not a sampler: by its exact name, else by its words and type.
UniformBinding bindValue(UniformBinding b, ShaderKind kind) {
  const ShaderInput& in = b.input;
  Guess g;
  if (const Meaning* exact = meaningByAlias(in.name); exact && takesMeaning(kind, exact->role)) {
    g.role = exact->role;
    b.rule = BindRule::Exact;
  } else {
    const NameParts parts = splitMember(in.name);
    const Words w = meaningfulWords(b.element >= 0 ? parts.base + "_" + parts.member : in.name);
    if (kind == ShaderKind::Effect && !isMatrix(in.type)) g = effectValueByWords(w, in.type);
    if (g.role == UniformRole::Unknown)
      g = isMatrix(in.type) ? matrixByWords(w)
                            : valueByWords(w, in.type, b.element >= 0 || in.size > 1);
    // Matrix words on a vector: say what it reads as, for the message below.
    if (!isMatrix(in.type) && g.role == UniformRole::Unknown && g.why.empty()) g = matrixByWords(w);
    b.rule = BindRule::Words;
  }
  if (g.role != UniformRole::Unknown && !takesMeaning(kind, g.role))
    g = {UniformRole::Unknown, "read as " + meaningName(g.role) + ": " + notTakenWhy(kind)};
  if (g.role == UniformRole::Unknown) {
    b.why = g.why.empty() ? "its words name nothing the engine sets" : g.why;
    b.unsupported = g.unsupported;
    b.rule = BindRule::Unset;
  } else if (!fits(shapeOf(g.role), in.type) ||
             (in.size > 1 && !isLightField(g.role) && g.role != UniformRole::LightPosition &&
              !takesArray(g.role))) {
    b.why = "read as " + meaningName(g.role) + ", which takes " + shapeName(shapeOf(g.role)) +
            (isLightField(g.role) ? " (or an array of them)" : "") + ", but it is a " +
            typeName(in.type) + (in.size > 1 ? " array" : "");
    g.role = UniformRole::Unknown;
    b.rule = BindRule::Unset;
    b.matters = true;
  }
  b.role = g.role;
  if (b.rule == BindRule::Unset) b.matters = b.matters || matters(b);
  return b;
}

// The samplers of one kind, in declaration order, not settled by RM.txt: numbered names are the
// object's texture (or cube) k, 1-based where the numbers of one stem run 1..n, no other
// sampler holds 0 and the first declared is numbered (a blend map declared before u_Texture1..3
// is texture 0; a normal map after a lone u_Texture1 is texture 1); the rest take those left.
void bindSamplers(std::vector<UniformBinding>& samplers, InputType kind) {
  const UniformRole role =
      kind == InputType::Sampler2D ? UniformRole::Texture : UniformRole::CubeTexture;
  std::map<std::string, std::set<int>> numbersByStem;
  std::optional<bool> firstIsNumbered;
  std::set<int> claimed;
  auto undecided = [&](const UniformBinding& b) {
    return b.input.type == kind && b.rule == BindRule::Unset && b.why.empty();
  };
  for (UniformBinding& b : samplers) {
    if (b.input.type != kind || b.rule == BindRule::Exact) continue;  // the engine's own
    if (b.rule == BindRule::Explicit) {
      if (b.role == role) claimed.insert(b.index);
      continue;
    }
    if (kind == InputType::Sampler2D) {
      if (auto k = exactTextureIndex(b.input.name)) {
        b.role = role;
        b.index = *k;
        b.rule = BindRule::Exact;
        claimed.insert(*k);
        continue;
      }
      if (const Meaning* m = meaningByAlias(b.input.name);
          m && m->role == UniformRole::ShadowMap) {
        b.role = m->role;
        b.rule = BindRule::Exact;
        continue;
      }
      if (isShadowInput(meaningfulWords(b.input.name))) {
        b.role = UniformRole::ShadowMap;
        b.rule = BindRule::Words;
        continue;
      }
    } else if (const Meaning* m = meaningByAlias(b.input.name); m && m->role == role) {
      b.role = role;
      b.rule = BindRule::Exact;
      claimed.insert(0);
      continue;
    }
    const auto k = trailingNumber(b.input.name);
    if (!firstIsNumbered) firstIsNumbered = k.has_value();
    if (k) numbersByStem[stemOf(b.input.name)].insert(*k);
  }
  const bool zeroTaken = claimed.count(0) > 0;
  for (UniformBinding& b : samplers) {
    const auto k = trailingNumber(b.input.name);
    if (!undecided(b) || !k) continue;
    const std::set<int>& numbers = numbersByStem[stemOf(b.input.name)];
    const bool oneBased = firstIsNumbered.value_or(false) && !zeroTaken && *numbers.begin() == 1 &&
                          *numbers.rbegin() == static_cast<int>(numbers.size());
    b.role = role;
    b.index = oneBased ? *k - 1 : *k;
    b.rule = BindRule::Words;
    if (oneBased) b.why = "numbered from 1";
    claimed.insert(b.index);
  }
  int next = 0;
  for (UniformBinding& b : samplers) {
    if (!undecided(b)) continue;
    while (claimed.count(next)) ++next;
    b.role = role;
    b.index = next;
    b.rule = BindRule::Order;
    claimed.insert(next);
  }
}

// An effect shader's samplers in declaration order, not settled by EM.txt: numbered names are
// the pass's input k (from 1 where the numbers of one stem run 1..n and no input 0 is named), a
// sampler array the inputs from the first free one, names that say depth, blur or colour the
// pass's first input of that kind, the rest the inputs left, in order.
void bindEffectSamplers(std::vector<UniformBinding>& samplers) {
  std::map<std::string, std::set<int>> numbersByStem;
  std::set<int> claimed;
  auto undecided = [](const UniformBinding& b) {
    return b.input.type == InputType::Sampler2D && b.rule == BindRule::Unset && b.why.empty();
  };
  for (UniformBinding& b : samplers) {
    if (b.rule == BindRule::Explicit && b.role == UniformRole::EffectInput)
      claimed.insert(b.index);
    if (!undecided(b)) continue;
    if (auto k = exactTextureIndex(b.input.name)) {
      b.role = UniformRole::EffectInput;
      b.index = *k;
      b.rule = BindRule::Exact;
      claimed.insert(*k);
    } else if (auto n = trailingNumber(b.input.name)) {
      numbersByStem[stemOf(b.input.name)].insert(*n);
    }
  }
  const bool zeroTaken = claimed.count(0) > 0;
  for (UniformBinding& b : samplers) {
    const auto k = trailingNumber(b.input.name);
    if (!undecided(b) || !k) continue;
    const std::set<int>& numbers = numbersByStem[stemOf(b.input.name)];
    const bool oneBased = !zeroTaken && *numbers.begin() == 1 &&
                          *numbers.rbegin() == static_cast<int>(numbers.size());
    b.role = UniformRole::EffectInput;
    b.index = oneBased ? *k - 1 : *k;
    b.rule = BindRule::Words;
    if (oneBased) b.why = "numbered from 1";
    claimed.insert(b.index);
  }
  for (UniformBinding& b : samplers) {
    if (!undecided(b)) continue;
    const Words w = meaningfulWords(b.input.name);
    if (w.has({"depth", "z", "zbuffer", "zbuf", "depthmap"}))
      b.role = UniformRole::EffectDepth;
    else if (w.has({"blur", "blurred", "bloom", "glow", "bright", "highlights", "blurry"}))
      b.role = UniformRole::EffectBlur;
    else if (w.has({"color", "colour", "col", "scene", "original", "orig", "source", "src",
                    "image", "screen", "frame", "base", "main", "diffuse"}))
      b.role = UniformRole::EffectColor;
    if (b.role != UniformRole::Unknown) b.rule = BindRule::Words;
  }
  int next = 0;
  for (UniformBinding& b : samplers) {
    if (!undecided(b)) continue;
    while (claimed.count(next)) ++next;
    b.role = UniformRole::EffectInput;
    b.index = next;
    b.rule = BindRule::Order;
    for (int i = 0; i < std::max(b.input.size, 1); ++i) claimed.insert(next + i);
  }
}

}  // namespace

bool isEffectMeaning(UniformRole role) {
  return role != UniformRole::Unknown && meaningOf(role).scope == Scope::Effect;
}

bool takesMeaning(ShaderKind kind, UniformRole role) {
  if (role == UniformRole::Unknown) return true;
  const Meaning& m = meaningOf(role);
  if (kind == ShaderKind::Scene) return m.scope != Scope::Effect;
  if (m.engineOnly) return m.scope == Scope::Effect;  // the engine's own effect shaders'
  return m.scope == Scope::Frame || m.scope == Scope::Pass || m.scope == Scope::Effect;
}

ShaderBindings bindShaderInputs(std::span<const ShaderInput> uniforms,
                                std::span<const ShaderInput> attributes,
                                std::span<const ExplicitBinding> explicitBindings,
                                ShaderKind kind) {
  ShaderBindings out;
  for (const ShaderInput& in : attributes)
    out.attributes.push_back(bindAttribute(in, explicitFor(explicitBindings, in, true)));

  // Values first; samplers after, as their numbering depends on one another.
  std::vector<UniformBinding> samplers;
  for (const ShaderInput& in : uniforms) {
    UniformBinding b;
    b.input = in;
    b.element = splitMember(in.name).element;
    if (const ExplicitBinding* line = explicitFor(explicitBindings, in, false))
      b = bindExplicit(std::move(b), *line, kind);
    else if (!isSampler(in.type))
      b = bindValue(std::move(b), kind);
    (isSampler(in.type) ? samplers : out.uniforms).push_back(std::move(b));
  }
  std::stable_sort(samplers.begin(), samplers.end(),
                   [](const UniformBinding& a, const UniformBinding& b) {
                     return a.input.declared < b.input.declared;
                   });
  if (kind == ShaderKind::Effect) {
    bindEffectSamplers(samplers);
  } else {
    for (UniformBinding& b : samplers)
      if (const Meaning* m = meaningByAlias(b.input.name);
          m && m->engineOnly && isSamplerShape(m->shape) && b.rule == BindRule::Unset) {
        b.role = m->role;
        b.rule = BindRule::Exact;
      }
    bindSamplers(samplers, InputType::Sampler2D);
    bindSamplers(samplers, InputType::SamplerCube);
  }
  for (UniformBinding& b : samplers) {
    if (b.rule == BindRule::Unset && b.why.empty()) {
      b.why = kind == ShaderKind::Effect
                  ? "an effect pass reads framebuffer textures (2D) only: it reads a blank texture"
                  : "the engine has no texture of this kind: it reads a blank texture";
      b.unsupported = true;
    }
    out.uniforms.push_back(std::move(b));
  }
  return out;
}

std::optional<ParsedMeaning> parseMeaning(std::string_view text, bool attribute) {
  std::string t = upperCase(text);
  std::replace(t.begin(), t.end(), ' ', '_');
  std::replace(t.begin(), t.end(), '\t', '_');
  while (t.find("__") != std::string::npos) t.erase(t.find("__"), 1);
  ParsedMeaning m;
  if (attribute) {
    for (const AttributeMeaningName& a : kAttributeMeanings)
      if (t == a.name) {
        m.attribute = a.role;
        return m;
      }
    return std::nullopt;
  }
  // TEXTURE k, CUBE_TEXTURE k (k may be run on: TEXTURE2).
  size_t digits = 0;
  while (digits < t.size() && isDigit(t[t.size() - 1 - digits])) ++digits;
  std::string word = t.substr(0, t.size() - digits);
  if (!word.empty() && word.back() == '_') word.pop_back();
  for (const Meaning& u : meanings()) {
    if (u.engineOnly) continue;
    if (digits == 0 && t == u.name) {
      m.uniform = u.role;
      return m;
    }
    if (digits > 0 && digits <= 3 && takesIndex(u.role) && word == u.name) {
      m.uniform = u.role;
      m.index = toInt(std::string_view(t).substr(t.size() - digits));
      return m;
    }
  }
  if (t == "NONE") return m;
  return std::nullopt;
}

std::string meaningList(bool attribute, ShaderKind kind) {
  std::string out;
  if (attribute) {
    for (const AttributeMeaningName& a : kAttributeMeanings)
      out += (out.empty() ? "" : ", ") + std::string(a.name);
    return out;
  }
  for (const Meaning& u : meanings()) {
    if (u.engineOnly || !takesMeaning(kind, u.role)) continue;
    out += (out.empty() ? "" : ", ") + std::string(u.name);
    if (takesIndex(u.role)) out += " k";
  }
  return out + ", NONE";
}

std::string meaningName(UniformRole role, int index) {
  if (role == UniformRole::Unknown) return "unset";
  std::string name = meaningOf(role).name;
  if (takesIndex(role)) name += " " + std::to_string(index);
  return name;
}

std::string meaningName(AttributeRole role) {
  if (role == AttributeRole::VertexColor) return "unset (vertex colour)";
  for (const AttributeMeaningName& a : kAttributeMeanings)
    if (a.role == role) return role == AttributeRole::Unknown ? "unset" : a.name;
  return "?";
}

const char* ruleName(BindRule rule) {
  switch (rule) {
    case BindRule::Exact:
      return "exact";
    case BindRule::Words:
      return "by words";
    case BindRule::Order:
      return "by order";
    case BindRule::Explicit:
      return "explicit";
    case BindRule::Unset:
      return "unset";
  }
  return "?";
}

const char* typeName(InputType type) {
  switch (type) {
    case InputType::Float:
      return "float";
    case InputType::Int:
      return "int";
    case InputType::Bool:
      return "bool";
    case InputType::Vec2:
      return "vec2";
    case InputType::Vec3:
      return "vec3";
    case InputType::Vec4:
      return "vec4";
    case InputType::Mat3:
      return "mat3";
    case InputType::Mat4:
      return "mat4";
    case InputType::Sampler2D:
      return "sampler2D";
    case InputType::SamplerCube:
      return "samplerCube";
    case InputType::OtherSampler:
      return "sampler";
    case InputType::Other:
      return "other";
  }
  return "?";
}

}  // namespace phong
