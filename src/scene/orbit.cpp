#include "scene/orbit.h"

#include <cmath>
#include <numbers>

namespace phong {

namespace {

// `v` turned by `angle` radians about +Y (right-handed: +X towards -Z).
glm::vec3 turned(const glm::vec3& v, double angle) {
  const float c = static_cast<float>(std::cos(angle)), s = static_cast<float>(std::sin(angle));
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

}  // namespace

Camera orbitCamera(const Camera& camera, double period, double t) {
  // The turns already made are dropped first, so that a long time keeps its precision.
  const double turns = t / period - std::floor(t / period);
  const double angle = 2.0 * std::numbers::pi * turns;
  Camera c = camera;
  c.position = camera.target + turned(camera.position - camera.target, angle);
  c.up = turned(camera.up, angle);
  return c;
}

}  // namespace phong
