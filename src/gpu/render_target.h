// A framebuffer with its colour and depth attachments and its size: what a pass draws into.
#pragma once

#include <optional>
#include <string>

#include "gpu/gl.h"
#include "gpu/pixels.h"

namespace phong {

enum class ColourAttachment { None, Rgba8 };
enum class DepthAttachment { None, Depth24, Depth24Stencil8 };

struct TargetSpec {
  int width = 0, height = 0;
  ColourAttachment colour = ColourAttachment::Rgba8;
  DepthAttachment depth = DepthAttachment::Depth24;
  // Textures a later pass can sample (LINEAR, CLAMP_TO_EDGE colour; NEAREST depth); otherwise
  // renderbuffers, which can only be drawn into and read back.
  bool sampled = false;
};

// The framebuffer bound now (GL_FRAMEBUFFER_BINDING).
GLuint boundFramebuffer();

class RenderTarget {
 public:
  // Makes the attachments and the framebuffer in the current context. On failure `error` names
  // the size and attachments and what failed (a bad size, one past GL's limits, incomplete).
  static std::optional<RenderTarget> create(const TargetSpec& spec, std::string& error);

  // Binds the framebuffer and sets the viewport to the whole target.
  void bind() const;

  const TargetSpec& spec() const { return spec_; }
  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  GLuint framebuffer() const { return framebuffer_.get(); }
  // The sampled target's textures; 0 for a renderbuffer or no attachment.
  GLuint colourTexture() const { return colourTexture_.get(); }
  GLuint depthTexture() const { return depthTexture_.get(); }

  // Its colour pixels, top row first; the framebuffer bound before is bound again.
  Pixels readPixels() const;

  // "960x720 RGBA8 + DEPTH24"
  static std::string describe(const TargetSpec& spec);

 private:
  explicit RenderTarget(const TargetSpec& spec) : spec_(spec) {}
  TargetSpec spec_;
  gl::Framebuffer framebuffer_;
  gl::Renderbuffer colourBuffer_, depthBuffer_;
  gl::Texture colourTexture_, depthTexture_;
};

}  // namespace phong
