// Shadow map frusta (issue 20, its CPU half): the boxes a light's map must cover, fitted every
// frame, snapped to whole texels and quantised so that small camera moves leave them unchanged.
// Plain CPU work, no GL. World space, right-handed, GL clip space (z in [-1, 1]).
#pragma once

#include <array>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

namespace phong {

struct Box {  // world-space axis-aligned box
  glm::vec3 min{0.0f}, max{0.0f};
};

// The 8 corners of the model box transformed by `world`, boxed.
Box worldBox(const glm::mat4& world, glm::vec3 modelMin, glm::vec3 modelMax);

struct ShadowFrustum {
  glm::mat4 view{1.0f}, projection{1.0f};
  glm::mat4 viewProjection() const { return projection * view; }
  // Directional: world size of one map texel; spot/point: its size at distance 1 from the light.
  float texelWorld = 0.0f;
  // Along the light's view (ortho or perspective). Directional: the view is a rotation (its eye
  // at the world origin), so these are depths along the light's direction and may be negative.
  float nearPlane = 0.0f, farPlane = 0.0f;
};

inline constexpr int kMaxCascades = 4;

// How many cascades the receivers' view-depth range [near, far] (> 0) asks: 1 when far/near <= 8,
// then one more each time the ratio grows by 8x (8..64: 2, 64..512: 3), at most kMaxCascades.
int cascadeCount(float nearDepth, float farDepth);

// The count+1 split depths (first = near, last = far) of the practical split:
// lambda * logarithmic + (1 - lambda) * uniform.
std::vector<float> cascadeSplits(float nearDepth, float farDepth, int count, float lambda = 0.75f);

// The view-depth range [near, far] of the receivers' boxes that the camera sees (each box tested
// against the view frustum; depths clamped to the camera's near/far); nullopt when none is in view.
std::optional<glm::vec2> receiverDepths(const glm::mat4& cameraView,
                                        const glm::mat4& cameraProjection, float cameraNear,
                                        float cameraFar, std::span<const Box> receivers);

// The radius step fitDirectional rounds up to: the smallest 2^(k/8), k an integer, >= r (> 0).
float quantiseRadius(float r);

// The stable up vector a light looking along `direction` (unit) is given to glm::lookAt.
glm::vec3 shadowUp(glm::vec3 direction);

// A directional light's orthographic frustum for the slice [sliceNear, sliceFar] of the camera's
// view frustum:
//  - x/y: the slice's bounding sphere (computed in view space: independent of the camera's pose),
//    its radius (with a texel's margin for the snapping) rounded up by quantiseRadius, the centre
//    snapped in light space to whole texels of a mapSize map; shrunk to the receivers' boxes in
//    light space when they cover less (quantised and snapped the same way).
//  - z: from the nearest caster box whose light-space x/y overlaps that square, toward the light,
//    to the farthest receiver/slice point; rounded out to steps of an eighth of the half size.
// The view is glm::lookAt(0, direction, shadowUp(direction)); the projection is glm::ortho's
// matrix with its x/y offset an exact whole number of texels.
ShadowFrustum fitDirectional(glm::vec3 direction, const glm::mat4& cameraView,
                             const glm::mat4& cameraProjection, float sliceNear, float sliceFar,
                             std::span<const Box> receivers, std::span<const Box> casters,
                             int mapSize);

// The field of view (radians) of a square map whose edge lies guardTexels texels beyond a cone of
// half-angle `halfAngle` (radians): 2 * atan(tan(halfAngle) / (1 - 2 * guardTexels / mapSize)).
float guardedFov(float halfAngle, int mapSize, float guardTexels);

// A spot light's perspective frustum: from `position` along spotDirection, its cone (outer angle)
// guardTexels texels inside the map's edge (fov capped below 180 degrees), aspect 1; near/far
// fitted to the boxes within the cone (near at least 1e-3 * far, far at most range when
// range > 0).
ShadowFrustum spotFrustum(glm::vec3 position, glm::vec3 spotDirection, float outerDegrees,
                          float range, std::span<const Box> boxes, int mapSize, float guardTexels);

// The view direction and up vector of a point light's face, in GL cube order +X,-X,+Y,-Y,+Z,-Z.
glm::vec3 pointFaceDirection(int face);
glm::vec3 pointFaceUp(int face);
// The field of view of each of a point light's faces: guardedFov(45 degrees).
float pointFaceFov(int mapSize, float guardTexels);

// A point light's six faces in GL cube order, each a perspective of pointFaceFov: a
// direction on a face's boundary lies guardTexels texels inside its map. One near/far for all six
// (a point's depth in its face is its major-axis distance), fitted to the boxes (near >= 1e-3 *
// far, far <= range when range > 0), the near divided by tan(fov / 2) for the guard band.
std::array<ShadowFrustum, 6> pointFrustums(glm::vec3 position, float range,
                                           std::span<const Box> boxes, int mapSize,
                                           float guardTexels);

// Which face of pointFrustums a direction from the light falls in (major axis; ties X before Y
// before Z), as the fragment shader picks it.
int pointFace(glm::vec3 fromLight);

// Whether a box can cast into or be lit within a frustum (its 8 corners against the 6 clip
// planes of viewProjection: false only when all lie outside one plane).
bool intersects(const ShadowFrustum& f, const Box& b);

}  // namespace phong
