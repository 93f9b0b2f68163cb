// The viewer's camera: the course's fly controls over a Camera from SM.txt.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace phong {

// One frame of input, each axis in -1..1 (keys) or pixels (mouse).
struct FlyInput {
  float forward = 0;  // W / S
  float right = 0;    // D / A
  float up = 0;       // E / Q
  float turn = 0;     // Right / Left arrow: yaw
  float tilt = 0;     // Up / Down arrow: pitch
  float mouseDx = 0, mouseDy = 0;
};

class FlyCamera {
 public:
  explicit FlyCamera(const Camera& c);

  // Moves at the camera's SPEED (units/s) and turns at SPEED_ROT (radians/s).
  void update(const FlyInput& in, float seconds);

  glm::vec3 position() const { return position_; }
  glm::vec3 forward() const;
  glm::mat4 view() const;
  Camera camera() const;  // the SM.txt camera, moved

 private:
  Camera base_;
  glm::vec3 position_;
  float yaw_ = 0, pitch_ = 0;  // radians; yaw 0 looks along -Z
};

}  // namespace phong
