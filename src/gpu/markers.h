// Small solid markers at light positions, drawn in each light's colour (the viewer's L key).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace phong {

struct Marker {
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};
  float size = 0.1f;  // half the side of the cube, in world units
};

// A marker at every light that has a position, as it stands at `seconds`, about the same size
// on screen seen from `eye`.
std::vector<Marker> lightMarkers(const Scene& scene, double seconds, glm::vec3 eye);

class MarkerPainter {
 public:
  // Needs a current GL ES 3.0 context.
  static std::optional<MarkerPainter> create(std::string& error);
  MarkerPainter(MarkerPainter&&) noexcept;
  MarkerPainter& operator=(MarkerPainter&&) noexcept;
  ~MarkerPainter();

  void draw(const glm::mat4& viewProjection, std::span<const Marker> markers);

 private:
  struct State;
  explicit MarkerPainter(std::unique_ptr<State> s);
  std::unique_ptr<State> state_;
};

}  // namespace phong
