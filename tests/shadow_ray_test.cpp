// The CPU shadow reference: a box above a floor shadows the point below it, not the one beside
// it, for each light type; a one-sided quad blocks from both sides; the shadow's edge is found.
#include "shading/shadow_ray.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace phong {
namespace {

void quad(std::vector<Triangle>& out, glm::vec3 o, glm::vec3 u, glm::vec3 v) {
  out.push_back({o, o + u, o + u + v});
  out.push_back({o, o + u + v, o + v});
}

// The six faces of a box, each wound outward.
void box(std::vector<Triangle>& out, glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 s = hi - lo;
  const glm::vec3 x(s.x, 0, 0), y(0, s.y, 0), z(0, 0, s.z);
  quad(out, lo, y, x);
  quad(out, lo + z, x, y);
  quad(out, lo, z, y);
  quad(out, lo + x, y, z);
  quad(out, lo, x, z);
  quad(out, lo + y, z, x);
}

// A floor at y = 0 and a unit box floating over it from y = 1 to 2.
std::vector<Triangle> floorAndBox() {
  std::vector<Triangle> t;
  quad(t, glm::vec3(-10, 0, -10), glm::vec3(0, 0, 20), glm::vec3(20, 0, 0));
  box(t, glm::vec3(-0.5f, 1, -0.5f), glm::vec3(0.5f, 2, 0.5f));
  return t;
}

LightState directional(glm::vec3 direction) {
  LightState l;
  l.type = LightType::Directional;
  l.direction = glm::normalize(direction);
  return l;
}

LightState positioned(LightType type, glm::vec3 position) {
  LightState l;
  l.type = type;
  l.position = position;
  l.spotDirection = glm::vec3(0, -1, 0);
  return l;
}

TEST(ShadowRay, AppendTrianglesMovesEveryTriangleToWorld) {
  NfgMesh mesh;
  for (const glm::vec3 p :
       {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 0), glm::vec3(0, 1, 0)}) {
    NfgVertex v;
    v.pos = p;
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3, 0, 2, 9};  // the last names a vertex the mesh lacks
  std::vector<Triangle> out(1);
  appendTriangles(mesh, glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, -1)), out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].a, glm::vec3(5, 0, -1));
  EXPECT_EQ(out[1].c, glm::vec3(6, 1, -1));
  EXPECT_EQ(out[2].c, glm::vec3(5, 1, -1));
}

TEST(ShadowRay, ABoxShadowsThePointBelowItNotTheOneBeside) {
  const std::vector<Triangle> t = floorAndBox();
  const LightState lights[] = {directional(glm::vec3(0, -1, 0)),
                               positioned(LightType::Point, glm::vec3(0, 5, 0)),
                               positioned(LightType::Spot, glm::vec3(0, 5, 0))};
  for (const LightState& l : lights) {
    SCOPED_TRACE(static_cast<int>(l.type));
    EXPECT_TRUE(occluded(glm::vec3(0, 0, 0), l, t));
    EXPECT_TRUE(occluded(glm::vec3(0.3f, 0, -0.2f), l, t));
    EXPECT_FALSE(occluded(glm::vec3(3, 0, 0), l, t));
    EXPECT_FALSE(occluded(glm::vec3(0, 0, -1.5f), l, t));
    EXPECT_FALSE(occluded(glm::vec3(0, 3, 0), l, t));  // above the box
  }
  // A sun travelling down and along +x throws the shadow to x in [0.5, 2.5].
  const LightState slanted = directional(glm::vec3(1, -1, 0));
  EXPECT_TRUE(occluded(glm::vec3(1.5f, 0, 0), slanted, t));
  EXPECT_FALSE(occluded(glm::vec3(0, 0, 0), slanted, t));
  EXPECT_FALSE(occluded(glm::vec3(-1.5f, 0, 0), slanted, t));
}

TEST(ShadowRay, NothingBetweenAPointLightAndThePointBlocks) {
  const std::vector<Triangle> t = floorAndBox();
  // The light under the box: the box is beyond it.
  const LightState under = positioned(LightType::Point, glm::vec3(0, 0.5f, 0));
  EXPECT_FALSE(occluded(glm::vec3(0, 0, 0), under, t));
  EXPECT_FALSE(occluded(glm::vec3(2, 0, 1), under, t));
  // From above the floor, a point below it (the floor in between) is shadowed.
  EXPECT_TRUE(occluded(glm::vec3(2, -1, 1), under, t));
}

TEST(ShadowRay, AOneSidedQuadBlocksFromBothSides) {
  for (const bool flipped : {false, true}) {
    std::vector<Triangle> t;
    if (flipped)
      quad(t, glm::vec3(-1, 1, -1), glm::vec3(2, 0, 0), glm::vec3(0, 0, 2));
    else
      quad(t, glm::vec3(-1, 1, -1), glm::vec3(0, 0, 2), glm::vec3(2, 0, 0));
    EXPECT_TRUE(occluded(glm::vec3(0, 0, 0), directional(glm::vec3(0, -1, 0)), t));
    EXPECT_TRUE(occluded(glm::vec3(0, 2, 0), directional(glm::vec3(0, 1, 0)), t));
    EXPECT_TRUE(
        occluded(glm::vec3(0.2f, 0, 0), positioned(LightType::Point, glm::vec3(0, 3, 0)), t));
    EXPECT_TRUE(
        occluded(glm::vec3(0.2f, 2, 0), positioned(LightType::Spot, glm::vec3(0, -3, 0)), t));
    EXPECT_FALSE(occluded(glm::vec3(2, 0, 0), directional(glm::vec3(0, -1, 0)), t));
  }
}

TEST(ShadowRay, HitsNearerThanTheStartOffsetAreIgnored) {
  std::vector<Triangle> t;
  quad(t, glm::vec3(-1, 1, -1), glm::vec3(0, 0, 2), glm::vec3(2, 0, 0));
  const LightState sun = directional(glm::vec3(0, -1, 0));
  const glm::vec3 point(0, 0.5f, 0);  // half a unit under the quad
  EXPECT_TRUE(occluded(point, sun, t, 0.4f));
  EXPECT_FALSE(occluded(point, sun, t, 0.6f));
  // A point on the quad itself does not shadow itself.
  EXPECT_FALSE(occluded(glm::vec3(0, 1, 0), sun, t));
  EXPECT_TRUE(occluded(glm::vec3(0, 1 - 1e-3f, 0), sun, t));
}

TEST(ShadowRay, NearShadowEdgeFindsTheBandAroundTheEdge) {
  const std::vector<Triangle> t = floorAndBox();
  const glm::vec3 up(0, 1, 0);
  const LightState sun = directional(glm::vec3(0, -1, 0));
  EXPECT_TRUE(nearShadowEdge(glm::vec3(0.5f, 0, 0), up, sun, t, 0.1f));
  EXPECT_TRUE(nearShadowEdge(glm::vec3(0.56f, 0, 0.2f), up, sun, t, 0.1f));
  EXPECT_FALSE(nearShadowEdge(glm::vec3(0.62f, 0, 0), up, sun, t, 0.1f));
  EXPECT_FALSE(nearShadowEdge(glm::vec3(0, 0, 0), up, sun, t, 0.1f));
  EXPECT_FALSE(nearShadowEdge(glm::vec3(3, 0, 3), up, sun, t, 0.1f));
  // A point light at y = 5 throws the box's top edge (x = 0.5, y = 2) to x = 0.5 * 5 / 3.
  const LightState lamp = positioned(LightType::Point, glm::vec3(0, 5, 0));
  const float edge = 0.5f * 5.0f / 3.0f;
  EXPECT_TRUE(occluded(glm::vec3(edge - 0.02f, 0, 0), lamp, t));
  EXPECT_FALSE(occluded(glm::vec3(edge + 0.02f, 0, 0), lamp, t));
  EXPECT_TRUE(nearShadowEdge(glm::vec3(edge, 0, 0), up, lamp, t, 0.05f));
  EXPECT_FALSE(nearShadowEdge(glm::vec3(edge + 0.1f, 0, 0), up, lamp, t, 0.05f));
  EXPECT_FALSE(nearShadowEdge(glm::vec3(edge - 0.1f, 0, 0), up, lamp, t, 0.05f));
}

}  // namespace
}  // namespace phong
