#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene.h"

namespace phong {

LightState lightAt(const Light& light, double seconds) {
  LightState s;
  s.type = light.type;
  s.color = light.color;
  s.specularColor = light.specularColor;
  s.range = light.range;
  if (light.type == LightType::Directional) {
    s.direction = glm::normalize(light.posDir);
    return s;
  }
  s.position = light.posDir;
  if (light.motion == Motion::Circle) {
    const double a = double(light.speed) * seconds * (3.14159265358979323846 / 180.0);
    s.position += light.radius * glm::vec3(float(std::cos(a)), 0.0f, float(std::sin(a)));
  }
  s.spotDirection = glm::normalize(light.spotDirection);
  s.cosInner = std::cos(glm::radians(light.spotInner));
  s.cosOuter = std::cos(glm::radians(light.spotOuter));
  return s;
}

glm::mat4 Object::world() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
  m = glm::rotate(m, rotation.y, glm::vec3(0, 1, 0));
  m = glm::rotate(m, rotation.x, glm::vec3(1, 0, 0));
  m = glm::rotate(m, rotation.z, glm::vec3(0, 0, 1));
  return glm::scale(m, scale);
}

}  // namespace phong
