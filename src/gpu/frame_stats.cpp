// Renderer::frameStats: which pixels each object owns in a frame, and why one owns none.
#include <algorithm>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <utility>
#include <vector>

#include "gpu/gl.h"
#include "gpu/pixels.h"
#include "gpu/program.h"
#include "gpu/render_target.h"
#include "gpu/renderer.h"
#include "gpu/renderer_impl.h"

namespace phong {

const char* describe(Hidden h) {
  switch (h) {
    case Hidden::No:
      return "visible";
    case Hidden::NotVisible:
      return "hidden by VISIBLE 0";
    case Hidden::NotDrawn:
      return "not drawn: it has no model";
    case Hidden::BehindCamera:
      return "behind the camera";
    case Hidden::TooNear:
      return "nearer to the camera than NEAR";
    case Hidden::BeyondFar:
      return "beyond the camera's FAR";
    case Hidden::OutsideView:
      return "outside the view (beside, above or below it)";
    case Hidden::Culled:
      return "every face toward the camera is culled (CULLING on: clockwise winding, or the "
             "camera is inside it)";
    case Hidden::Discarded:
      return "its shaders give no fragment even drawn alone (discard, or the vertex shader moves "
             "it out of view)";
    case Hidden::Covered:
      return "covered by other objects";
    case Hidden::Transparent:
      return "every pixel it draws has alpha 0 (BLEND on: its texture's alpha)";
  }
  return "?";
}

namespace {

void genQueries(GLsizei n, GLuint* ids) { glGenQueries(n, ids); }
void deleteQueries(GLsizei n, const GLuint* ids) { glDeleteQueries(n, ids); }
using Query = gl::Handle<gl::detail::Batched<genQueries, deleteQueries>>;

// A full-screen triangle writing u_id / 255 into red: where the stencil test lets it.
constexpr const char* kIdVs =
    "#version 300 es\n"
    "void main() {\n"
    "  float x = gl_VertexID == 1 ? 3.0 : -1.0, y = gl_VertexID == 2 ? 3.0 : -1.0;\n"
    "  gl_Position = vec4(x, y, 0.0, 1.0);\n"
    "}\n";
constexpr const char* kIdFs =
    "#version 300 es\n"
    "precision highp float;\n"
    "uniform float u_id;\n"
    "out vec4 colour;\n"
    "void main() { colour = vec4(u_id / 255.0, 0.0, 0.0, 1.0); }\n";

// Where the axis-aligned box lo..hi, placed by `world`, lies for the camera, when it is wholly
// outside the view volume; Hidden::No when some of it may be inside.
Hidden whereOutside(glm::vec3 lo, glm::vec3 hi, const glm::mat4& worldView,
                    const glm::mat4& projection, float nearPlane, float farPlane) {
  bool behind = true, tooNear = true, beyond = true;
  bool left = true, right = true, below = true, above = true;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    const glm::vec4 v = worldView * glm::vec4(corner, 1.0f);
    const float distance = -v.z;  // along the view direction
    behind &= distance <= 0.0f;
    tooNear &= distance < nearPlane;
    beyond &= distance > farPlane;
    const glm::vec4 c = projection * v;
    left &= c.x < -c.w;
    right &= c.x > c.w;
    below &= c.y < -c.w;
    above &= c.y > c.w;
  }
  if (behind) return Hidden::BehindCamera;
  if (tooNear) return Hidden::TooNear;
  if (beyond) return Hidden::BeyondFar;
  if (left || right || below || above) return Hidden::OutsideView;
  return Hidden::No;
}

}  // namespace

std::vector<ObjectStats> Renderer::frameStats(const View& view) {
  Impl& r = *impl_;
  const int width = view.width, height = view.height;
  r.prepareFrame(view);
  const FrameValues frame = r.frameValues(view);
  std::vector<ObjectStats> stats(r.objects.size());
  for (size_t i = 0; i < stats.size(); ++i) {
    stats[i].object = i;
    stats[i].hidden = Hidden::NotDrawn;  // until an item says otherwise
  }

  GLint previousFramebuffer = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previousFramebuffer);
  std::string error;
  const std::optional<RenderTarget> target = RenderTarget::create(
      {width, height, ColourAttachment::Rgba8, DepthAttachment::Depth24Stencil8}, error);
  if (!target) return stats;
  Pass pass{view, PassMode::Stats, &*target};

  const ShaderProgram* idProgram = r.programCache.get({"stats", ""}, [] {
    Diagnostics ignored;
    Shader idShader;
    idShader.vsPath = "stats.vs";
    idShader.fsPath = "stats.fs";
    idShader.vsSource = kIdVs;
    idShader.fsSource = kIdFs;
    return ShaderProgram::build(idShader, ignored);
  });
  const GLint idLocation = idProgram ? glGetUniformLocation(idProgram->id(), "u_id") : -1;
  const gl::VertexArray idVao = gl::VertexArray::create();  // empty: vertices from gl_VertexID
  const size_t pixelCount = static_cast<size_t>(width) * static_cast<size_t>(height);

  // Red of each pixel after one full-screen pass per stencil value 1..count: the value there.
  auto readStencil = [&](int count) {
    std::vector<uint8_t> values(pixelCount, 0);
    if (!idProgram) return values;
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glUseProgram(idProgram->id());
    glBindVertexArray(idVao.get());
    for (int k = 1; k <= count; ++k) {
      glStencilFunc(GL_EQUAL, k, 0xFF);
      glUniform1f(idLocation, static_cast<float>(k));
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    const Pixels p = readFramebuffer(width, height);
    for (size_t i = 0; i < pixelCount; ++i) values[i] = p.rgba[i * 4];
    return values;
  };
  auto clearAll = [&] { beginPass(pass); };

  // Whether any sample of `item` passes, drawn with its states as overridden.
  auto anySample = [&](const Impl::Item& item) {
    Query query = Query::create();
    glBeginQuery(GL_ANY_SAMPLES_PASSED, query.get());
    r.drawObject(item, pass, frame);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint passed = 0;
    glGetQueryObjectuiv(query.get(), GL_QUERY_RESULT, &passed);
    return passed != 0;
  };

  // The front object per pixel (index into items, or -1), in batches of 255 stencil values;
  // every other object still draws (stencil 0) so that it hides what is behind it.
  std::vector<int> front(pixelCount, -1);
  std::vector<uint8_t> alpha(pixelCount, 0);
  const size_t itemCount = r.items.size();
  for (size_t base = 0; base == 0 || base < itemCount; base += 255) {
    clearAll();
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    for (size_t i = 0; i < itemCount; ++i) {
      const Impl::Item& item = r.items[i];
      if (!item.object.visible) continue;
      const bool inBatch = i >= base && i < base + 255;
      glStencilFunc(GL_ALWAYS, inBatch ? static_cast<GLint>(i - base + 1) : 0, 0xFF);
      if (base == 0)
        stats[item.sceneIndex].anySamplePassed = anySample(item);
      else
        r.drawObject(item, pass, frame);
    }
    const Pixels drawn = readFramebuffer(width, height);
    const int batch =
        static_cast<int>(std::min<size_t>(255, itemCount - std::min(base, itemCount)));
    const std::vector<uint8_t> ids = readStencil(batch);
    for (size_t p = 0; p < pixelCount; ++p)
      if (ids[p] != 0) {
        front[p] = static_cast<int>(base) + ids[p] - 1;
        alpha[p] = drawn.rgba[p * 4 + 3];
      }
  }
  for (size_t p = 0; p < pixelCount; ++p) {
    if (front[p] < 0) continue;
    const Impl::Item& item = r.items[static_cast<size_t>(front[p])];
    ObjectStats& s = stats[item.sceneIndex];
    ++s.pixels;
    if (!r.states[static_cast<size_t>(item.object.shader)].blend || alpha[p] > 0) ++s.visiblePixels;
  }

  // Why each object without a visible pixel has none.
  for (size_t i = 0; i < itemCount; ++i) {
    const Impl::Item& item = r.items[i];
    ObjectStats& s = stats[item.sceneIndex];
    s.hidden = Hidden::No;
    if (!item.object.visible) {
      s.hidden = Hidden::NotVisible;
      continue;
    }
    if (s.pixels > 0) {
      if (s.visiblePixels == 0) s.hidden = Hidden::Transparent;
      continue;
    }
    const RenderStates& states = r.states[static_cast<size_t>(item.object.shader)];
    if (!s.anySamplePassed) {
      s.hidden = whereOutside(item.boundsMin, item.boundsMax, view.view * item.object.world(),
                              view.projection, view.nearPlane, view.farPlane);
      if (s.hidden != Hidden::No) continue;
    }
    // Drawn alone, without the depth test: does it give samples, and where?
    clearAll();
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    pass.depthTest = false;
    if (anySample(item)) {
      s.hidden = Hidden::Covered;
      const std::vector<uint8_t> mask = readStencil(1);
      std::map<size_t, long> by;
      for (size_t p = 0; p < pixelCount; ++p)
        if (mask[p] != 0 && front[p] >= 0) ++by[r.items[static_cast<size_t>(front[p])].sceneIndex];
      s.coveredBy.assign(by.begin(), by.end());
      std::stable_sort(s.coveredBy.begin(), s.coveredBy.end(),
                       [](const auto& a, const auto& b) { return a.second > b.second; });
    } else {
      pass.culling = false;
      s.hidden = states.culling && anySample(item) ? Hidden::Culled : Hidden::Discarded;
    }
    pass.depthTest = pass.culling = true;
  }

  glDepthMask(GL_TRUE);
  glDisable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previousFramebuffer));
  return stats;
}

}  // namespace phong
