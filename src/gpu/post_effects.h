// Post effects on the GPU: each effect shader's program, the targets its passes draw into (made
// once per frame size, remade when it changes), and per pass one quad, a blit or a grid
// (PassDraw). The scene is drawn into target 1 by the Renderer, which knows nothing of effects.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "formats/diagnostics.h"
#include "gpu/gl.h"
#include "gpu/pass.h"
#include "gpu/program.h"
#include "gpu/render_target.h"
#include "scene/scene.h"

namespace phong {

class Renderer;

// A grid of square cells from a target's bottom left corner, the last ones reaching past its
// edges: a point at each cell's centre, with the attributes of one effect shader.
struct GridMesh {
  gl::VertexArray vao;
  gl::Buffer points;
  int cell = 0, columns = 0, rows = 0;
};

class PostEffects {
 public:
  // Builds the programs of scene.effectShaders in the current context. Their compiler messages
  // go to `out`: errors when the scene needs its effects (Scene::effectsNeeded), else warnings,
  // and an effect that uses a broken shader is not drawn.
  static PostEffects create(const Scene& scene, Diagnostics& out);

  // Whether every pass of `effect` (one of the scene's, its data perhaps edited) has a program.
  bool drawable(const PostEffect& effect) const;
  // The program of effect shader `index`, or nullptr when it did not build.
  const ShaderProgram* program(size_t index) const;

  // Draws `view` of the scene through `effect` into the framebuffer `screen` (a GL name; its
  // viewport the view's size): the scene into target 1, then each pass into its target. False,
  // with `error`, when it is not drawable or a target cannot be made.
  bool draw(Renderer& renderer, const PostEffect& effect, const View& view, GLuint screen,
            std::string& error);

  // The passes alone, over whatever target 1 holds: what an effect costs beside its scene.
  bool drawPasses(const PostEffect& effect, const View& view, GLuint screen, std::string& error);

  // How many targets have been made (for tests: once per size, not per frame).
  size_t targetsMade() const { return made_; }
  // Target `number` (from 1) of the effect drawn last, as its passes left it (for tests).
  const RenderTarget* drawnTarget(int number) const {
    return number >= 1 && static_cast<size_t>(number) <= used_.size()
               ? used_[static_cast<size_t>(number - 1)]
               : nullptr;
  }

 private:
  const RenderTarget* target(int number, int divisor, int width, int height, std::string& error);
  bool makeTargets(const PostEffect& effect, const View& view, std::string& error);
  void runPasses(const PostEffect& effect, const View& view, GLuint screen);
  void drawPass(const EffectPass& pass, const View& view, const RenderTarget* into, GLuint screen);
  // PassDraw::Copy as a blit into framebuffer `into` (bound, `width` x `height`); false when
  // that cannot take one, or the input is not a colour of that size.
  bool blitInput(const EffectPass& pass, GLuint into, int width, int height) const;
  // PassDraw::AddGrid's mesh over a width x height target, with pass.shader's attributes: its
  // cells pass.grid pixels wide, or as wide as a point can be where that is less.
  const GridMesh& grid(const EffectPass& pass, int width, int height);
  std::vector<const RenderTarget*> used_;  // the current effect's targets, by number - 1

  float focus_ = 10.0f;  // the camera's distance to its target
  std::vector<std::optional<ShaderProgram>> programs_;
  std::vector<gl::VertexArray> quads_;  // per program: the quad's attributes
  gl::Buffer quad_;
  int widestPoint_ = 1;  // in pixels
  // Targets by (number, width, height); those of another frame size are dropped.
  std::map<std::tuple<int, int, int>, RenderTarget> targets_;
  // Grids by (shader, cell, width, height); those of another frame size are dropped.
  std::map<std::tuple<int, int, int, int>, GridMesh> grids_;
  int width_ = 0, height_ = 0;
  size_t made_ = 0;
};

// What a frame is drawn through: no effect, or one of Scene::effects.
struct EffectChoice {
  PostEffects* effects = nullptr;
  const PostEffect* effect = nullptr;
};

// `view` of the scene into the bound framebuffer, straight or through the chosen effect. False,
// with `error`, when the effect cannot be drawn.
bool drawFrame(Renderer& renderer, const EffectChoice& choice, const View& view,
               std::string& error);

}  // namespace phong
