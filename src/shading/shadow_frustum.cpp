#include "shading/shadow_frustum.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <limits>

namespace phong {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

std::array<glm::vec3, 8> corners(const Box& b) {
  std::array<glm::vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    c[static_cast<size_t>(i)] = {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                                 (i & 4) ? b.max.z : b.min.z};
  }
  return c;
}

// A box's extent in a view space (x, y and depth = -z).
struct Extent {
  glm::vec2 lo{kInf}, hi{-kInf};
  float nearDepth = kInf, farDepth = -kInf;
};

Extent extentIn(const glm::mat4& view, const Box& b) {
  Extent e;
  for (const glm::vec3& c : corners(b)) {
    const glm::vec3 p = glm::vec3(view * glm::vec4(c, 1.0f));
    e.lo = glm::min(e.lo, glm::vec2(p));
    e.hi = glm::max(e.hi, glm::vec2(p));
    e.nearDepth = std::min(e.nearDepth, -p.z);
    e.farDepth = std::max(e.farDepth, -p.z);
  }
  return e;
}

bool overlapsSquare(const Extent& e, glm::vec2 centre, float half) {
  return e.hi.x >= centre.x - half && e.lo.x <= centre.x + half && e.hi.y >= centre.y - half &&
         e.lo.y <= centre.y + half;
}

bool outsideClip(const glm::mat4& viewProjection, const Box& b) {
  std::array<glm::vec4, 8> clip;
  const std::array<glm::vec3, 8> c = corners(b);
  for (size_t i = 0; i < 8; ++i) clip[i] = viewProjection * glm::vec4(c[i], 1.0f);
  for (int axis = 0; axis < 3; ++axis) {
    bool allBelow = true, allAbove = true;
    for (const glm::vec4& p : clip) {
      allBelow = allBelow && p[axis] < -p.w;
      allAbove = allAbove && p[axis] > p.w;
    }
    if (allBelow || allAbove) return true;
  }
  return false;
}

// Rounds a depth range out to whole steps.
void roundOut(float& nearDepth, float& farDepth, float step) {
  nearDepth = std::floor(nearDepth / step) * step;
  farDepth = std::ceil(farDepth / step) * step;
  if (farDepth <= nearDepth) farDepth = nearDepth + step;
}

// The orthographic projection of the light-space square of half size `half` centred on texel
// (kx, ky) of an n-texel map (texel = 2 * half / n), depths [nearDepth, farDepth].
glm::mat4 snappedOrtho(float half, double kx, double ky, int n, float nearDepth, float farDepth) {
  glm::mat4 m(1.0f);
  m[0][0] = 1.0f / half;
  m[1][1] = 1.0f / half;
  m[2][2] = -2.0f / (farDepth - nearDepth);
  m[3][0] = static_cast<float>(-kx * 2.0 / n);
  m[3][1] = static_cast<float>(-ky * 2.0 / n);
  m[3][2] = -(farDepth + nearDepth) / (farDepth - nearDepth);
  return m;
}

// Near/far of a perspective map: the depths of the boxes' corners, near >= 1e-3 * far and
// far <= range (when > 0). `depthOf` gives a box's depth range, `reaches` whether it is seen.
template <typename DepthOf, typename Reaches>
glm::vec2 fitDepths(float range, std::span<const Box> boxes, DepthOf depthOf, Reaches reaches) {
  float lo = kInf, hi = 0.0f;
  for (const Box& b : boxes) {
    if (!reaches(b)) continue;
    const glm::vec2 d = depthOf(b);
    if (d.y <= 0.0f) continue;
    lo = std::min(lo, d.x);
    hi = std::max(hi, d.y);
  }
  if (hi <= 0.0f) {
    lo = 0.0f;
    hi = range > 0.0f ? range : 1.0f;
  }
  float farDepth = hi * 1.001f;
  if (range > 0.0f) farDepth = std::min(farDepth, range);
  const float nearDepth = std::clamp(lo * 0.999f, 1e-3f * farDepth, farDepth * 0.999f);
  return {nearDepth, farDepth};
}

// The largest extent of the boxes seen from `position` (what a first, unfitted frustum reaches).
float farthestCorner(glm::vec3 position, std::span<const Box> boxes) {
  float far = 0.0f;
  for (const Box& b : boxes) {
    for (const glm::vec3& c : corners(b)) far = std::max(far, glm::length(c - position));
  }
  return far;
}

}  // namespace

Box worldBox(const glm::mat4& world, glm::vec3 modelMin, glm::vec3 modelMax) {
  Box out{glm::vec3(kInf), glm::vec3(-kInf)};
  for (const glm::vec3& c : corners(Box{modelMin, modelMax})) {
    const glm::vec3 p = glm::vec3(world * glm::vec4(c, 1.0f));
    out.min = glm::min(out.min, p);
    out.max = glm::max(out.max, p);
  }
  return out;
}

int cascadeCount(float nearDepth, float farDepth) {
  const float ratio = farDepth / nearDepth;
  int count = 1;
  for (float limit = 8.0f; ratio > limit && count < kMaxCascades; limit *= 8.0f) ++count;
  return count;
}

std::vector<float> cascadeSplits(float nearDepth, float farDepth, int count, float lambda) {
  count = std::max(count, 1);
  std::vector<float> splits(static_cast<size_t>(count) + 1);
  const double n = nearDepth, f = farDepth;
  for (int i = 0; i <= count; ++i) {
    const double t = static_cast<double>(i) / count;
    const double logSplit = n * std::pow(f / n, t);
    const double uniform = n + (f - n) * t;
    splits[static_cast<size_t>(i)] =
        static_cast<float>(lambda * logSplit + (1.0 - lambda) * uniform);
  }
  splits.front() = nearDepth;
  splits.back() = farDepth;
  return splits;
}

std::optional<glm::vec2> receiverDepths(const glm::mat4& cameraView,
                                        const glm::mat4& cameraProjection, float cameraNear,
                                        float cameraFar, std::span<const Box> receivers) {
  const glm::mat4 viewProjection = cameraProjection * cameraView;
  std::optional<glm::vec2> out;
  for (const Box& b : receivers) {
    if (outsideClip(viewProjection, b)) continue;
    const Extent e = extentIn(cameraView, b);
    const glm::vec2 d(std::clamp(e.nearDepth, cameraNear, cameraFar),
                      std::clamp(e.farDepth, cameraNear, cameraFar));
    out = out ? glm::vec2(std::min(out->x, d.x), std::max(out->y, d.y)) : d;
  }
  return out;
}

float quantiseRadius(float r) {
  // Idempotent: a float step (within rounding of 2^(k/8)) is its own step.
  double k = std::ceil(8.0 * std::log2(static_cast<double>(r)) - 1e-6);
  float q = static_cast<float>(std::exp2(k / 8.0));
  while (q < r) q = static_cast<float>(std::exp2(++k / 8.0));
  return q;
}

glm::vec3 shadowUp(glm::vec3 direction) {
  return std::abs(direction.y) < 0.99f ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
}

ShadowFrustum fitDirectional(glm::vec3 direction, const glm::mat4& cameraView,
                             const glm::mat4& cameraProjection, float sliceNear, float sliceFar,
                             std::span<const Box> receivers, std::span<const Box> casters,
                             int mapSize) {
  const int n = std::max(mapSize, 4);
  // The slice's corners in view space: along each edge of the view volume, at both depths.
  const glm::mat4 inverseProjection = glm::inverse(cameraProjection);
  std::array<glm::vec3, 4> nearCorners, farCorners;
  for (size_t i = 0; i < 4; ++i) {
    const float sx = (i & 1) ? 1.0f : -1.0f, sy = (i & 2) ? 1.0f : -1.0f;
    glm::vec4 a = inverseProjection * glm::vec4(sx, sy, -1.0f, 1.0f);
    glm::vec4 b = inverseProjection * glm::vec4(sx, sy, 1.0f, 1.0f);
    const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w;
    auto at = [&](float depth) { return pa + (pb - pa) * ((depth + pa.z) / (pa.z - pb.z)); };
    nearCorners[i] = at(sliceNear);
    farCorners[i] = at(sliceFar);
  }
  // Its bounding sphere: the centre on the segment between the two faces' centres.
  const glm::vec3 nearCentre = (nearCorners[0] + nearCorners[3]) * 0.5f;
  const glm::vec3 farCentre = (farCorners[0] + farCorners[3]) * 0.5f;
  float a2 = 0.0f, b2 = 0.0f;
  for (size_t i = 0; i < 4; ++i) {
    a2 = std::max(a2, glm::dot(nearCorners[i] - nearCentre, nearCorners[i] - nearCentre));
    b2 = std::max(b2, glm::dot(farCorners[i] - farCentre, farCorners[i] - farCentre));
  }
  const float l2 = glm::dot(farCentre - nearCentre, farCentre - nearCentre);
  const float t = l2 > 0.0f ? std::clamp((l2 + b2 - a2) / (2.0f * l2), 0.0f, 1.0f) : 0.5f;
  const glm::vec3 centreView = nearCentre + (farCentre - nearCentre) * t;
  float radius = 0.0f;
  for (size_t i = 0; i < 4; ++i) {
    radius = std::max({radius, glm::length(nearCorners[i] - centreView),
                       glm::length(farCorners[i] - centreView)});
  }
  radius = std::max(radius, 1e-6f);
  // Snapping moves the square by up to half a texel: a texel's margin keeps the sphere inside.
  const float margin = 1.0f / (1.0f - 2.0f / static_cast<float>(n));

  const glm::mat4 lightView =
      glm::lookAt(glm::vec3(0.0f), glm::normalize(direction), shadowUp(glm::normalize(direction)));
  const glm::vec3 centre =
      glm::vec3(lightView * glm::inverse(cameraView) * glm::vec4(centreView, 1.0f));
  float half = quantiseRadius(radius * margin);
  const float sphereNear = -centre.z - radius, sphereFar = -centre.z + radius;
  auto snap = [n](glm::vec2 c, float h) {
    const double texel = 2.0 * h / n;
    return glm::dvec2(std::round(c.x / texel), std::round(c.y / texel));
  };
  glm::dvec2 k = snap(glm::vec2(centre), half);
  auto squareCentre = [&]() { return glm::vec2(k * (2.0 * half / n)); };

  // The receivers the slice's sphere reaches, boxed in light space.
  std::vector<Extent> receiverExtents;
  Extent covered;
  for (const Box& b : receivers) {
    const Extent e = extentIn(lightView, b);
    if (!overlapsSquare(e, squareCentre(), half) || e.farDepth < sphereNear ||
        e.nearDepth > sphereFar) {
      continue;
    }
    receiverExtents.push_back(e);
    covered.lo = glm::min(covered.lo, e.lo);
    covered.hi = glm::max(covered.hi, e.hi);
  }
  if (!receiverExtents.empty()) {
    const glm::vec2 lo = glm::max(covered.lo, squareCentre() - half);
    const glm::vec2 hi = glm::min(covered.hi, squareCentre() + half);
    const float shrunk =
        quantiseRadius(std::max(std::max(hi.x - lo.x, hi.y - lo.y) * 0.5f * margin, half * 1e-3f));
    if (shrunk < half) {
      half = shrunk;
      k = snap((lo + hi) * 0.5f, half);
    }
  }

  // Depths: to the farthest receiver (or slice point), from the nearest caster over the square.
  float farDepth = sphereFar, receiverNear = sphereNear;
  if (!receiverExtents.empty()) {
    float lo = kInf, hi = -kInf;
    for (const Extent& e : receiverExtents) {
      if (!overlapsSquare(e, squareCentre(), half)) continue;
      lo = std::min(lo, e.nearDepth);
      hi = std::max(hi, e.farDepth);
    }
    if (hi > -kInf) {
      farDepth = std::min(farDepth, hi);
      receiverNear = std::max(receiverNear, lo);
    }
  }
  float nearDepth = std::min(receiverNear, farDepth);
  for (const Box& b : casters) {
    const Extent e = extentIn(lightView, b);
    if (overlapsSquare(e, squareCentre(), half) && e.nearDepth < farDepth) {
      nearDepth = std::min(nearDepth, e.nearDepth);
    }
  }
  roundOut(nearDepth, farDepth, half / 8.0f);

  ShadowFrustum f;
  f.view = lightView;
  f.projection = snappedOrtho(half, k.x, k.y, n, nearDepth, farDepth);
  f.texelWorld = 2.0f * half / static_cast<float>(n);
  f.nearPlane = nearDepth;
  f.farPlane = farDepth;
  return f;
}

float guardedFov(float halfAngle, int mapSize, float guardTexels) {
  const float shrink = 1.0f - 2.0f * guardTexels / static_cast<float>(std::max(mapSize, 1));
  const float w = std::tan(halfAngle) / std::max(shrink, 1e-3f);
  return std::min(2.0f * std::atan(w), glm::radians(179.0f));
}

ShadowFrustum spotFrustum(glm::vec3 position, glm::vec3 spotDirection, float outerDegrees,
                          float range, std::span<const Box> boxes, int mapSize, float guardTexels) {
  const glm::vec3 dir = glm::normalize(spotDirection);
  ShadowFrustum f;
  f.view = glm::lookAt(position, position + dir, shadowUp(dir));
  const float fov = guardedFov(glm::radians(outerDegrees), mapSize, guardTexels);
  f.texelWorld = 2.0f * std::tan(fov * 0.5f) / static_cast<float>(std::max(mapSize, 1));

  // First every box within reach, against the cone's frustum out to the farthest of them.
  float reach = farthestCorner(position, boxes);
  if (range > 0.0f) reach = std::min(reach, range);
  ShadowFrustum first = f;
  first.projection =
      glm::perspective(fov, 1.0f, std::max(reach, 1e-6f) * 1e-6f, std::max(reach, 1e-6f) * 1.001f);
  const glm::vec2 d = fitDepths(
      range, boxes,
      [&](const Box& b) {
        const Extent e = extentIn(f.view, b);
        return glm::vec2(e.nearDepth, e.farDepth);
      },
      [&](const Box& b) { return intersects(first, b); });
  f.nearPlane = d.x;
  f.farPlane = d.y;
  f.projection = glm::perspective(fov, 1.0f, d.x, d.y);
  return f;
}

glm::vec3 pointFaceDirection(int face) {
  static constexpr std::array<glm::vec3, 6> kDirections{glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                                                        glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                                                        glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
  return kDirections[static_cast<size_t>(face)];
}

glm::vec3 pointFaceUp(int face) {
  static constexpr std::array<glm::vec3, 6> kUps{glm::vec3(0, -1, 0), glm::vec3(0, -1, 0),
                                                 glm::vec3(0, 0, 1),  glm::vec3(0, 0, -1),
                                                 glm::vec3(0, -1, 0), glm::vec3(0, -1, 0)};
  return kUps[static_cast<size_t>(face)];
}

float pointFaceFov(int mapSize, float guardTexels) {
  return guardedFov(glm::radians(45.0f), mapSize, guardTexels);
}

std::array<ShadowFrustum, 6> pointFrustums(glm::vec3 position, float range,
                                           std::span<const Box> boxes, int mapSize,
                                           float guardTexels) {
  const float fov = pointFaceFov(mapSize, guardTexels);
  // A point's depth in its face is its distance along the major axis: over a box, its largest
  // is at a corner and its smallest the per-axis distances' largest.
  const glm::vec2 d = fitDepths(
      range, boxes,
      [&](const Box& b) {
        const glm::vec3 gap = glm::max(glm::max(b.min - position, position - b.max), glm::vec3(0));
        float hi = 0.0f;
        for (const glm::vec3& c : corners(b)) {
          const glm::vec3 a = glm::abs(c - position);
          hi = std::max({hi, a.x, a.y, a.z});
        }
        return glm::vec2(std::max({gap.x, gap.y, gap.z}), hi);
      },
      [&](const Box& b) {
        const glm::vec3 gap = glm::max(glm::max(b.min - position, position - b.max), glm::vec3(0));
        return range <= 0.0f || glm::length(gap) <= range;
      });
  // A face also sees into its guard band, past its boundary, where a point's depth along the
  // face's axis is less than its major-axis distance by up to tan(fov / 2).
  const float nearDepth = d.x / std::tan(fov * 0.5f);
  std::array<ShadowFrustum, 6> faces;
  for (int i = 0; i < 6; ++i) {
    ShadowFrustum& f = faces[static_cast<size_t>(i)];
    f.view = glm::lookAt(position, position + pointFaceDirection(i), pointFaceUp(i));
    f.projection = glm::perspective(fov, 1.0f, nearDepth, d.y);
    f.texelWorld = 2.0f * std::tan(fov * 0.5f) / static_cast<float>(std::max(mapSize, 1));
    f.nearPlane = nearDepth;
    f.farPlane = d.y;
  }
  return faces;
}

int pointFace(glm::vec3 v) {
  const glm::vec3 a = glm::abs(v);
  if (a.x >= a.y && a.x >= a.z) return v.x >= 0.0f ? 0 : 1;
  if (a.y >= a.z) return v.y >= 0.0f ? 2 : 3;
  return v.z >= 0.0f ? 4 : 5;
}

bool intersects(const ShadowFrustum& f, const Box& b) {
  return !outsideClip(f.viewProjection(), b);
}

}  // namespace phong
