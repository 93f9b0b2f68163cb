#include "gpu/render_target.h"

#include <cstdio>

namespace phong {

GLuint boundFramebuffer() {
  GLint bound = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &bound);
  return static_cast<GLuint>(bound);
}

namespace {

std::string hex(unsigned value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", value);
  return text;
}

GLenum depthFormat(DepthAttachment d) {
  return d == DepthAttachment::Depth24Stencil8 ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24;
}

GLenum depthAttachmentPoint(DepthAttachment d) {
  return d == DepthAttachment::Depth24Stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
}

gl::Renderbuffer makeRenderbuffer(GLenum format, int width, int height) {
  gl::Renderbuffer b = gl::Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, b.get());
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return b;
}

gl::Texture makeTexture(GLenum internalFormat, GLenum format, GLenum type, GLint filter, int width,
                        int height) {
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, t.get());
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), width, height, 0, format, type,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

}  // namespace

std::string RenderTarget::describe(const TargetSpec& spec) {
  std::string s = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  std::string parts;
  if (spec.colour == ColourAttachment::Rgba8) parts = "RGBA8";
  if (spec.depth != DepthAttachment::None)
    parts += std::string(parts.empty() ? "" : " + ") +
             (spec.depth == DepthAttachment::Depth24 ? "DEPTH24" : "DEPTH24_STENCIL8");
  return s + " " + (parts.empty() ? "(no attachment)" : parts);
}

std::optional<RenderTarget> RenderTarget::create(const TargetSpec& spec, std::string& error) {
  error.clear();
  const std::string what = "the " + describe(spec) + " framebuffer";
  if (spec.width <= 0 || spec.height <= 0) {
    error = what + ": bad size";
    return std::nullopt;
  }
  if (spec.colour == ColourAttachment::None && spec.depth == DepthAttachment::None) {
    error = what + " has nothing to draw into";
    return std::nullopt;
  }
  GLint maxSize = 0;
  glGetIntegerv(spec.sampled ? GL_MAX_TEXTURE_SIZE : GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (spec.width > maxSize || spec.height > maxSize) {
    error = what + " is larger than this GL allows (" + std::to_string(maxSize) + " a side)";
    return std::nullopt;
  }

  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  RenderTarget t(spec);
  t.framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer_.get());
  if (spec.colour == ColourAttachment::Rgba8) {
    if (spec.sampled) {
      t.colourTexture_ =
          makeTexture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, GL_LINEAR, spec.width, spec.height);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                             t.colourTexture_.get(), 0);
    } else {
      t.colourBuffer_ = makeRenderbuffer(GL_RGBA8, spec.width, spec.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                t.colourBuffer_.get());
    }
  } else {
    const GLenum none = GL_NONE;
    glDrawBuffers(1, &none);
    glReadBuffer(GL_NONE);
  }
  if (spec.depth != DepthAttachment::None) {
    const GLenum point = depthAttachmentPoint(spec.depth);
    if (spec.sampled) {
      const bool stencil = spec.depth == DepthAttachment::Depth24Stencil8;
      t.depthTexture_ = makeTexture(
          depthFormat(spec.depth), stencil ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT,
          stencil ? GL_UNSIGNED_INT_24_8 : GL_UNSIGNED_INT, GL_NEAREST, spec.width, spec.height);
      glFramebufferTexture2D(GL_FRAMEBUFFER, point, GL_TEXTURE_2D, t.depthTexture_.get(), 0);
    } else {
      t.depthBuffer_ = makeRenderbuffer(depthFormat(spec.depth), spec.width, spec.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, point, GL_RENDERBUFFER, t.depthBuffer_.get());
    }
  }
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    error = what + " is incomplete (status " + hex(status) + ")";
    return std::nullopt;
  }
  return t;
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glViewport(0, 0, spec_.width, spec_.height);
}

Pixels RenderTarget::readPixels() const {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  Pixels p = spec_.colour == ColourAttachment::None ? Pixels{}
                                                    : readFramebuffer(spec_.width, spec_.height);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  return p;
}

}  // namespace phong
