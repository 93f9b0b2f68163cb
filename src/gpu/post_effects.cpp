#include "gpu/post_effects.h"

#include <algorithm>
#include <glm/geometric.hpp>

#include "gpu/renderer.h"
#include "gpu/uniform_values.h"

namespace phong {

namespace {

// x, y, z, u, v: the whole target, as a triangle strip.
constexpr float kQuad[] = {-1, -1, 0, 0, 0, 1, -1, 0, 1, 0, -1, 1, 0, 0, 1, 1, 1, 0, 1, 1};

// Points `program`'s position and uv attributes at the bound array buffer's x, y, z, u, v.
void bindQuadAttributes(const ShaderProgram& program) {
  const GLsizei stride = 5 * sizeof(float);
  if (GLint at = program.attribute(AttributeRole::Position); at >= 0) {
    glEnableVertexAttribArray(static_cast<GLuint>(at));
    glVertexAttribPointer(static_cast<GLuint>(at), 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  }
  if (GLint at = program.attribute(AttributeRole::Uv); at >= 0) {
    glEnableVertexAttribArray(static_cast<GLuint>(at));
    glVertexAttribPointer(static_cast<GLuint>(at), 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
  }
}

}  // namespace

PostEffects PostEffects::create(const Scene& scene, Diagnostics& out) {
  PostEffects fx;
  fx.focus_ = glm::length(scene.camera.target - scene.camera.position);
  fx.quad_ = gl::Buffer::create();
  glBindBuffer(GL_ARRAY_BUFFER, fx.quad_.get());
  glBufferData(GL_ARRAY_BUFFER, sizeof(kQuad), kQuad, GL_STATIC_DRAW);
  GLfloat pointSizes[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, pointSizes);
  fx.widestPoint_ = std::max(static_cast<int>(pointSizes[1]), 1);
  for (const Shader& shader : scene.effectShaders) {
    Diagnostics messages;
    fx.programs_.push_back(ShaderProgram::build(shader, messages));
    for (Diagnostic d : messages.items()) {
      if (!scene.effectsNeeded && d.severity == Severity::Error) d.severity = Severity::Warning;
      out.add(std::move(d));
    }
    gl::VertexArray vao = gl::VertexArray::create();
    if (const std::optional<ShaderProgram>& p = fx.programs_.back()) {
      glBindVertexArray(vao.get());
      glBindBuffer(GL_ARRAY_BUFFER, fx.quad_.get());
      bindQuadAttributes(*p);
      glBindVertexArray(0);
    }
    fx.quads_.push_back(std::move(vao));
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return fx;
}

bool PostEffects::drawable(const PostEffect& effect) const {
  if (effect.passes.empty() || effect.divisors.empty()) return false;
  for (const EffectPass& p : effect.passes)
    if (!program(static_cast<size_t>(p.shader))) return false;
  return true;
}

const ShaderProgram* PostEffects::program(size_t index) const {
  return index < programs_.size() && programs_[index] ? &*programs_[index] : nullptr;
}

const RenderTarget* PostEffects::target(int number, int divisor, int width, int height,
                                        std::string& error) {
  if (width != width_ || height != height_) {
    targets_.clear();
    grids_.clear();
    width_ = width;
    height_ = height;
  }
  const int w = std::max(width / std::max(divisor, 1), 1);
  const int h = std::max(height / std::max(divisor, 1), 1);
  const auto key = std::make_tuple(number, w, h);
  if (auto it = targets_.find(key); it != targets_.end()) return &it->second;
  TargetSpec spec{w, h, ColourAttachment::Rgba8, DepthAttachment::Depth24, true};
  std::optional<RenderTarget> made = RenderTarget::create(spec, error);
  if (!made) {
    error = "effect target " + std::to_string(number) + ": " + error;
    return nullptr;
  }
  ++made_;
  return &targets_.emplace(key, std::move(*made)).first->second;
}

bool PostEffects::draw(Renderer& renderer, const PostEffect& effect, const View& view,
                       GLuint screen, std::string& error) {
  if (!makeTargets(effect, view, error)) return false;
  Pass scene{view};
  scene.target = used_[0];
  renderer.draw(scene);
  runPasses(effect, view, screen);
  return true;
}

bool PostEffects::drawPasses(const PostEffect& effect, const View& view, GLuint screen,
                             std::string& error) {
  if (!makeTargets(effect, view, error)) return false;
  runPasses(effect, view, screen);
  return true;
}

bool PostEffects::makeTargets(const PostEffect& effect, const View& view, std::string& error) {
  if (!drawable(effect)) {
    error = "the effect " + effect.name + " cannot be drawn: its shaders did not build";
    return false;
  }
  used_.clear();
  for (size_t n = 0; n < effect.divisors.size(); ++n) {
    const RenderTarget* t =
        target(static_cast<int>(n + 1), effect.divisors[n], view.width, view.height, error);
    if (!t) return false;
    used_.push_back(t);
  }
  return true;
}

void PostEffects::runPasses(const PostEffect& effect, const View& view, GLuint screen) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_FALSE);
  for (const EffectPass& pass : effect.passes) {
    const RenderTarget* into =
        pass.target > 0 ? used_[static_cast<size_t>(pass.target - 1)] : nullptr;
    drawPass(pass, view, into, screen);
  }
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  for (GLuint unit = 0; unit <= kPassInputs; ++unit) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindFramebuffer(GL_FRAMEBUFFER, screen);
  glViewport(0, 0, view.width, view.height);
}

bool PostEffects::blitInput(const EffectPass& pass, GLuint into, int width, int height) const {
  const PassInput& in = pass.inputs[0];
  if (in.kind != InputKind::Colour || in.fbo < 1 || static_cast<size_t>(in.fbo) > used_.size())
    return false;
  const RenderTarget& from = *used_[static_cast<size_t>(in.fbo - 1)];
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);  // a multisampled framebuffer takes no blit
  if (samples != 0 || from.width() != width || from.height() != height) return false;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from.framebuffer());
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, into);
  return true;
}

const GridMesh& PostEffects::grid(const EffectPass& pass, int width, int height) {
  const int cell = std::clamp(pass.grid, 1, widestPoint_);
  const auto key = std::make_tuple(pass.shader, cell, width, height);
  if (auto it = grids_.find(key); it != grids_.end()) return it->second;
  GridMesh mesh{gl::VertexArray::create(), gl::Buffer::create(), cell, (width + cell - 1) / cell,
                (height + cell - 1) / cell};
  // x, y, z, u, v as the quad's: the centre in the grid's viewport (whole cells), on the target.
  std::vector<float> points;
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  const float across = static_cast<float>(mesh.columns * cell),
              up = static_cast<float>(mesh.rows * cell);
  for (int j = 0; j < mesh.rows; ++j)
    for (int i = 0; i < mesh.columns; ++i) {
      const float x = (static_cast<float>(i) + 0.5f) * static_cast<float>(cell);
      const float y = (static_cast<float>(j) + 0.5f) * static_cast<float>(cell);
      points.insert(points.end(),
                    {2.0f * x / across - 1.0f, 2.0f * y / up - 1.0f, 0.0f, x / w, y / h});
    }
  glBindVertexArray(mesh.vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, mesh.points.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(points.size() * sizeof(float)),
               points.data(), GL_STATIC_DRAW);
  bindQuadAttributes(*programs_[static_cast<size_t>(pass.shader)]);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return grids_.emplace(key, std::move(mesh)).first->second;
}

void PostEffects::drawPass(const EffectPass& pass, const View& view, const RenderTarget* into,
                           GLuint screen) {
  const ShaderProgram& program = *programs_[static_cast<size_t>(pass.shader)];
  EffectFrame frame{view.width, view.height, view.nearPlane, view.farPlane, focus_};
  if (into) {
    into->bind();
    frame.width = into->width();
    frame.height = into->height();
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, screen);
    glViewport(0, 0, view.width, view.height);
  }
  if (pass.draw == PassDraw::Copy &&
      blitInput(pass, into ? into->framebuffer() : screen, frame.width, frame.height))
    return;
  if (pass.draw == PassDraw::AddGrid) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
  } else {
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  for (size_t i = 0; i < kPassInputs; ++i) {
    const PassInput& in = pass.inputs[i];
    GLuint texture = 0;
    if (in.kind != InputKind::None && in.fbo >= 1 && static_cast<size_t>(in.fbo) <= used_.size()) {
      const RenderTarget& t = *used_[static_cast<size_t>(in.fbo - 1)];
      texture = in.kind == InputKind::Colour ? t.colourTexture() : t.depthTexture();
    }
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(i));
    glBindTexture(GL_TEXTURE_2D, texture);
  }
  // A sampler given no input reads the unit after them: nothing there, so black.
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(kPassInputs));
  glBindTexture(GL_TEXTURE_2D, 0);
  glUseProgram(program.id());
  FrameUniforms frameUniforms;
  frameUniforms.time = static_cast<float>(view.seconds);
  PassUniforms passUniforms;
  passUniforms.view = view.view;
  passUniforms.projection = view.projection;
  passUniforms.viewProjection = view.projection * view.view;
  passUniforms.eye = view.eye;
  const ObjectUniforms object;
  EffectUniforms values = effectUniforms(pass, frame);
  const GridMesh* mesh =
      pass.draw == PassDraw::AddGrid ? &grid(pass, frame.width, frame.height) : nullptr;
  if (mesh) values.cell = static_cast<float>(mesh->cell);
  for (const UniformSlot& u : program.uniforms()) {
    if (isEffectMeaning(u.role) && isSamplerShape(meaningOf(u.role).shape)) {
      // A sampler reads the pass input its meaning names; an array, the inputs from there on.
      const std::optional<size_t> at = effectInputPosition(u.role, u.index, pass.inputs);
      std::vector<GLint> units;
      for (GLint k = 0; k < std::max(u.size, 1); ++k)
        units.push_back(at ? static_cast<GLint>(*at) + k : static_cast<GLint>(kPassInputs));
      glUniform1iv(u.location, static_cast<GLsizei>(units.size()), units.data());
      continue;
    }
    setUniform(u, {frameUniforms, passUniforms, object, values});
  }
  if (mesh) {
    // Whole cells, those at the right and top reaching past the target, cut off at its edges.
    glViewport(0, 0, mesh->columns * mesh->cell, mesh->rows * mesh->cell);
    glScissor(0, 0, frame.width, frame.height);
    glEnable(GL_SCISSOR_TEST);
    glBindVertexArray(mesh->vao.get());
    glDrawArrays(GL_POINTS, 0, mesh->columns * mesh->rows);
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, frame.width, frame.height);
    glDisable(GL_BLEND);
  } else {
    glBindVertexArray(quads_[static_cast<size_t>(pass.shader)].get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }
  glBindVertexArray(0);
}

bool drawFrame(Renderer& renderer, const EffectChoice& choice, const View& view,
               std::string& error) {
  if (!choice.effects || !choice.effect) {
    renderer.draw(view);
    return true;
  }
  return choice.effects->draw(renderer, *choice.effect, view, boundFramebuffer(), error);
}

}  // namespace phong
