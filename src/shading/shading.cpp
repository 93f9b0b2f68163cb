#include "shading/shading.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

namespace phong {

namespace {

struct LightSums {
  glm::vec3 diffuse{0.0f}, specular{0.0f};
};

// sum(D_i) and sum(S_i) of docs/DESIGN.md's lighting model, for unit normal n and view vector v.
LightSums sumLights(const Fragment& f, glm::vec3 n, glm::vec3 v, float specularPower,
                    std::span<const LightState> lights) {
  glm::vec3 diffuse(0.0f), specular(0.0f);
  for (const LightState& light : lights) {
    glm::vec3 l;
    float weight = 1.0f;
    if (light.type == LightType::Directional) {
      l = light.direction;
    } else {
      glm::vec3 toFragment = f.position - light.position;
      l = glm::normalize(toFragment);
      if (light.type == LightType::Spot) {
        const float c = glm::dot(l, light.spotDirection);
        // A cone with inner == outer has a hard edge (smoothstep needs distinct edges).
        weight *= light.cosInner > light.cosOuter
                      ? glm::smoothstep(light.cosOuter, light.cosInner, c)
                      : (c >= light.cosOuter ? 1.0f : 0.0f);
      }
      if (light.range > 0.0f) {
        float x =
            glm::clamp(1.0f - std::pow(glm::length(toFragment) / light.range, 2.0f), 0.0f, 1.0f);
        weight *= x * x;
      }
    }
    const float lambert = glm::dot(n, -l);
    if (lambert <= 0.0f) continue;
    diffuse += light.color * lambert * weight;
    const float rv = std::max(glm::dot(glm::reflect(l, n), v), 0.0f);
    specular += light.specularColor * std::pow(rv, specularPower) * weight;
  }
  return {diffuse, specular};
}

// (A w + sum(D)(1 - w)) T.rgb
glm::vec3 ambientAndDiffuse(const Fragment& f, const Surroundings& s, glm::vec3 diffuse) {
  const float w = s.ambientWeight;
  return (s.ambientColor * w + diffuse * (1.0f - w)) * glm::vec3(f.texel);
}

}  // namespace

glm::vec4 shade(const Fragment& f, const Surroundings& s, std::span<const LightState> lights) {
  const glm::vec3 n = glm::normalize(f.normal);
  const glm::vec3 v = glm::normalize(s.camera - f.position);
  const LightSums sums = sumLights(f, n, v, s.specularPower, lights);
  return {ambientAndDiffuse(f, s, sums.diffuse) + sums.specular, f.texel.a};
}

glm::vec4 terrainTexel(glm::vec3 blend, glm::vec4 t1, glm::vec4 t2, glm::vec4 t3) {
  const float sum = blend.r + blend.g + blend.b;
  if (sum <= 0.0f) return {0.0f, 0.0f, 0.0f, 1.0f};
  return (blend.r * t1 + blend.g * t2 + blend.b * t3) / sum;
}

glm::vec4 fogged(glm::vec4 colour, const Fog& fog, float distance) {
  const float factor = glm::clamp((distance - fog.start) / fog.range, 0.0f, 1.0f);
  return {glm::mix(glm::vec3(colour), fog.color, factor), colour.a};
}

CubeCoord cubeCoord(glm::vec3 d) {
  const glm::vec3 a = glm::abs(d);
  // sc, tc and the major axis' magnitude per face, as the spec's table gives them.
  float sc, tc, ma;
  int face;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x >= 0.0f ? 0 : 1;
    sc = d.x >= 0.0f ? -d.z : d.z;
    tc = -d.y;
    ma = a.x;
  } else if (a.y >= a.z) {
    face = d.y >= 0.0f ? 2 : 3;
    sc = d.x;
    tc = d.y >= 0.0f ? d.z : -d.z;
    ma = a.y;
  } else {
    face = d.z >= 0.0f ? 4 : 5;
    sc = d.z >= 0.0f ? d.x : -d.x;
    tc = -d.y;
    ma = a.z;
  }
  CubeCoord c;
  c.face = face;
  if (ma > 0.0f) c.st = 0.5f * (glm::vec2(sc, tc) / ma + 1.0f);
  c.edge = std::min(std::min(c.st.x, 1.0f - c.st.x), std::min(c.st.y, 1.0f - c.st.y));
  return c;
}

glm::vec3 cubeDirection(int face, glm::vec2 st) {
  const float sc = 2.0f * st.x - 1.0f, tc = 2.0f * st.y - 1.0f;
  switch (face) {
    case 0:
      return {1.0f, -tc, -sc};
    case 1:
      return {-1.0f, -tc, sc};
    case 2:
      return {sc, 1.0f, tc};
    case 3:
      return {sc, -1.0f, -tc};
    case 4:
      return {sc, -tc, 1.0f};
    default:
      return {-sc, -tc, -1.0f};
  }
}

glm::vec4 mirror(const Fragment& f, glm::vec3 camera, const Sky& sky) {
  const glm::vec3 n = glm::normalize(f.normal);
  const glm::vec3 v = glm::normalize(camera - f.position);
  return {glm::vec3(sky(glm::reflect(-v, n))), 1.0f};
}

glm::vec4 paint(const Fragment& f, const Surroundings& s, std::span<const LightState> lights,
                const Sky& sky, float reflectivity) {
  const glm::vec3 n = glm::normalize(f.normal);
  const glm::vec3 v = glm::normalize(s.camera - f.position);
  const glm::vec3 lit =
      ambientAndDiffuse(f, s, sumLights(f, n, v, s.specularPower, lights).diffuse);
  const glm::vec3 reflection(sky(glm::reflect(-v, n)));
  return {glm::mix(lit, reflection, reflectivity), f.texel.a};
}

float fresnel(float cosTheta, float eta) {
  const float f0 = std::pow((eta - 1.0f) / (eta + 1.0f), 2.0f);
  return f0 + (1.0f - f0) * std::pow(1.0f - cosTheta, 5.0f);
}

glm::vec4 glass(const Fragment& f, glm::vec3 camera, const Sky& sky, float eta) {
  const glm::vec3 n = glm::normalize(f.normal);
  const glm::vec3 v = glm::normalize(camera - f.position);
  const glm::vec3 reflected = glm::reflect(-v, n);
  glm::vec3 refracted = glm::refract(-v, n, 1.0f / eta);
  float F = fresnel(std::max(glm::dot(n, v), 0.0f), eta);
  if (refracted == glm::vec3(0.0f)) {  // past the critical angle
    refracted = reflected;
    F = 1.0f;
  }
  return {glm::mix(glm::vec3(sky(refracted)), glm::vec3(sky(reflected)), F), 1.0f};
}

glm::vec4 toPixel(glm::vec4 colour) { return glm::clamp(colour, 0.0f, 1.0f) * 255.0f; }

}  // namespace phong
