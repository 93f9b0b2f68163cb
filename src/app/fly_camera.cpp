#include "app/fly_camera.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace phong {
namespace {
constexpr float kMaxPitch = 1.55f;     // just short of straight up or down
constexpr float kMouseRadians = 0.004f;  // per pixel of drag
}  // namespace

FlyCamera::FlyCamera(const Camera& c) : base_(c), position_(c.position) {
  glm::vec3 d = glm::normalize(c.target - c.position);
  yaw_ = std::atan2(d.x, -d.z);
  pitch_ = std::asin(glm::clamp(d.y, -1.0f, 1.0f));
}

glm::vec3 FlyCamera::forward() const {
  return {std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), -std::cos(pitch_) * std::cos(yaw_)};
}

void FlyCamera::update(const FlyInput& in, float seconds) {
  yaw_ += (in.turn * base_.rotationSpeed * seconds) + in.mouseDx * kMouseRadians;
  pitch_ += (in.tilt * base_.rotationSpeed * seconds) - in.mouseDy * kMouseRadians;
  pitch_ = glm::clamp(pitch_, -kMaxPitch, kMaxPitch);
  const glm::vec3 up(0, 1, 0);
  const glm::vec3 f = forward();
  const glm::vec3 r = glm::normalize(glm::cross(f, up));
  position_ += (f * in.forward + r * in.right + up * in.up) * base_.speed * seconds;
}

glm::mat4 FlyCamera::view() const {
  return glm::lookAt(position_, position_ + forward(), glm::vec3(0, 1, 0));
}

Camera FlyCamera::camera() const {
  Camera c = base_;
  c.position = position_;
  c.target = position_ + forward();
  c.up = glm::vec3(0, 1, 0);
  return c;
}

}  // namespace phong
