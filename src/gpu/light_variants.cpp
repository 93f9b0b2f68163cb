#include "gpu/light_variants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "shading/shadow_layout.h"

namespace phong {

namespace {

// Packs values for phong.fs into the flat varyings v_light[] of phong.vs, component by
// component: the vertex stage copies each uniform there, the fragment stage reads it back.
class VaryingPacker {
 public:
  explicit VaryingPacker(int components) : capacity_(components) {}

  int used() const { return used_; }
  bool fits(int components) const { return used_ + components <= capacity_; }

  // Reserves room for `source`, `components` floats (1 to 4) of uniforms: an expression when it
  // is one float, else a uniform (it takes a swizzle). Adds phong.vs's copy to `copies` and
  // returns the GLSL that reads the value in phong.fs.
  std::string add(const std::string& source, int components, std::string& copies) {
    static constexpr char kLanes[] = "xyzw";
    std::vector<std::string> runs;  // the fragment stage's reads, one per v_light vector touched
    for (int c = 0; c < components;) {
      const int vector = used_ / 4, lane = used_ % 4;
      const int run = std::min(components - c, 4 - lane);
      const std::string target = "v_light[" + std::to_string(vector) + "]." +
                                 std::string(kLanes + lane, static_cast<size_t>(run));
      const std::string from =
          components == 1 ? source
                          : source + "." + std::string(kLanes + c, static_cast<size_t>(run));
      copies += " " + target + " = " + from + ";";
      runs.push_back(target);
      c += run;
      used_ += run;
    }
    if (runs.size() == 1) return runs[0];
    std::string joined = "vec" + std::to_string(components) + "(";
    for (size_t i = 0; i < runs.size(); ++i) joined += (i ? ", " : "") + runs[i];
    return joined + ")";
  }

 private:
  int capacity_;
  int used_ = 0;
};

// `v` as a GLSL float literal that reads back as the same float.
std::string glslFloat(float v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", static_cast<double>(v));
  std::string out = text;
  if (out.find_first_of(".e") == std::string::npos) out += ".0";
  return out;
}

// The vec4 varyings of lighting.vs.glsl's passShadows a shadowed light of type `t` takes: a
// directional light's cascades and a spot light's map have their coordinates computed per vertex;
// a point light's face is found per fragment.
int shadowVaryings(LightType t) {
  switch (t) {
    case LightType::Directional:
      static_assert(kMaxCascades == 4, "passDirectionalShadow packs four cascades in three");
      return 3;
    case LightType::Spot:
      return 2;
    case LightType::Point:
      return 0;
  }
  return 0;
}

// The right and up axes of a point light's six faces as their views take them
// (shading/shadow_frustum.h): 12 vec3s.
std::string pointFaceAxes() {
  std::string out;
  for (int face = 0; face < 6; ++face) {
    const glm::mat4 view =
        glm::lookAt(glm::vec3(0.0f), pointFaceDirection(face), pointFaceUp(face));
    for (int row = 0; row < 2; ++row)
      out += std::string(out.empty() ? "" : ", ") + "vec3(" + glslFloat(view[0][row]) + ", " +
             glslFloat(view[1][row]) + ", " + glslFloat(view[2][row]) + ")";
  }
  return out;
}

// Appends scene light `l`'s maps' squares (vec4s) and (layer, filter step, point face scale)
// (vec3s) to the lists shadows.fs.glsl's kShadowRect and kShadowLayer are made of; returns how
// many maps it has.
int appendMapConstants(const ShadowMaps& shadows, int l, const Light& light, std::string& rects,
                       std::string& layers) {
  const ShadowLayout::Range maps = shadows.mapsOf(l);
  const float layerSize = static_cast<float>(shadows.layerSize());
  const float step = filterStep(light.shadowSoftness) / layerSize;
  // A point light's faces: u, v from a face's centre per unit of right or up over the major axis.
  float faceScale = 0.0f;
  if (light.type == LightType::Point) {
    const int size = shadowMapSize(light);
    faceScale = 0.5f * static_cast<float>(size) / layerSize /
                std::tan(0.5f * pointFaceFov(size, filterReach(light.shadowSoftness)));
  }
  for (int m = maps.first; m < maps.first + maps.count; ++m) {
    const std::array<float, 4> r = shadows.rect(m);
    rects += std::string(rects.empty() ? "" : ", ") + "vec4(" + glslFloat(r[0]) + ", " +
             glslFloat(r[1]) + ", " + glslFloat(r[2]) + ", " + glslFloat(r[3]) + ")";
    layers += std::string(layers.empty() ? "" : ", ") + "vec3(" +
              glslFloat(static_cast<float>(shadows.layer(m))) + ", " + glslFloat(step) + ", " +
              glslFloat(faceScale) + ")";
  }
  return maps.count;
}

}  // namespace

float lightTypeCode(LightType t) {
  switch (t) {
    case LightType::Directional:
      return 0.0f;
    case LightType::Point:
      return 1.0f;
    case LightType::Spot:
      return 2.0f;
  }
  return 1.0f;
}

// Whether `program` reads the specular power: u_specular_power is active in it. Only then is a
// whole SPECULAR_POWER (PHONG_INTEGER_POWER, a compile-time copy of the uniform) part of a
// variant. Paint computes no specular term, so the compiler drops the uniform and paint objects
// share a program whatever their SPECULAR_POWER. (The shaders' text cannot tell: paint includes
// the same lighting code as phong, specularPow and its #ifdef PHONG_INTEGER_POWER too.)
bool readsSpecularPower(const ShaderProgram& program) {
  for (const UniformSlot& u : program.uniforms())
    if (u.role == UniformRole::SpecularPower) return true;
  return false;
}

// The defines that specialise the engine's phong shader for `o` (see shaders/phong.fs):
// PHONG_LIGHTS, one LIGHT(...) per light of `lightIndices` (the order drawObject sets them), and
// with `integerPower` (a program that reads the power) PHONG_INTEGER_POWER for a whole
// SPECULAR_POWER. With `flatInputs` (a vertex shader that copies uniforms into flat varyings, as
// phong.vs does) also PHONG_FLAT_INPUTS, PHONG_LIGHT_VECTORS and PHONG_PASS_LIGHTS: the lights'
// values travel as flat varyings while `varyingComponents` last, the rest are read from the
// uniforms. The defines depend only on what lightAt keeps fixed over time (the type, the
// colours being equal, RANGE > 0, inner > outer), so objects that match in these (and, with
// `integerPower`, in SPECULAR_POWER) share one program. A light of `shadowedLights` with maps
// in `shadows` is LIGHT_SHADOWED, its maps' squares in PHONG_SHADOW_RECTS and PHONG_SHADOW_LAYERS;
// with flat inputs, while the varyings hold them, a directional or spot light's map coordinates
// are computed per vertex (PHONG_SHADOW_VARYINGS, PHONG_PASS_SHADOWS).
std::string lightDefines(const Object& o, std::span<const int> lightIndices,
                         std::span<const Light> lights, bool integerPower, bool flatInputs,
                         int varyingComponents, std::span<const int> shadowedLights,
                         const ShadowMaps* shadows) {
  auto shadowed = [&](int l) {
    return shadows && shadows->mapsOf(l).count > 0 &&
           std::find(shadowedLights.begin(), shadowedLights.end(), l) != shadowedLights.end();
  };
  // The shadow coordinates computed per vertex, while the varyings hold them.
  int shadowVectors = 0;
  for (int l : lightIndices)
    if (shadowed(l)) shadowVectors += shadowVaryings(lights[static_cast<size_t>(l)].type);
  const bool shadowVertices =
      flatInputs && shadowVectors > 0 && 4 * shadowVectors <= varyingComponents;
  VaryingPacker packer(flatInputs ? varyingComponents - (shadowVertices ? 4 * shadowVectors : 0)
                                  : 0);
  std::string list, copies, shadowCopies, rects, layers;
  int index = 0;
  int shadowMaps = 0, shadowSlot = 0;
  bool pointFaces = false;
  for (int l : lightIndices) {
    const Light& scene = lights[static_cast<size_t>(l)];
    const LightState light = lightAt(scene, 0.0);
    const bool directional = light.type == LightType::Directional;
    const bool spot = light.type == LightType::Spot;
    const bool ranged = !directional && light.range > 0.0f;
    const bool smoothCone = spot && light.cosInner > light.cosOuter;
    // The specular colour is the diffuse one unless the light says otherwise: read once.
    const bool oneColour = light.specularColor == light.color;
    const int components =
        3 + (oneColour ? 0 : 3) + 3 + (ranged ? 1 : 0) + (spot ? 3 + (smoothCone ? 2 : 1) : 0);
    const std::string i = "[" + std::to_string(index++) + "]";
    const bool packed = packer.fits(components);
    // The GLSL that gives `uniform` (n floats of uniforms) in phong.fs.
    auto value = [&](const std::string& uniform, int n) {
      return packed ? packer.add(uniform, n, copies) : uniform;
    };
    const std::string color = value("u_color" + i, 3);
    const std::string specular = oneColour ? color : value("u_specular_color" + i, 3);
    const std::string posDir = value("u_pos_dir" + i, 3);
    std::string inverseRange2 = "0.0";
    if (ranged) {
      const std::string range = value("u_range" + i, 1);
      inverseRange2 = "1.0 / (" + range + " * " + range + ")";
    }
    std::string spotDir = "vec3(0.0)", spotCos = "vec2(0.0)";
    if (spot) {
      spotDir = value("u_spot_dir" + i, 3);
      // A hard-edged cone reads only cos(outer).
      spotCos = smoothCone ? value("u_spot_cos" + i, 2)
                           : "vec2(0.0, " + value("u_spot_cos" + i + ".y", 1) + ")";
    }
    // A shadowed light names its first map, its filter's taps a side and its first shadow
    // varying (-1: none, the fragment stage reads the uniforms); its maps' squares, layers and
    // filter step are fixed for the scene, so they are constants.
    std::string shadow;
    if (shadowed(l)) {
      const int slots = shadowVertices ? shadowVaryings(light.type) : 0;
      shadow = "_SHADOWED(" + std::to_string(shadowMaps) + ", " +
               std::to_string(filterTaps(scene.shadowSoftness)) + ", " +
               std::to_string(slots > 0 ? shadowSlot : -1) + ", ";
      if (slots > 0)
        shadowCopies += std::string(directional ? " passDirectionalShadow(" : " passSpotShadow(") +
                        std::to_string(shadowSlot) + ", " + std::to_string(shadowMaps) +
                        (directional ? ", u_pos_dir" + i : std::string()) + ", posW, N);";
      shadowSlot += slots;
      shadowMaps += appendMapConstants(*shadows, l, scene, rects, layers);
      pointFaces = pointFaces || light.type == LightType::Point;
    }
    list += " LIGHT" + (shadow.empty() ? std::string("(") : shadow) +
            std::to_string(static_cast<int>(lightTypeCode(light.type))) + ", " +
            (ranged ? "true" : "false") + ", " + (smoothCone ? "true" : "false") + ", " + posDir +
            ", " + inverseRange2 + ", " + color + ", " + specular + ", " + spotDir + ", " +
            spotCos + ")";
  }
  std::string defines = "#define PHONG_LIGHTS" + list + "\n";
  if (shadowMaps > 0)
    defines += "#define PHONG_SHADOW_MAPS " + std::to_string(shadowMaps) +
               "\n#define PHONG_SHADOW_RECTS " + rects + "\n#define PHONG_SHADOW_LAYERS " +
               layers + "\n";
  if (pointFaces) defines += "#define PHONG_POINT_FACES " + pointFaceAxes() + "\n";
  if (shadowSlot > 0)
    defines += "#define PHONG_SHADOW_VARYINGS " + std::to_string(shadowSlot) +
               "\n#define PHONG_PASS_SHADOWS" + shadowCopies + "\n";
  if (flatInputs)
    defines += "#define PHONG_FLAT_INPUTS\n#define PHONG_LIGHT_VECTORS " +
               std::to_string((packer.used() + 3) / 4) + "\n#define PHONG_PASS_LIGHTS" + copies +
               "\n";
  // A whole SPECULAR_POWER is raised by multiplications (see specularPow in the shaders).
  const float power = o.specularPower;
  if (integerPower && power >= 1.0f && power <= 255.0f && power == std::floor(power))
    defines += "#define PHONG_INTEGER_POWER " + std::to_string(static_cast<int>(power)) + "\n";
  return defines;
}

bool passesLights(const Shader& shader) {
  return shader.vsSource.find("PHONG_PASS_LIGHTS") != std::string::npos;
}

std::string signatureOf(const Object& o, const LightPlan& plan, const Scene& scene,
                        const ShaderProgram& own, int lightComponents,
                        const std::string& clusterDefines, const ShadowMaps* shadows) {
  const Shader& shader = scene.shaders[static_cast<size_t>(o.shader)];
  if (!specialisesLights(shader.fsSource)) return {};
  return lightDefines(o, plan.uniformLights, scene.lights, readsSpecularPower(own),
                      passesLights(shader), lightComponents, plan.shadowedLights, shadows) +
         clusterDefines;
}

}  // namespace phong
