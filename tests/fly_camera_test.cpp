#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "app/fly_camera.h"

namespace {

phong::Camera lookingDownMinusZ() {
  phong::Camera c;
  c.position = {0, 1, 5};
  c.target = {0, 1, 0};
  c.speed = 2.0f;
  c.rotationSpeed = 1.0f;
  return c;
}

void expectNear(glm::vec3 a, glm::vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-5f);
  EXPECT_NEAR(a.y, b.y, 1e-5f);
  EXPECT_NEAR(a.z, b.z, 1e-5f);
}

}  // namespace

TEST(FlyCamera, StartsLookingAtTheTarget) {
  phong::FlyCamera cam(lookingDownMinusZ());
  expectNear(cam.forward(), {0, 0, -1});
  expectNear(cam.position(), {0, 1, 5});
}

TEST(FlyCamera, MovesAtTheSceneSpeed) {
  phong::FlyCamera cam(lookingDownMinusZ());
  phong::FlyInput w;
  w.forward = 1;
  cam.update(w, 0.5f);  // 2 units/s for half a second
  expectNear(cam.position(), {0, 1, 4});
  phong::FlyInput d;
  d.right = 1;
  cam.update(d, 1.0f);
  expectNear(cam.position(), {2, 1, 4});
  phong::FlyInput e;
  e.up = -1;  // Q
  cam.update(e, 0.25f);
  expectNear(cam.position(), {2, 0.5f, 4});
}

TEST(FlyCamera, TurnsAtTheSceneTurnSpeed) {
  phong::FlyCamera cam(lookingDownMinusZ());
  phong::FlyInput right;
  right.turn = 1;
  cam.update(right, 3.14159265f / 2);  // 1 rad/s for a quarter turn
  expectNear(cam.forward(), {1, 0, 0});
  phong::FlyInput up;
  up.tilt = 1;
  cam.update(up, 10.0f);  // clamped short of straight up
  EXPECT_LT(cam.forward().y, 1.0f);
  EXPECT_GT(cam.forward().y, 0.99f);
}
