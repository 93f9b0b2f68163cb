#include "shading/effects.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

namespace phong {

glm::vec2 fireDisplacementUv(glm::vec2 uv, float time) { return {uv.x, uv.y + time}; }

glm::vec2 fireOffset(glm::vec2 displacement, float dMax) {
  return (2.0f * displacement - 1.0f) * dMax;
}

float fireAlpha(float colourAlpha, float maskRed) { return colourAlpha * maskRed; }

glm::vec4 fireTexel(glm::vec2 uv, float time, float dMax, const Sample2D& colour,
                    const Sample2D& displacement, const Sample2D& mask) {
  const glm::vec2 offset = fireOffset(glm::vec2(displacement(fireDisplacementUv(uv, time))), dMax);
  const glm::vec4 c = colour(uv + offset);
  return {glm::vec3(c), fireAlpha(c.a, mask(uv).r)};
}

TangentFrame worldFrame(const glm::mat4& world, const TangentFrame& local) {
  const glm::mat3 m(world);
  return {m * local.tangent, m * local.binormal, glm::inverseTranspose(m) * local.normal};
}

glm::vec3 tangentNormal(glm::vec3 rgb) { return rgb * 2.0f - 1.0f; }

glm::vec3 normalMapNormal(const TangentFrame& frame, glm::vec3 rgb) {
  const glm::mat3 tbn(glm::normalize(frame.tangent), glm::normalize(frame.binormal),
                      glm::normalize(frame.normal));
  return glm::normalize(tbn * tangentNormal(rgb));
}

namespace {

// The texel index along one axis of `size` texels.
int texelIndex(float coordinate, int size, Wrap wrap) {
  float c = coordinate;
  switch (wrap) {
    case Wrap::Repeat:
      c -= std::floor(c);
      break;
    case Wrap::Clamp:
      c = std::clamp(c, 0.0f, 1.0f);
      break;
    case Wrap::Mirror: {
      c -= 2.0f * std::floor(c * 0.5f);  // 0..2
      if (c > 1.0f) c = 2.0f - c;
      break;
    }
  }
  const int i = static_cast<int>(std::floor(c * static_cast<float>(size)));
  return std::clamp(i, 0, size - 1);
}

}  // namespace

glm::vec4 sampleNearest(const Image& image, glm::vec2 uv, Wrap wrap) {
  const size_t needed = static_cast<size_t>(std::max(image.width, 0)) *
                        static_cast<size_t>(std::max(image.height, 0)) *
                        static_cast<size_t>(std::max(image.channels, 0));
  if (needed == 0 || image.pixels.size() < needed) return glm::vec4(0.0f);
  const uint8_t* p =
      image.at(texelIndex(uv.x, image.width, wrap), texelIndex(uv.y, image.height, wrap));
  glm::vec4 c(0.0f, 0.0f, 0.0f, 255.0f);
  for (int i = 0; i < image.channels && i < 4; ++i) c[i] = static_cast<float>(p[i]);
  return c / 255.0f;
}

}  // namespace phong
