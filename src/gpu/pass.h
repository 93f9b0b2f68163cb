// A pass: one drawing of the scene from one view, in one mode, into one target.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace phong {

class RenderTarget;

// Where the scene is seen from, and when.
struct View {
  glm::mat4 view{1.0f}, projection{1.0f};
  glm::vec3 eye{0.0f};
  double seconds = 0.0;  // scene time: where the moving lights are
  int width = 0, height = 0;
  float nearPlane = 0.1f, farPlane = 500.0f;  // the projection's

  // The camera's view of a width x height frame at `seconds`.
  static View of(const Camera& camera, double seconds, int width, int height);
};

enum class PassMode {
  Lit,    // the picture: every visible object with its program and states
  Stats,  // frame statistics: no blending, depth test and culling as the pass says
  Depth,   // depth only: no colour writes
  Shadow,  // depth only, of the objects that cast shadows, both faces (gpu/shadow_maps.h)
};

struct Pass {
  View view;
  PassMode mode = PassMode::Lit;
  const RenderTarget* target = nullptr;  // nullptr: the framebuffer bound now (a window's, say)
  bool clear = true;                     // colour to kClearColour (Lit) or 0 (Stats), depth to 1
  glm::ivec2 origin{0};                  // the viewport's corner in the target
  // Stats only: whether the objects' own depth test and culling stay on.
  bool depthTest = true, culling = true;
};

// Binds the pass's target (if it names one), sets the viewport to the view's size and clears what
// the pass says: a pass's owner does this once, however many draws the pass takes.
void beginPass(const Pass& pass);

}  // namespace phong
