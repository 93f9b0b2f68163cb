#include "app/summary.h"

#include <algorithm>
#include <cstdio>
#include <set>
#include <utility>

#include "gpu/program.h"
#include "gpu/shadow_maps.h"
#include "scene/paths.h"
#include "shading/light_plan.h"

namespace phong {
namespace {

std::string num(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", double(v));
  return buf;
}

std::string vec(glm::vec3 v) { return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")"; }

std::string label(const RecordHead& h) {
  std::string out = std::to_string(h.id);
  if (h.purpose != Purpose::General) out = std::string(purposeName(h.purpose)) + " " + out;
  if (!h.label.empty()) out += " \"" + h.label + "\"";
  return out;
}

// The IDs of `o`'s lights, a run of four or more consecutive ones as "first-last".
std::string lightIds(const Scene& s, const Object& o) {
  std::vector<int> ids;
  for (int l : o.lights) ids.push_back(s.lights[static_cast<size_t>(l)].id);
  std::string out;
  for (size_t i = 0; i < ids.size();) {
    size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    out += out.empty() ? "" : ", ";
    if (j - i >= 3) {
      out += std::to_string(ids[i]) + "-" + std::to_string(ids[j]);
      i = j + 1;
    } else {
      out += std::to_string(ids[i++]);
    }
  }
  return out;
}

// The models, textures, cube textures and shaders of RM.txt that no object names, by ID (a
// terrain's displaced copy of a model counts as the model): "model 4 (x.nfg), texture 9 (y.tga)".
std::string unusedResources(const Scene& s) {
  using Key = std::pair<Purpose, int>;
  std::set<Key> models, textures, cubes, shaders;
  auto key = [](const RecordHead& h) { return Key{h.purpose, h.id}; };
  for (const Object& o : s.objects) {
    models.insert(key(s.models[static_cast<size_t>(o.model)].head));
    shaders.insert(key(s.shaders[static_cast<size_t>(o.shader)].head));
    for (int t : o.textures) textures.insert(key(s.textures[static_cast<size_t>(t)].head));
    for (int c : o.cubeTextures) cubes.insert(key(s.cubeTextures[static_cast<size_t>(c)].head));
  }
  std::string out;
  auto list = [&](const char* kind, const std::set<Key>& used, const auto& resources, auto file) {
    std::set<Key> listed;  // a displaced model shares its head with the model
    for (const auto& r : resources)
      if (!used.count(key(r.head)) && listed.insert(key(r.head)).second)
        out += (out.empty() ? "" : ", ") + std::string(kind) + " " + label(r.head) + " (" +
               file(r) + ")";
  };
  list("model", models, s.models, [](const Model& m) { return fileName(m.path); });
  list("texture", textures, s.textures, [](const Texture& t) { return fileName(t.path); });
  list("cube texture", cubes, s.cubeTextures, [](const CubeTexture& c) {
    return c.paths.empty() ? std::string() : fileName(c.paths.front());
  });
  list("shader", shaders, s.shaders, [](const Shader& sh) { return fileName(sh.fsPath); });
  return out;
}

}  // namespace

std::string summarize(const Scene& s) {
  std::string out = "scene " + s.smPath.string() + " (resources " + s.rmPath.string() + ")\n";
  out += "resources: " + std::to_string(s.models.size()) + " models, " +
         std::to_string(s.textures.size()) + " textures, " + std::to_string(s.cubeTextures.size()) +
         " cube textures, " + std::to_string(s.shaders.size()) + " shaders, " +
         std::to_string(s.heightMaps.size()) + " height maps\n";
  if (const std::string unused = unusedResources(s); !unused.empty())
    out += "  listed by no object: " + unused + "\n";
  out += "objects (" + std::to_string(s.objects.size()) + "):\n";
  for (const Object& o : s.objects) {
    const Model& m = s.models[static_cast<size_t>(o.model)];
    out += "  object " + label(o.head) + (o.type.empty() ? "" : " [" + o.type + "]") + "\n";
    out += "    model " + label(m.head) + ": " + fileName(m.path) + ", " +
           std::to_string(m.mesh.vertices.size()) + " vertices, " +
           std::to_string(m.mesh.indices.size() / 3) + " triangles" +
           (m.heightMap
                ? ", height map " + fileName(m.heightMap->path) + " " +
                      std::to_string(m.heightMap->size) + "x" + std::to_string(m.heightMap->size)
                : std::string()) +
           "\n";
    for (int t : o.textures) {
      const Texture& tex = s.textures[static_cast<size_t>(t)];
      out += "    texture " + label(tex.head) + ": " + fileName(tex.path) + ", " +
             std::to_string(tex.image.width) + "x" + std::to_string(tex.image.height) + ", " +
             wrapName(tex.sampler.wrap) + "\n";
    }
    for (int c : o.cubeTextures) {
      const CubeTexture& cube = s.cubeTextures[static_cast<size_t>(c)];
      const char* layout = cube.layout == CubeLayout::Single
                               ? (cube.folder ? "folder" : "cross image")
                           : cube.layout == CubeLayout::SixFiles ? "six files"
                                                                 : "named faces";
      out += "    cube texture " + label(cube.head) + ": " + layout + ", faces " +
             std::to_string(cube.faces[0].width) + "x" + std::to_string(cube.faces[0].height) +
             "\n";
    }
    const Shader& sh = s.shaders[static_cast<size_t>(o.shader)];
    out += "    shader " + label(sh.head) + ": " + fileName(sh.vsPath) + " + " +
           fileName(sh.fsPath) + " (depth test " + (sh.states.depthTest ? "on" : "off") +
           ", culling " + (sh.states.culling ? "on" : "off") + ", blending " +
           (sh.states.blend ? "on" : "off") + ")\n";
    std::string lights = lightIds(s, o);
    if (!lights.empty() && specialisesLights(sh.fsSource))
      lights += " (" + describe(planLights(o, s.lights, true)) + ")";
    out += "    lights: " + (lights.empty() ? std::string("none (ambient only)") : lights) +
           "; specular power " + num(o.specularPower);
    for (const auto& [name, value] : o.parameters)
      if (name != "SPECULAR_POWER") out += "; " + name + " " + num(value);
    if (o.ambientWeight) out += "; its own ambient weight " + num(*o.ambientWeight);
    out += "\n";
    out += "    position " + vec(o.position) + ", rotation " + vec(o.rotation) + " rad, scale " +
           vec(o.scale) + (o.tiling != 1.0f ? ", tiling " + num(o.tiling) : "") +
           (o.visible ? "" : ", hidden") + (o.castShadow ? "" : ", casts no shadow") +
           (o.receiveShadow ? "" : ", receives no shadow") + "\n";
    if (o.fog)
      out += "    fog: colour " + vec(o.fog->color) + ", start " + num(o.fog->start) + ", range " +
             num(o.fog->range) + "\n";
  }
  out += "lights (" + std::to_string(s.lights.size()) + "), ambient colour " + vec(s.ambientColor) +
         " weight " + num(s.ambientWeight) + ":\n";
  for (const Light& l : s.lights) {
    out += "  light " + std::to_string(l.id) + (l.label.empty() ? "" : " \"" + l.label + "\"") +
           ": " + lightTypeName(l.type) +
           (l.type == LightType::Directional ? " direction " : " at ") + vec(l.posDir) +
           ", colour " + vec(l.color);
    if (l.specularColor != l.color) out += ", specular " + vec(l.specularColor);
    if (l.type == LightType::Spot)
      out += ", aimed " + vec(l.spotDirection) + ", cone " + num(l.spotInner) + "-" +
             num(l.spotOuter) + " deg";
    if (l.range > 0) out += ", range " + num(l.range);
    if (l.motion == Motion::Circle)
      out += ", MOVING CIRCLE radius " + num(l.radius) + " at " + num(l.speed) + " deg/s";
    if (l.shadow)
      out += ", shadow (size " + (l.shadowSize > 0 ? std::to_string(l.shadowSize) : "default") +
             ", softness " + num(l.shadowSoftness) + ")";
    out += "\n";
  }
  const Camera& c = s.camera;
  out += "camera: position " + vec(c.position) + ", target " + vec(c.target) + ", up " + vec(c.up) +
         ", fov " + num(c.fovY) + " rad, near " + num(c.nearPlane) + ", far " + num(c.farPlane) +
         ", speed " + num(c.speed) + ", turn speed " + num(c.rotationSpeed) + "\n";
  if (s.fog)
    out += "fog: colour " + vec(s.fog->color) + ", start " + num(s.fog->start) + ", range " +
           num(s.fog->range) + "\n";
  else
    out += "fog: none\n";
  return out;
}

std::string formatBindings(const Scene& scene, const Renderer& renderer) {
  std::string out;
  for (size_t i = 0; i < scene.shaders.size(); ++i) {
    const ShaderBindings* b = renderer.bindings(i);
    if (!b) continue;
    const Shader& sh = scene.shaders[i];
    out += bindingTable("shader " + label(sh.head) + " (" + fileName(sh.vsPath) + " + " +
                            fileName(sh.fsPath) + ")",
                        *b);
  }
  return out;
}

std::string bindingTable(const std::string& title, const ShaderBindings& b) {
  std::string out;
  const bool allExact =
      std::all_of(b.attributes.begin(), b.attributes.end(),
                  [](const AttributeBinding& a) { return a.rule == BindRule::Exact; }) &&
      std::all_of(b.uniforms.begin(), b.uniforms.end(),
                  [](const UniformBinding& u) { return u.rule == BindRule::Exact; });
  if (allExact) {
    out += title + ": all " + std::to_string(b.attributes.size() + b.uniforms.size()) +
           " inputs by their exact names\n";
    return out;
  }
  out += title + " binds:\n";
  struct Row {
    std::string kind, name, type, meaning, rule;
  };
  std::vector<Row> rows;
  for (const AttributeBinding& a : b.attributes)
    rows.push_back({"attribute", a.input.name, typeName(a.input.type), meaningName(a.role),
                    ruleName(a.rule)});
  std::set<std::string> members;  // a struct array's member: one row for all its lights
  for (const UniformBinding& u : b.uniforms) {
    std::string name = u.input.name;
    std::string meaning = meaningName(u.role, u.index);
    if (u.element >= 0) {
      const std::string plain = withoutIndices(name);
      if (!members.insert(plain).second) continue;
      name = plain.substr(0, plain.find('.')) + "[i]" + plain.substr(plain.find('.'));
      meaning += " of light i";
    } else if (u.input.size > 1) {
      name += "[" + std::to_string(u.input.size) + "]";
    }
    std::string rule = ruleName(u.rule);
    if (u.rule != BindRule::Unset && !u.why.empty()) rule += " (" + u.why + ")";
    rows.push_back({"uniform", name, typeName(u.input.type), meaning, rule});
  }
  size_t width[4] = {0, 0, 0, 0};
  for (const Row& r : rows) {
    width[0] = std::max(width[0], r.kind.size());
    width[1] = std::max(width[1], r.name.size());
    width[2] = std::max(width[2], r.type.size());
    width[3] = std::max(width[3], r.meaning.size());
  }
  auto pad = [](const std::string& t, size_t w) {
    return t + std::string(w - t.size() + 2, ' ');
  };
  for (const Row& r : rows)
    out += "  " + pad(r.kind, width[0]) + pad(r.name, width[1]) + pad(r.type, width[2]) +
           pad(r.meaning, width[3]) + r.rule + "\n";
  return out;
}

std::string unsetInputs(const Renderer& renderer, size_t shader) {
  const ShaderBindings* b = renderer.bindings(shader);
  if (!b) return {};
  std::string out;
  std::set<std::string> named;
  for (const UniformBinding& u : b->uniforms)
    if (u.rule == BindRule::Unset && u.matters && named.insert(withoutIndices(u.input.name)).second)
      out += (out.empty() ? "" : ", ") + withoutIndices(u.input.name) + " (" +
             typeName(u.input.type) + ")";
  return out;
}

std::string formatStats(const Scene& s, const Renderer& renderer,
                        const std::vector<ObjectStats>& stats, int width, int height) {
  const double total = static_cast<double>(width) * static_cast<double>(height);
  auto objectName = [&](size_t i) { return "object " + label(s.objects[i].head); };
  std::string out =
      "stats: pixels each object shows (samples that passed the depth test and are "
      "not drawn over), of " +
      std::to_string(width) + "x" + std::to_string(height) + "\n";
  for (const ObjectStats& st : stats) {
    const Object& o = s.objects[st.object];
    std::string line = "  " + objectName(st.object) + " (model ";
    if (o.model >= 0 && o.model < static_cast<int>(s.models.size()))
      line += std::to_string(s.models[static_cast<size_t>(o.model)].head.id) + " " +
              fileName(s.models[static_cast<size_t>(o.model)].path);
    else
      line += "none";
    if (o.shader >= 0 && o.shader < static_cast<int>(s.shaders.size())) {
      const Shader& sh = s.shaders[static_cast<size_t>(o.shader)];
      line += ", shader " + std::to_string(sh.head.id) + " " + fileName(sh.vsPath) + " + " +
              fileName(sh.fsPath);
    }
    char share[32];
    std::snprintf(share, sizeof share, "%.1f%%", 100.0 * static_cast<double>(st.pixels) / total);
    line += "): " + std::to_string(st.pixels) + " pixels";
    if (st.pixels > 0) line += std::string(" (") + share + ")";
    if (st.hidden != Hidden::No) line += std::string(": ") + describe(st.hidden);
    if (st.pixels == 0 && o.shader >= 0)
      if (const std::string unset = unsetInputs(renderer, static_cast<size_t>(o.shader));
          !unset.empty())
        line += "; its shader leaves " + unset + " unset (see phong check)";
    for (size_t i = 0; i < st.coveredBy.size() && i < 3; ++i)
      line += (i == 0 ? std::string(": ") : std::string(", ")) + objectName(st.coveredBy[i].first) +
              " hides " + std::to_string(st.coveredBy[i].second) + " of its pixels";
    if (st.coveredBy.size() > 3)
      line += ", and " + std::to_string(st.coveredBy.size() - 3) + " more";
    out += line + "\n";
  }
  return out;
}

std::string formatShadowStats(const ShadowMaps& maps, double drawMs) {
  char text[256];
  std::snprintf(text, sizeof text,
                "shadows: %d maps of %d lights in %d layers of %dx%d (%.1f MB); drawing them all "
                "takes %.2f ms\n",
                maps.mapCount(), maps.lightCount(), maps.layers(), maps.layerSize(),
                maps.layerSize(), static_cast<double>(maps.bytes()) / (1024.0 * 1024.0), drawMs);
  return text;
}

}  // namespace phong
