// Draws a Scene with OpenGL ES 3.0: every model, texture, cube texture and shader program is
// uploaded once; draw() renders the visible objects at a moment of the scene's time.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>

#include "formats/diagnostics.h"
#include "gpu/pixels.h"
#include "scene/scene.h"

namespace phong {

// The clear colour: a calm dark blue-grey.
inline constexpr glm::vec3 kClearColour{0.1f, 0.12f, 0.16f};

// V = lookAt(position, target, up).
glm::mat4 viewMatrix(const Camera& camera);
// P = perspective(fovY, camera.aspect or width / height, near, far).
glm::mat4 projectionMatrix(const Camera& camera, int width, int height);

class Renderer {
 public:
  // Uploads everything `scene` uses to the current context. Shader compiler messages, unknown
  // uniforms and objects with more lights than their shader takes go to `out`; returns nothing
  // when there are errors. A shader marked for it (the engine's phong.fs) is also compiled once
  // per light signature of its objects, for speed (see shaders/phong.fs). The renderer keeps
  // its own copy of what it draws, and must be destroyed while its context is current.
  static std::optional<Renderer> create(const Scene& scene, Diagnostics& out);

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  // Clears and draws every visible object, lit as at `seconds`, into the bound framebuffer.
  void draw(const Camera& camera, double seconds, int width, int height);
  void draw(const glm::mat4& view, const glm::mat4& projection, const glm::vec3& eye,
            double seconds, int width, int height);

  // The bound framebuffer's pixels, top row first.
  Pixels readPixels(int width, int height) const { return readFramebuffer(width, height); }

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phong
