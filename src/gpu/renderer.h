// Draws a Scene with OpenGL ES 3.0: every model, texture, cube texture and shader program is
// uploaded once; draw() renders the visible objects at a moment of the scene's time.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "formats/diagnostics.h"
#include "gpu/pass.h"
#include "gpu/pixels.h"
#include "scene/scene.h"
#include "shading/light_plan.h"

namespace phong {

class ShadowMaps;

// The clear colour: a calm dark blue-grey.
inline constexpr glm::vec3 kClearColour{0.1f, 0.12f, 0.16f};

// V = lookAt(position, target, up).
glm::mat4 viewMatrix(const Camera& camera);
// P = perspective(fovY, camera.aspect or width / height, near, far).
glm::mat4 projectionMatrix(const Camera& camera, int width, int height);

// Why an object has no pixel in a frame, as far as the renderer can tell.
enum class Hidden {
  No,            // it has pixels
  NotVisible,    // VISIBLE 0
  NotDrawn,      // no model to draw
  BehindCamera,  // its mesh's bounds lie behind the camera
  TooNear,       // ... nearer than NEAR
  BeyondFar,     // ... beyond FAR
  OutsideView,   // ... beside, above or below the view
  Culled,        // with culling off it would show: every face toward the camera is culled
  Discarded,     // drawn alone it still gives no sample: its shaders discard or move everything
  Covered,       // every sample of it is behind (or under) other objects
  Transparent,   // it has pixels, but with blending on they all have alpha 0
};
// The words `phong render --stats` prints for `h`.
const char* describe(Hidden h);

// What one object gives to a frame.
struct ObjectStats {
  size_t object = 0;             // index into Scene::objects
  long pixels = 0;               // samples that passed the depth test and are not drawn over
  long visiblePixels = 0;        // of those, not fully transparent (blending objects: alpha > 0)
  bool anySamplePassed = false;  // GL_ANY_SAMPLES_PASSED while it was drawn
  Hidden hidden = Hidden::No;
  // Covered: the objects (scene indices) in front of it, with how many of its pixels each hides,
  // most first.
  std::vector<std::pair<size_t, long>> coveredBy;
};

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

  // Draws `pass`: binds its target (if it names one), sets the viewport, clears (if it says so)
  // and draws every visible object as its mode says, lit as at the view's time.
  void draw(const Pass& pass);
  // A lit pass of `view` into the bound framebuffer, cleared first.
  void draw(const View& view);

  // Draws the frame of draw(view) again into a framebuffer of its own and tells, per scene object,
  // how many pixels it owns (the front-most surface drawn there) and, for one with none, why.
  // Counts come from the stencil buffer (each object writes its number where its samples pass
  // the depth test), read back through one full-screen pass per object; the bound framebuffer
  // is left as it was.
  std::vector<ObjectStats> frameStats(const View& view);

  // Takes `scene`'s per-frame values (ambient, fog, the lights' colours, positions, motion, spots
  // and ranges, the objects' materials, transforms and tiling) when it has the same resources,
  // objects, shaders and light signatures as the scene the renderer was made from, without
  // compiling anything; otherwise changes nothing and returns false (then create() a new one).
  bool setValues(const Scene& scene);

  // Which of scene object `object`'s values its program reads (its uniform is active); all
  // false for an object that is not drawn.
  struct ReadValues {
    bool specularPower = false, reflectivity = false, refractionIndex = false, fireDmax = false,
         tiling = false;
  };
  ReadValues readValues(size_t object) const;

  // How scene shader `shader`'s inputs were bound; nothing when it was not built.
  const ShaderBindings* bindings(size_t shader) const;

  // How scene object `object`'s lights reach it (shading/light_plan.h); nullptr for an object
  // that is not drawn.
  const LightPlan* lightPlan(size_t object) const;

  // The maps of the lights whose shadows objects take; nullptr when there are none.
  const ShadowMaps* shadowMaps() const;
  // Every shadow map drawn again at the next frame, as if every light had moved.
  void redrawShadows();
  // Draws every shadow map of `view` again, waited for: how long that takes, in ms (0 with none).
  double timeShadows(const View& view);

  // How many programs create() compiled per light signature (built or not): objects that
  // share a signature share one.
  size_t variantCount() const;

  // The bound framebuffer's pixels, top row first.
  Pixels readPixels(int width, int height) const { return readFramebuffer(width, height); }

  struct Impl;  // renderer_impl.h: shared by the renderer's own files only

 private:
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace phong
