#include "shading/shading.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/exponential.hpp>
#include <glm/geometric.hpp>

namespace phong {

glm::vec4 shade(const Fragment& f, const Surroundings& s, std::span<const LightState> lights) {
  const glm::vec3 n = glm::normalize(f.normal);
  const glm::vec3 v = glm::normalize(s.camera - f.position);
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
        weight *= light.cosInner > light.cosOuter ? glm::smoothstep(light.cosOuter, light.cosInner, c)
                                                  : (c >= light.cosOuter ? 1.0f : 0.0f);
      }
      if (light.range > 0.0f) {
        float x = glm::clamp(1.0f - std::pow(glm::length(toFragment) / light.range, 2.0f), 0.0f, 1.0f);
        weight *= x * x;
      }
    }
    const float lambert = glm::dot(n, -l);
    if (lambert <= 0.0f) continue;
    diffuse += light.color * lambert * weight;
    const float rv = std::max(glm::dot(glm::reflect(l, n), v), 0.0f);
    specular += light.specularColor * std::pow(rv, s.specularPower) * weight;
  }
  const float w = s.ambientWeight;
  const glm::vec3 rgb = (s.ambientColor * w + diffuse * (1.0f - w)) * glm::vec3(f.texel) + specular;
  return {rgb, f.texel.a};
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

glm::vec4 toPixel(glm::vec4 colour) { return glm::clamp(colour, 0.0f, 1.0f) * 255.0f; }

}  // namespace phong
