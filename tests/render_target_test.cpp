// Render targets (gpu/render_target.h) and passes (gpu/pass.h): sizes, attachments, errors, and
// a pass drawn into a target of its own giving the frame drawn into the context's framebuffer.
#include "gpu/render_target.h"

#include <gtest/gtest.h>

#include <string>

#include "gpu/gl.h"
#include "gpu/pass.h"
#include "probe.h"

namespace phong {
namespace {

class Targets : public test::HeadlessScene {
 protected:
  Targets() : HeadlessScene(48, "render target test") {}

  static GLint attachmentType(GLenum attachment) {
    GLint type = GL_NONE;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    return type;
  }
  static GLint bound() {
    GLint fb = 0;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fb);
    return fb;
  }
  std::filesystem::path defaultScene() const {
    return std::filesystem::path(PHONG_SOURCE_DIR) / "scenes/tarea10/SM.txt";
  }
};

TEST_F(Targets, HaveTheSizeAndAttachmentsAskedFor) {
  struct Case {
    TargetSpec spec;
    GLint colour, depth, stencil;
  };
  const Case cases[] = {
      {{31, 17, ColourAttachment::Rgba8, DepthAttachment::Depth24, false},
       GL_RENDERBUFFER,
       GL_RENDERBUFFER,
       GL_NONE},
      {{31, 17, ColourAttachment::Rgba8, DepthAttachment::Depth24, true},
       GL_TEXTURE,
       GL_TEXTURE,
       GL_NONE},
      {{8, 64, ColourAttachment::Rgba8, DepthAttachment::Depth24Stencil8, false},
       GL_RENDERBUFFER,
       GL_RENDERBUFFER,
       GL_RENDERBUFFER},
      {{8, 64, ColourAttachment::Rgba8, DepthAttachment::Depth24Stencil8, true},
       GL_TEXTURE,
       GL_TEXTURE,
       GL_TEXTURE},
      {{64, 64, ColourAttachment::None, DepthAttachment::Depth24, true},
       GL_NONE,
       GL_TEXTURE,
       GL_NONE},
      {{5, 3, ColourAttachment::Rgba8, DepthAttachment::None, true}, GL_TEXTURE, GL_NONE, GL_NONE},
  };
  for (const Case& c : cases) {
    const std::string what = RenderTarget::describe(c.spec) + (c.spec.sampled ? " sampled" : "");
    std::string error;
    const GLint before = bound();
    std::optional<RenderTarget> t = RenderTarget::create(c.spec, error);
    ASSERT_TRUE(t) << what << ": " << error;
    EXPECT_EQ(bound(), before) << what << ": create() leaves the bound framebuffer as it was";
    EXPECT_EQ(t->width(), c.spec.width);
    EXPECT_EQ(t->height(), c.spec.height);
    EXPECT_EQ(t->colourTexture() != 0, c.colour == GL_TEXTURE) << what;
    EXPECT_EQ(t->depthTexture() != 0, c.depth == GL_TEXTURE) << what;
    t->bind();
    EXPECT_EQ(bound(), static_cast<GLint>(t->framebuffer()));
    GLint viewport[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    EXPECT_EQ(viewport[2], c.spec.width) << what;
    EXPECT_EQ(viewport[3], c.spec.height) << what;
    EXPECT_EQ(attachmentType(GL_COLOR_ATTACHMENT0), c.colour) << what;
    EXPECT_EQ(attachmentType(GL_DEPTH_ATTACHMENT), c.depth) << what;
    EXPECT_EQ(attachmentType(GL_STENCIL_ATTACHMENT), c.stencil) << what;
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER),
              static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    const Pixels p = t->readPixels();
    EXPECT_EQ(p.width, c.colour == GL_NONE ? 0 : c.spec.width) << what;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << what;
    context_->makeCurrent();
  }
}

TEST_F(Targets, BadSpecsAreRefusedWithTheReason) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  struct Case {
    TargetSpec spec;
    const char* says;
  };
  const Case cases[] = {
      {{0, 16}, "the 0x16 RGBA8 + DEPTH24 framebuffer: bad size"},
      {{16, -2}, "the 16x-2 RGBA8 + DEPTH24 framebuffer: bad size"},
      {{16, 16, ColourAttachment::None, DepthAttachment::None},
       "the 16x16 (no attachment) framebuffer has nothing to draw into"},
      {{maxSize + 1, 4, ColourAttachment::Rgba8, DepthAttachment::Depth24, true},
       "is larger than this GL allows"},
  };
  for (const Case& c : cases) {
    std::string error;
    EXPECT_FALSE(RenderTarget::create(c.spec, error)) << c.says;
    EXPECT_NE(error.find(c.says), std::string::npos) << error;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(Targets, ALitPassIntoATargetIsTheFrameOfTheWindow) {
  ASSERT_TRUE(loadAndUpload(defaultScene()));
  const View view = View::of(scene_->camera, 2.5, size_, size_);
  renderer_->draw(view);
  const Pixels direct = renderer_->readPixels(size_, size_);

  std::string error;
  std::optional<RenderTarget> target = RenderTarget::create(
      {size_, size_, ColourAttachment::Rgba8, DepthAttachment::Depth24, true}, error);
  ASSERT_TRUE(target) << error;
  renderer_->draw(Pass{view, PassMode::Lit, &*target});
  EXPECT_EQ(target->readPixels().rgba, direct.rgba);
  EXPECT_EQ(bound(), static_cast<GLint>(target->framebuffer())) << "the pass binds its target";

  // A depth pass writes depth only: the colour stays as cleared before it.
  target->bind();
  glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  Pass depth{view, PassMode::Depth, &*target};
  depth.clear = false;
  glClearDepthf(1.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  renderer_->draw(depth);
  const Pixels afterDepth = target->readPixels();
  for (size_t i = 0; i < afterDepth.rgba.size(); i += 4)
    ASSERT_TRUE(afterDepth.rgba[i] == 255 && afterDepth.rgba[i + 1] == 0 &&
                afterDepth.rgba[i + 2] == 255)
        << "pixel " << i / 4 << " was written by a depth pass";
  // ... and a lit pass after it, not clearing, draws only what is in front of that depth: the
  // same frame where the scene covers the view (its sky included).
  Pass lit{view, PassMode::Lit, &*target};
  lit.clear = false;
  renderer_->draw(lit);
  EXPECT_EQ(target->readPixels().rgba, direct.rgba);
  context_->makeCurrent();
}

}  // namespace
}  // namespace phong
