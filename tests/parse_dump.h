// Every field of a parsed RM.txt, SM.txt or EM.txt and every diagnostic, one "key = value" line
// each, so that two readings can be compared whole (keys_test.cpp).
#pragma once

#include <array>
#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/em.h"
#include "formats/rm.h"
#include "formats/sm.h"

namespace phong::test {

inline std::string quote(std::string_view s) {
  std::string r = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      r += '\\';
      r += char(c);
    } else if (c >= 0x20 && c < 0x7f) {
      r += char(c);
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      r += b;
    }
  }
  return r + '"';
}

inline std::string num(float f) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", f);  // exact: 9 digits round-trip a float
  return b;
}

inline std::string idx(const std::string& k, size_t i) { return k + "[" + std::to_string(i) + "]"; }

// Enum names of our own, so that a renamed name function does not read as a change.
inline const char* name(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Note:
      return "note";
  }
  return "?";
}
inline const char* name(Purpose p) {
  switch (p) {
    case Purpose::General:
      return "General";
    case Purpose::Terrain:
      return "Terrain";
    case Purpose::Skybox:
      return "Skybox";
    case Purpose::Fire:
      return "Fire";
  }
  return "?";
}
inline const char* name(Wrap w) {
  switch (w) {
    case Wrap::Repeat:
      return "Repeat";
    case Wrap::Clamp:
      return "Clamp";
    case Wrap::Mirror:
      return "Mirror";
  }
  return "?";
}
inline const char* name(Filter f) {
  switch (f) {
    case Filter::Nearest:
      return "Nearest";
    case Filter::Linear:
      return "Linear";
    case Filter::NearestMipmapNearest:
      return "NearestMipmapNearest";
    case Filter::LinearMipmapNearest:
      return "LinearMipmapNearest";
    case Filter::NearestMipmapLinear:
      return "NearestMipmapLinear";
    case Filter::LinearMipmapLinear:
      return "LinearMipmapLinear";
  }
  return "?";
}
inline const char* name(CubeLayout l) {
  switch (l) {
    case CubeLayout::Single:
      return "Single";
    case CubeLayout::SixFiles:
      return "SixFiles";
    case CubeLayout::NamedFaces:
      return "NamedFaces";
  }
  return "?";
}
inline const char* name(LightType t) {
  switch (t) {
    case LightType::Directional:
      return "Directional";
    case LightType::Point:
      return "Point";
    case LightType::Spot:
      return "Spot";
  }
  return "?";
}
inline const char* name(Motion m) {
  switch (m) {
    case Motion::None:
      return "None";
    case Motion::Circle:
      return "Circle";
  }
  return "?";
}
inline const char* name(InputKind k) {
  switch (k) {
    case InputKind::None:
      return "None";
    case InputKind::Colour:
      return "Colour";
    case InputKind::Depth:
      return "Depth";
  }
  return "?";
}

// Writes one "key = value" line per field; put() is overloaded on every type of the results.
struct Dump {
  std::string out;

  void raw(const std::string& k, std::string_view v) {
    out += k;
    out += " = ";
    out += v;
    out += '\n';
  }
  void put(const std::string& k, bool b) { raw(k, b ? "true" : "false"); }
  void put(const std::string& k, int n) { raw(k, std::to_string(n)); }
  void put(const std::string& k, size_t n) { raw(k, std::to_string(n)); }
  void put(const std::string& k, float f) { raw(k, num(f)); }
  void put(const std::string& k, const std::string& s) { raw(k, quote(s)); }
  template <class E>
  requires std::is_enum_v<E>
  void put(const std::string& k, E e) { raw(k, name(e)); }
  static std::string at(const Place& p) {
    return std::to_string(p.line) + ":" + std::to_string(p.col) + "+" + std::to_string(p.length);
  }
  void put(const std::string& k, const Place& p) { raw(k, at(p)); }
  void put(const std::string& k, const glm::vec3& v) {
    raw(k, num(v.x) + " " + num(v.y) + " " + num(v.z));
  }
  void put(const std::string& k, const glm::vec4& v) {
    raw(k, num(v.x) + " " + num(v.y) + " " + num(v.z) + " " + num(v.w));
  }
  void put(const std::string& k, const PathRef& p) { raw(k, quote(p.path) + " @" + at(p.place)); }
  void put(const std::string& k, const IdRef& r) {
    raw(k, std::to_string(r.id) + " @" + at(r.place));
  }
  void put(const std::string& k, const NumberRef& n) { raw(k, num(n.value) + " @" + at(n.place)); }
  template <class T>
  void put(const std::string& k, const std::optional<T>& o) {
    if (o)
      put(k, *o);
    else
      raw(k, "none");
  }
  template <class T>
  void put(const std::string& k, const std::vector<T>& v) {
    put(k + ".size", v.size());
    for (size_t i = 0; i < v.size(); ++i) put(idx(k, i), v[i]);
  }
  template <class T, size_t N>
  void put(const std::string& k, const std::array<T, N>& v) {
    for (size_t i = 0; i < N; ++i) put(idx(k, i), v[i]);
  }
  void put(const std::string& k, const std::map<std::string, float>& m) {
    put(k + ".size", m.size());
    for (const auto& [key, value] : m) put(k + "[" + quote(key) + "]", value);
  }

  void put(const std::string& k, const Diagnostic& d) {
    raw(k, std::string(name(d.severity)) + " " + std::to_string(d.line) + ":" +
               std::to_string(d.col) + "+" + std::to_string(d.length) + " " + quote(d.message));
    put(k + ".file", d.file);
    put(k + ".excerpt", d.excerpt);
    put(k + ".caret", d.caret);
    put(k + ".underline", d.underline);
  }

  // RM.txt
  void put(const std::string& k, const RecordHead& h) {
    put(k + ".id", h.id);
    put(k + ".label", h.label);
    put(k + ".place", h.place);
    put(k + ".purpose", h.purpose);
  }
  void put(const std::string& k, const Sampler& s) {
    put(k + ".wrap", s.wrap);
    put(k + ".minFilter", s.minFilter);
    put(k + ".magFilter", s.magFilter);
  }
  void put(const std::string& k, const BindingLine& b) {
    put(k + ".attribute", b.attribute);
    put(k + ".name", b.name);
    put(k + ".meaning", b.meaning);
    put(k + ".namePlace", b.namePlace);
    put(k + ".meaningPlace", b.meaningPlace);
  }
  void put(const std::string& k, const ModelDesc& m) {
    put(k + ".head", m.head);
    put(k + ".file", m.file);
    put(k + ".heightMap", m.heightMap);
    put(k + ".heightScale", m.heightScale);
    put(k + ".heightOffset", m.heightOffset);
  }
  void put(const std::string& k, const TextureDesc& t) {
    put(k + ".head", t.head);
    put(k + ".file", t.file);
    put(k + ".sampler", t.sampler);
  }
  void put(const std::string& k, const CubeTextureDesc& c) {
    put(k + ".head", c.head);
    put(k + ".layout", c.layout);
    put(k + ".files", c.files);
    put(k + ".sampler", c.sampler);
  }
  void put(const std::string& k, const ShaderDesc& s) {
    put(k + ".head", s.head);
    put(k + ".vs", s.vs);
    put(k + ".fs", s.fs);
    put(k + ".statesListed", s.statesListed);
    put(k + ".states.culling", s.states.culling);
    put(k + ".states.depthTest", s.states.depthTest);
    put(k + ".states.blend", s.states.blend);
    put(k + ".states.alphaTest", s.states.alphaTest);
    put(k + ".statesPlace", s.statesPlace);
    put(k + ".depthTestLine", s.depthTestLine);
    put(k + ".bindings", s.bindings);
  }
  void put(const std::string& k, const HeightMapDesc& h) {
    put(k + ".head", h.head);
    put(k + ".file", h.file);
  }
  void put(const std::string& k, const RmFile& rm) {
    put(k + ".models", rm.models);
    put(k + ".textures", rm.textures);
    put(k + ".cubeTextures", rm.cubeTextures);
    put(k + ".shaders", rm.shaders);
    put(k + ".heightMaps", rm.heightMaps);
  }

  // SM.txt
  void put(const std::string& k, const FogDesc& f) {
    put(k + ".color", f.color);
    put(k + ".start", f.start);
    put(k + ".range", f.range);
    put(k + ".place", f.place);
  }
  void put(const std::string& k, const ObjectDesc& o) {
    put(k + ".head", o.head);
    put(k + ".model", o.model);
    put(k + ".textures", o.textures);
    put(k + ".cubeTextures", o.cubeTextures);
    put(k + ".impliedCube", o.impliedCube);
    put(k + ".shader", o.shader);
    put(k + ".lights", o.lights);
    put(k + ".parameters", o.parameters);
    put(k + ".position", o.position);
    put(k + ".rotation", o.rotation);
    put(k + ".rotationPlace", o.rotationPlace);
    put(k + ".scale", o.scale);
    put(k + ".tiling", o.tiling);
    put(k + ".heightMap", o.heightMap);
    put(k + ".visible", o.visible);
    put(k + ".type", o.type);
    put(k + ".fog", o.fog);
    put(k + ".ambientWeight", o.ambientWeight);
    put(k + ".castShadow", o.castShadow);
    put(k + ".receiveShadow", o.receiveShadow);
  }
  void put(const std::string& k, const LightDesc& l) {
    put(k + ".head", l.head);
    put(k + ".type", l.type);
    put(k + ".posDir", l.posDir);
    put(k + ".color", l.color);
    put(k + ".specularColor", l.specularColor);
    put(k + ".motion", l.motion);
    put(k + ".radius", l.radius);
    put(k + ".speed", l.speed);
    put(k + ".spotDirection", l.spotDirection);
    put(k + ".spotInner", l.spotInner);
    put(k + ".spotOuter", l.spotOuter);
    put(k + ".range", l.range);
    put(k + ".object", l.object);
    put(k + ".shadow", l.shadow);
    put(k + ".shadowSize", l.shadowSize);
    put(k + ".shadowSoftness", l.shadowSoftness);
  }
  void put(const std::string& k, const CameraDesc& c) {
    put(k + ".position", c.position);
    put(k + ".target", c.target);
    put(k + ".up", c.up);
    put(k + ".nearPlane", c.nearPlane);
    put(k + ".farPlane", c.farPlane);
    put(k + ".fovY", c.fovY);
    put(k + ".aspect", c.aspect);
    put(k + ".speed", c.speed);
    put(k + ".rotationSpeed", c.rotationSpeed);
    put(k + ".place", c.place);
    put(k + ".positionPlace", c.positionPlace);
    put(k + ".targetPlace", c.targetPlace);
    put(k + ".upPlace", c.upPlace);
    put(k + ".nearPlace", c.nearPlace);
    put(k + ".farPlace", c.farPlace);
  }
  void put(const std::string& k, const SmFile& sm) {
    put(k + ".objects", sm.objects);
    put(k + ".lights", sm.lights);
    put(k + ".ambientColor", sm.ambientColor);
    put(k + ".ambientWeight", sm.ambientWeight);
    put(k + ".cameras", sm.cameras);
    put(k + ".fog", sm.fog);
  }

  // EM.txt
  void put(const std::string& k, const EmShaderDesc& s) {
    put(k + ".head", s.head);
    put(k + ".vs", s.vs);
    put(k + ".fs", s.fs);
    put(k + ".bindings", s.bindings);
  }
  void put(const std::string& k, const PassInput& in) {
    raw(k, std::string(name(in.kind)) + " " + std::to_string(in.fbo) + " @" + at(in.place));
  }
  void put(const std::string& k, const EmPass& p) {
    put(k + ".id", p.id);
    put(k + ".label", p.label);
    put(k + ".place", p.place);
    put(k + ".name", p.name);
    put(k + ".shader", p.shader);
    put(k + ".shaderPlace", p.shaderPlace);
    put(k + ".inputs", p.inputs);
    put(k + ".target", p.target);
    put(k + ".targetPlace", p.targetPlace);
    put(k + ".data", p.data);
  }
  void put(const std::string& k, const EmEffect& e) {
    put(k + ".head", e.head);
    put(k + ".name", e.name);
    put(k + ".namePlace", e.namePlace);
    put(k + ".passes", e.passes);
  }
  void put(const std::string& k, const EmFile& em) {
    put(k + ".shaders", em.shaders);
    put(k + ".fboCount", em.fboCount);
    put(k + ".fboPlace", em.fboPlace);
    put(k + ".effects", em.effects);
  }
};

}  // namespace phong::test
