// Shadow frusta: a directional light's map covers every receiver in the view slice and every
// caster between it and the light, and small camera moves leave it unchanged or moved by whole
// texels; cascades; spot and point maps keep their cone and faces guardTexels inside the edge.
#include "shading/shadow_frustum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <random>

namespace phong {
namespace {

constexpr int kMap = 1024;

glm::vec3 project(const glm::mat4& viewProjection, glm::vec3 p) {
  const glm::vec4 c = viewProjection * glm::vec4(p, 1.0f);
  return glm::vec3(c) / c.w;
}

bool insideNdc(glm::vec3 ndc, float eps = 1e-5f) {
  return std::abs(ndc.x) <= 1.0f + eps && std::abs(ndc.y) <= 1.0f + eps &&
         std::abs(ndc.z) <= 1.0f + eps;
}

bool sameBits(const glm::mat4& a, const glm::mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool inBox(const Box& b, glm::vec3 p) {
  return glm::all(glm::greaterThanEqual(p, b.min)) && glm::all(glm::lessThanEqual(p, b.max));
}

glm::vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<float> n;
  glm::vec3 v;
  do v = glm::vec3(n(rng), n(rng), n(rng));
  while (glm::length(v) < 1e-3f);
  return glm::normalize(v);
}

struct Camera {
  glm::mat4 view, projection;
  float nearPlane = 0.1f, farPlane = 80.0f;
};

Camera camera(glm::vec3 eye, glm::vec3 target) {
  Camera c;
  c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  c.projection = glm::perspective(0.9f, 4.0f / 3.0f, c.nearPlane, c.farPlane);
  return c;
}

TEST(ShadowFrustum, WorldBoxBoxesTheTransformedCorners) {
  glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  world = glm::rotate(world, glm::radians(90.0f), glm::vec3(0, 1, 0));
  world = glm::scale(world, glm::vec3(2, 1, 1));
  const Box b = worldBox(world, glm::vec3(-1, 0, -0.5f), glm::vec3(1, 1, 0.5f));
  // x (scaled to -2..2) becomes -z; z (-0.5..0.5) becomes x.
  EXPECT_NEAR(b.min.x, 0.5f, 1e-5f);
  EXPECT_NEAR(b.max.x, 1.5f, 1e-5f);
  EXPECT_NEAR(b.min.y, 2.0f, 1e-5f);
  EXPECT_NEAR(b.max.y, 3.0f, 1e-5f);
  EXPECT_NEAR(b.min.z, 1.0f, 1e-5f);
  EXPECT_NEAR(b.max.z, 5.0f, 1e-5f);
}

TEST(ShadowFrustum, CascadeCountGrowsByOneEachEightfold) {
  EXPECT_EQ(cascadeCount(1.0f, 2.0f), 1);
  EXPECT_EQ(cascadeCount(1.0f, 8.0f), 1);
  EXPECT_EQ(cascadeCount(0.5f, 4.0f), 1);
  EXPECT_EQ(cascadeCount(1.0f, 8.01f), 2);
  EXPECT_EQ(cascadeCount(1.0f, 64.0f), 2);
  EXPECT_EQ(cascadeCount(0.1f, 6.5f), 3);
  EXPECT_EQ(cascadeCount(1.0f, 512.0f), 3);
  EXPECT_EQ(cascadeCount(1.0f, 513.0f), 4);
  EXPECT_EQ(cascadeCount(0.1f, 1e6f), kMaxCascades);
}

TEST(ShadowFrustum, CascadeSplitsRunFromNearToFar) {
  for (const float lambda : {0.0f, 0.3f, 0.75f, 1.0f}) {
    const std::vector<float> s = cascadeSplits(0.5f, 300.0f, 4, lambda);
    ASSERT_EQ(s.size(), 5u);
    EXPECT_EQ(s.front(), 0.5f);
    EXPECT_EQ(s.back(), 300.0f);
    for (size_t i = 1; i < s.size(); ++i) EXPECT_LT(s[i - 1], s[i]) << lambda;
  }
  const std::vector<float> uniform = cascadeSplits(1.0f, 9.0f, 4, 0.0f);
  for (int i = 0; i <= 4; ++i)
    EXPECT_NEAR(uniform[static_cast<size_t>(i)], 1.0f + 2.0f * static_cast<float>(i), 1e-5f);
  const std::vector<float> logarithmic = cascadeSplits(1.0f, 1000.0f, 3, 1.0f);
  EXPECT_NEAR(logarithmic[1], 10.0f, 1e-3f);
  EXPECT_NEAR(logarithmic[2], 100.0f, 1e-2f);
  // The practical split lies between the two.
  const std::vector<float> mixed = cascadeSplits(1.0f, 1000.0f, 3, 0.5f);
  EXPECT_NEAR(mixed[1], 0.5f * 10.0f + 0.5f * 334.0f, 1e-2f);
}

TEST(ShadowFrustum, ReceiverDepthsAreTheVisibleBoxesClampedToTheCamera) {
  const Camera c = camera(glm::vec3(0, 0, 5), glm::vec3(0));
  const Box atOrigin{glm::vec3(-0.5f), glm::vec3(0.5f)};
  const Box behind{glm::vec3(-1, -1, 7), glm::vec3(1, 1, 9)};
  const Box aside{glm::vec3(40, -1, -1), glm::vec3(42, 1, 1)};
  const Box deep{glm::vec3(-1, -1, -200), glm::vec3(1, 1, -20)};
  const Box around{glm::vec3(-1, -1, 4), glm::vec3(1, 1, 6)};

  auto depths = [&](std::initializer_list<Box> boxes) {
    const std::vector<Box> v(boxes);
    return receiverDepths(c.view, c.projection, c.nearPlane, c.farPlane, v);
  };
  const auto one = depths({atOrigin});
  ASSERT_TRUE(one);
  EXPECT_NEAR(one->x, 4.5f, 1e-4f);
  EXPECT_NEAR(one->y, 5.5f, 1e-4f);
  EXPECT_FALSE(depths({behind, aside}));
  EXPECT_FALSE(depths({}));
  const auto clamped = depths({deep, around, behind});
  ASSERT_TRUE(clamped);
  EXPECT_EQ(clamped->x, c.nearPlane);
  EXPECT_EQ(clamped->y, c.farPlane);
}

TEST(ShadowFrustum, RadiusStepsArePowersOfTheEighthRootOfTwo) {
  float previous = 0.0f;
  for (float r = 0.3f; r < 40.0f; r *= 1.013f) {
    const float q = quantiseRadius(r);
    EXPECT_GE(q, r);
    EXPECT_LT(q, r * std::exp2(0.125f) * 1.0001f);
    const float k = 8.0f * std::log2(q);
    EXPECT_NEAR(k, std::round(k), 1e-3f);
    EXPECT_GE(q, previous);
    previous = q;
  }
  // Within one step the size does not change.
  EXPECT_EQ(quantiseRadius(std::exp2(3.0f / 8.0f) * 0.9999f),
            quantiseRadius(std::exp2(0.25f) * 1.0001f));
  EXPECT_LT(quantiseRadius(std::exp2(0.25f) * 0.9999f), quantiseRadius(std::exp2(0.25f) * 1.0001f));
}

// A scene of a wide floor, boxes on it and a tall caster: receivers are the floor and boxes.
struct Scene {
  std::vector<Box> receivers, casters;
};

Scene scene() {
  Scene s;
  s.receivers = {{glm::vec3(-60, -0.1f, -60), glm::vec3(60, 0, 60)},
                 {glm::vec3(-1, 0, -1), glm::vec3(1, 2, 1)},
                 {glm::vec3(3, 0, -4), glm::vec3(4, 1, -3)}};
  s.casters = s.receivers;
  s.casters.push_back({glm::vec3(-2, 10, -2), glm::vec3(2, 30, 2)});
  return s;
}

TEST(ShadowFrustum, DirectionalCoversTheSliceReceiversAndTheCastersBetween) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const Scene s = scene();
  int receiverPoints = 0, casterPoints = 0;
  for (int trial = 0; trial < 40; ++trial) {
    glm::vec3 direction = randomUnit(rng);
    direction.y = -std::abs(direction.y) - 0.1f;
    direction = glm::normalize(direction);
    const glm::vec3 eye(u(rng) * 20 - 10, 1 + u(rng) * 8, u(rng) * 20 - 10);
    const Camera c = camera(eye, glm::vec3(u(rng) * 6 - 3, 0, u(rng) * 6 - 3));
    const float sliceNear = 0.1f + u(rng) * 5, sliceFar = sliceNear + 1 + u(rng) * 40;
    const ShadowFrustum f = fitDirectional(direction, c.view, c.projection, sliceNear, sliceFar,
                                           s.receivers, s.casters, kMap);
    ASSERT_GT(f.farPlane, f.nearPlane);
    const glm::mat4 vp = f.viewProjection(), camera = c.projection * c.view;
    for (int i = 0; i < 3000; ++i) {
      const Box& b = s.receivers[static_cast<size_t>(i) % s.receivers.size()];
      const glm::vec3 p = b.min + (b.max - b.min) * glm::vec3(u(rng), u(rng), u(rng));
      const glm::vec3 seen = project(camera, p);
      const float depth = -(c.view * glm::vec4(p, 1.0f)).z;
      if (std::abs(seen.x) > 1 || std::abs(seen.y) > 1 || depth < sliceNear || depth > sliceFar) {
        continue;
      }
      ++receiverPoints;
      ASSERT_TRUE(insideNdc(project(vp, p))) << trial;
      for (float t = 0.25f; t < 40.0f; t += 0.25f) {
        const glm::vec3 q = p - direction * t;
        for (const Box& caster : s.casters) {
          if (!inBox(caster, q)) continue;
          ++casterPoints;
          ASSERT_TRUE(insideNdc(project(vp, q))) << trial << " t " << t;
        }
      }
    }
  }
  EXPECT_GT(receiverPoints, 10000);
  EXPECT_GT(casterPoints, 10000);
}

TEST(ShadowFrustum, DirectionalHoldsTheWholeSliceHoweverTheCameraTurns) {
  // A small map: snapping to its texels moves the square the most.
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int trial = 0; trial < 3000; ++trial) {
    const glm::vec3 eye(u(rng) * 20 - 10, u(rng) * 8, u(rng) * 20 - 10);
    glm::vec3 up = randomUnit(rng);
    const glm::vec3 forward = randomUnit(rng);
    if (std::abs(glm::dot(up, forward)) > 0.95f) continue;
    const glm::mat4 view = glm::lookAt(eye, eye + forward, up);
    const glm::mat4 projection = glm::perspective(0.4f + u(rng), 0.5f + u(rng) * 1.5f, 0.1f, 90.0f);
    const float sliceNear = 0.1f + u(rng) * 10, sliceFar = sliceNear + 0.5f + u(rng) * 60;
    const int map = 64;
    const ShadowFrustum f = fitDirectional(randomUnit(rng), view, projection, sliceNear, sliceFar,
                                           std::span<const Box>(), std::span<const Box>(), map);
    const glm::mat4 toWorld = glm::inverse(view), fromView = glm::inverse(projection);
    for (int i = 0; i < 8; ++i) {
      // The slice's corner: along the view volume's edge to depth sliceNear or sliceFar.
      const glm::vec4 a = fromView * glm::vec4((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, -1, 1);
      const glm::vec3 edge = glm::vec3(a) / a.w;
      const float depth = (i & 4) ? sliceFar : sliceNear;
      const glm::vec3 corner = glm::vec3(toWorld * glm::vec4(edge * (depth / -edge.z), 1.0f));
      ASSERT_TRUE(insideNdc(project(f.viewProjection(), corner), 1e-4f)) << trial << " " << i;
    }
  }
}

TEST(ShadowFrustum, DirectionalShrinksToSmallReceivers) {
  const Camera c = camera(glm::vec3(0, 5, 12), glm::vec3(0));
  const glm::vec3 direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  const std::vector<Box> small{{glm::vec3(-0.5f, 0, -0.5f), glm::vec3(0.5f, 1, 0.5f)}};
  const ShadowFrustum wide = fitDirectional(direction, c.view, c.projection, 0.1f, 40.0f,
                                            std::span<const Box>(), small, kMap);
  const ShadowFrustum fitted =
      fitDirectional(direction, c.view, c.projection, 0.1f, 40.0f, small, small, kMap);
  EXPECT_LT(fitted.texelWorld * 8.0f, wide.texelWorld);
  for (const glm::vec3& p : {glm::vec3(-0.5f, 0, -0.5f), glm::vec3(0.5f, 1, 0.5f),
                             glm::vec3(0.5f, 0, -0.5f), glm::vec3(-0.5f, 1, 0.5f)}) {
    EXPECT_TRUE(insideNdc(project(fitted.viewProjection(), p)));
  }
  // Its half size is a quantised radius too.
  const float half = fitted.texelWorld * kMap / 2.0f;
  EXPECT_EQ(quantiseRadius(half), half);
}

TEST(ShadowFrustum, DirectionalNearIgnoresCastersBesideTheSquare) {
  const Camera c = camera(glm::vec3(0, 5, 12), glm::vec3(0));
  const glm::vec3 direction(0, -1, 0);
  const Scene s = scene();
  std::vector<Box> casters = s.casters;
  const ShadowFrustum base =
      fitDirectional(direction, c.view, c.projection, 0.1f, 20.0f, s.receivers, casters, kMap);
  casters.push_back({glm::vec3(500, 100, 500), glm::vec3(501, 200, 501)});
  const ShadowFrustum aside =
      fitDirectional(direction, c.view, c.projection, 0.1f, 20.0f, s.receivers, casters, kMap);
  EXPECT_EQ(aside.nearPlane, base.nearPlane);
  casters.push_back({glm::vec3(0, 100, 0), glm::vec3(1, 200, 1)});
  const ShadowFrustum above =
      fitDirectional(direction, c.view, c.projection, 0.1f, 20.0f, s.receivers, casters, kMap);
  EXPECT_LE(above.nearPlane, -200.0f);  // depth along (0,-1,0) of y = 200
  EXPECT_EQ(above.farPlane, base.farPlane);
}

// The texel offsets (light-space x/y, in texels) of the world origin in a directional map.
glm::dvec2 originTexels(const ShadowFrustum& f) {
  const glm::vec3 o = project(f.viewProjection(), glm::vec3(0));
  return glm::dvec2(o) * (kMap / 2.0);
}

TEST(ShadowFrustum, DirectionalIsUnchangedOrMovedByWholeTexelsWhenTheCameraMovesLittle) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const Scene s = scene();
  int moved = 0, depthsChanged = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    const glm::vec3 direction = glm::normalize(glm::vec3(u(rng) - 0.5f, -1.0f, u(rng) - 0.5f));
    const glm::vec3 eye(u(rng) * 20 - 10, 2 + u(rng) * 6, u(rng) * 20 - 10);
    const glm::vec3 target(u(rng) * 4 - 2, 0, u(rng) * 4 - 2);
    const Camera a = camera(eye, target);
    const ShadowFrustum fa =
        fitDirectional(direction, a.view, a.projection, 0.1f, 25.0f, s.receivers, s.casters, kMap);
    const glm::vec3 step = randomUnit(rng) * (0.1f * fa.texelWorld);
    const Camera b = camera(eye + step, target + step);
    const ShadowFrustum fb =
        fitDirectional(direction, b.view, b.projection, 0.1f, 25.0f, s.receivers, s.casters, kMap);
    ASSERT_TRUE(sameBits(fa.view, fb.view));
    ASSERT_EQ(fa.texelWorld, fb.texelWorld);
    if (sameBits(fa.viewProjection(), fb.viewProjection())) continue;
    // Otherwise only the x/y offset moved, by whole texels (or a depth step was crossed).
    EXPECT_EQ(fa.projection[0][0], fb.projection[0][0]);
    EXPECT_EQ(fa.projection[1][1], fb.projection[1][1]);
    const glm::dvec2 shift = originTexels(fb) - originTexels(fa);
    EXPECT_NEAR(shift.x, std::round(shift.x), 1e-3) << trial;
    EXPECT_NEAR(shift.y, std::round(shift.y), 1e-3) << trial;
    EXPECT_LE(std::abs(shift.x) + std::abs(shift.y), 2.0 + 1e-3) << trial;
    if (shift != glm::dvec2(0.0)) ++moved;
    if (fa.nearPlane != fb.nearPlane || fa.farPlane != fb.farPlane) ++depthsChanged;
  }
  // A tenth of a texel crosses a texel boundary now and then, a depth step (an eighth of the
  // half size) almost never.
  EXPECT_LT(moved, trials / 2);
  EXPECT_LE(depthsChanged, 2);
}

TEST(ShadowFrustum, DirectionalMovedByThreeAndAHalfTexelsShiftsByWholeTexels) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const Scene s = scene();
  for (int trial = 0; trial < 50; ++trial) {
    const glm::vec3 direction = glm::normalize(glm::vec3(u(rng) - 0.5f, -1.0f, u(rng) - 0.5f));
    const glm::vec3 eye(u(rng) * 20 - 10, 2 + u(rng) * 6, u(rng) * 20 - 10);
    const glm::vec3 target(0);
    const Camera a = camera(eye, target);
    const ShadowFrustum fa =
        fitDirectional(direction, a.view, a.projection, 0.1f, 25.0f, s.receivers, s.casters, kMap);
    // 3.5 texels along the light's x axis (the first row of its view's rotation).
    const glm::vec3 lightX(fa.view[0][0], fa.view[1][0], fa.view[2][0]);
    const glm::vec3 step = lightX * (3.5f * fa.texelWorld);
    const Camera b = camera(eye + step, target + step);
    const ShadowFrustum fb =
        fitDirectional(direction, b.view, b.projection, 0.1f, 25.0f, s.receivers, s.casters, kMap);
    ASSERT_EQ(fa.texelWorld, fb.texelWorld);
    const glm::dvec2 shift = originTexels(fb) - originTexels(fa);
    EXPECT_NEAR(shift.x, std::round(shift.x), 1e-3) << trial;
    EXPECT_NEAR(shift.y, std::round(shift.y), 1e-3) << trial;
    // The map follows the camera: the origin moves the other way, by 3 or 4 texels.
    EXPECT_GE(-shift.x, 3.0 - 1e-3) << trial;
    EXPECT_LE(-shift.x, 4.0 + 1e-3) << trial;
    EXPECT_NEAR(shift.y, 0.0, 1e-3) << trial;
  }
}

TEST(ShadowFrustum, DirectionalSizeChangesOnlyAcrossARadiusStep) {
  const Camera c = camera(glm::vec3(0, 5, 12), glm::vec3(0));
  const glm::vec3 direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  float previous = 0.0f;
  int changes = 0;
  for (float far = 10.0f; far < 14.0f; far += 0.01f) {
    const ShadowFrustum f = fitDirectional(direction, c.view, c.projection, 0.1f, far,
                                           std::span<const Box>(), std::span<const Box>(), kMap);
    const float half = f.texelWorld * kMap / 2.0f;
    EXPECT_EQ(quantiseRadius(half), half);
    if (previous != 0.0f && half != previous) {
      ++changes;
      EXPECT_NEAR(half / previous, std::exp2(0.125f), 1e-4f);
    }
    previous = half;
  }
  // The radius grows by about 40%: three or four steps of 2^(1/8), each once.
  EXPECT_GE(changes, 2);
  EXPECT_LE(changes, 5);
}

TEST(ShadowFrustum, SpotConeEdgeLiesGuardTexelsInsideTheMap) {
  const glm::vec3 position(1, 6, -2);
  const glm::vec3 dir = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
  const float outer = 35.0f, guard = 3.0f;
  const std::vector<Box> boxes{{glm::vec3(-10, -0.1f, -10), glm::vec3(10, 0, 10)},
                               {glm::vec3(0, 0, -3), glm::vec3(2, 2, -1)},
                               {glm::vec3(-1, 20, -1), glm::vec3(1, 21, 1)}};  // behind
  const ShadowFrustum f = spotFrustum(position, dir, outer, 0.0f, boxes, kMap, guard);
  EXPECT_GE(f.nearPlane, 1e-3f * f.farPlane);
  const glm::vec3 side = glm::normalize(glm::cross(dir, glm::vec3(1, 0, 0)));
  const glm::vec3 other = glm::cross(dir, side);
  const float edge = 1.0f - 2.0f * guard / kMap;
  float most = 0.0f;
  for (int i = 0; i < 360; ++i) {
    const float a = glm::radians(static_cast<float>(i));
    const glm::vec3 ray =
        std::cos(glm::radians(outer)) * dir +
        std::sin(glm::radians(outer)) * (std::cos(a) * side + std::sin(a) * other);
    const glm::vec3 ndc = project(f.viewProjection(), position + ray * 4.0f);
    most = std::max({most, std::abs(ndc.x), std::abs(ndc.y)});
    EXPECT_LE(std::max(std::abs(ndc.x), std::abs(ndc.y)), edge + 1e-4f) << i;
    EXPECT_TRUE(insideNdc(ndc));
  }
  EXPECT_NEAR(most, edge, 1e-3f);  // reached where the cone meets the map's sides
  // Near/far hold the floor and box corners inside the cone; the box behind the light is left out.
  EXPECT_LT(f.farPlane, 20.0f);
  for (const glm::vec3& p : {glm::vec3(1, 0, -2), glm::vec3(1, 2, -2), glm::vec3(2, 2, -1)}) {
    EXPECT_TRUE(insideNdc(project(f.viewProjection(), p))) << p.x << " " << p.y << " " << p.z;
  }
  EXPECT_NEAR(f.texelWorld, 2.0f * std::tan(glm::radians(outer)) / edge / kMap, 1e-6f);

  const ShadowFrustum ranged = spotFrustum(position, dir, outer, 3.0f, boxes, kMap, guard);
  EXPECT_EQ(ranged.farPlane, 3.0f);
  EXPECT_GE(ranged.nearPlane, 3e-3f);
}

TEST(ShadowFrustum, PointFacesKeepTheirBoundariesGuardTexelsInside) {
  const glm::vec3 position(0.5f, 3, -1);
  const float guard = 2.0f;
  const std::vector<Box> boxes{{glm::vec3(-10, -0.1f, -10), glm::vec3(10, 0, 10)},
                               {glm::vec3(0, 0, -3), glm::vec3(2, 2, -1)}};
  const auto faces = pointFrustums(position, 0.0f, boxes, kMap, guard);
  const float edge = 1.0f - 2.0f * guard / kMap;
  for (int i = 0; i < 6; ++i) {
    // Each face looks along its axis.
    const glm::vec3 ahead =
        project(faces[static_cast<size_t>(i)].viewProjection(), position + pointFaceDirection(i));
    EXPECT_NEAR(ahead.x, 0.0f, 1e-5f);
    EXPECT_NEAR(ahead.y, 0.0f, 1e-5f);
    EXPECT_EQ(faces[static_cast<size_t>(i)].nearPlane, faces[0].nearPlane);
    EXPECT_EQ(faces[static_cast<size_t>(i)].farPlane, faces[0].farPlane);
  }
  std::mt19937 rng(9);
  for (int i = 0; i < 5000; ++i) {
    const glm::vec3 d = randomUnit(rng);
    const int face = pointFace(d);
    const glm::vec3 ndc = project(faces[static_cast<size_t>(face)].viewProjection(), position + d);
    EXPECT_LE(std::max(std::abs(ndc.x), std::abs(ndc.y)), edge + 1e-5f);
    // On a boundary (two axes equal), guardTexels inside the edge.
    glm::vec3 b = d;
    const glm::vec3 a = glm::abs(d);
    if (face < 2)
      b.y = std::copysign(a.x, d.y);
    else if (face < 4)
      b.z = std::copysign(a.y, d.z);
    else
      b.x = std::copysign(a.z, d.x);
    const glm::vec3 onEdge =
        project(faces[static_cast<size_t>(pointFace(b))].viewProjection(), position + b);
    EXPECT_NEAR(std::max(std::abs(onEdge.x), std::abs(onEdge.y)), edge, 1e-4f);
  }
  // Every box corner lies within near/far of its own face.
  for (const Box& b : boxes) {
    for (const glm::vec3& c : {b.min, b.max, glm::vec3(b.min.x, b.max.y, b.max.z)}) {
      const ShadowFrustum& f = faces[static_cast<size_t>(pointFace(c - position))];
      EXPECT_TRUE(insideNdc(project(f.viewProjection(), c)));
    }
  }
  EXPECT_GE(faces[0].nearPlane, 1e-3f * faces[0].farPlane);
  EXPECT_NEAR(faces[0].farPlane, 11.0f, 0.1f);  // the floor's corner at z = 10 (its major axis)

  const auto ranged = pointFrustums(position, 4.0f, boxes, kMap, guard);
  EXPECT_EQ(ranged[3].farPlane, 4.0f);
  const auto none = pointFrustums(position, 4.0f, std::span<const Box>(), kMap, guard);
  EXPECT_EQ(none[0].farPlane, 4.0f);
}

TEST(ShadowFrustum, PointFaceIsTheMajorAxisTiesXThenY) {
  EXPECT_EQ(pointFace(glm::vec3(2, 1, -1)), 0);
  EXPECT_EQ(pointFace(glm::vec3(-2, 1, -1)), 1);
  EXPECT_EQ(pointFace(glm::vec3(0.1f, 3, -1)), 2);
  EXPECT_EQ(pointFace(glm::vec3(0.1f, -3, -1)), 3);
  EXPECT_EQ(pointFace(glm::vec3(0.1f, 0.2f, 1)), 4);
  EXPECT_EQ(pointFace(glm::vec3(0.1f, 0.2f, -1)), 5);
  EXPECT_EQ(pointFace(glm::vec3(1, 1, 1)), 0);
  EXPECT_EQ(pointFace(glm::vec3(-1, 1, 0)), 1);
  EXPECT_EQ(pointFace(glm::vec3(0, -1, 1)), 3);
}

TEST(ShadowFrustum, IntersectsKeepsBoxesTouchingTheFrustum) {
  ShadowFrustum f;
  f.view = glm::lookAt(glm::vec3(0, 5, 0), glm::vec3(0), glm::vec3(0, 0, 1));
  f.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 10.0f);
  EXPECT_TRUE(intersects(f, {glm::vec3(-1, 0, -1), glm::vec3(1, 1, 1)}));
  EXPECT_TRUE(intersects(f, {glm::vec3(-50, -1, -50), glm::vec3(50, 0, 50)}));     // around it
  EXPECT_TRUE(intersects(f, {glm::vec3(2.5f, 0, -0.5f), glm::vec3(4, 1, 0.5f)}));  // across a side
  EXPECT_FALSE(intersects(f, {glm::vec3(-1, 6, -1), glm::vec3(1, 7, 1)}));    // behind the light
  EXPECT_FALSE(intersects(f, {glm::vec3(-1, -9, -1), glm::vec3(1, -6, 1)}));  // beyond far
  EXPECT_FALSE(intersects(f, {glm::vec3(5, 0, -1), glm::vec3(6, 1, 1)}));     // aside
}

}  // namespace
}  // namespace phong
