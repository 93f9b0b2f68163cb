// A headless OpenGL ES 3.0 context (EGL, no window, no display server) with an offscreen
// framebuffer to draw into and read back.
#pragma once

#include <memory>
#include <optional>
#include <string>

namespace phong {

class RenderTarget;

class GlContext {
 public:
  // Makes a context and an RGBA8 + DEPTH24 framebuffer of width x height (no multisampling, so
  // pixels are exact), makes it current and binds the framebuffer. On failure `error` names what
  // was tried and what failed.
  static std::optional<GlContext> createHeadless(int width, int height, std::string& error);

  GlContext(GlContext&&) noexcept;
  GlContext& operator=(GlContext&&) noexcept;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  ~GlContext();

  int width() const;
  int height() const;
  // Its framebuffer, which passes draw into when they name no target of their own.
  const RenderTarget& target() const;
  // "OpenGL ES 3.2 Mesa 24.0.5 (llvmpipe (LLVM 17.0.6, 256 bits))"
  std::string description() const;
  // Makes the context current on this thread and binds its framebuffer.
  bool makeCurrent();

 private:
  struct State;
  explicit GlContext(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace phong
