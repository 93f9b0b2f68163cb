// The renderer's state, shared by renderer_setup.cpp (create, setValues), renderer.cpp (the
// scene pass) and frame_stats.cpp.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gpu/clustered_lights.h"
#include "gpu/gl.h"
#include "gpu/pass.h"
#include "gpu/program.h"
#include "gpu/program_cache.h"
#include "gpu/shadow_maps.h"
#include "gpu/renderer.h"
#include "gpu/uniform_values.h"
#include "gpu/uploads.h"
#include "scene/scene.h"
#include "shading/light_plan.h"

namespace phong {

// Varyings of its own (each a whole vector, at worst) an engine vertex stage that passes lights
// may declare; lighting.vs.glsl adds four (v_surroundings, v_fog) and lights take the rest.
constexpr int kLightPassingStageVaryings = 5;

struct Renderer::Impl {
  struct Item {
    Object object;
    const ShaderProgram* program = nullptr;  // its shader's program or one of its variants
    gl::VertexArray vao;
    size_t sceneIndex = 0;                       // in Scene::objects
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // its mesh's, in model space
    std::string lightDefines;  // its program's light signature; empty for an unspecialised one
    LightPlan plan;            // which lights its uniforms hold and which the clusters give
    int maskRow = -1;          // its rows in the clusters' light mask; -1: it takes them all
    // Its shader's vertex stage with a fragment stage that writes nothing: what its shadow is
    // drawn with (nullptr: it casts none).
    const ShaderProgram* depthProgram = nullptr;
    gl::VertexArray depthVao;
  };
  SceneResources resources;
  ProgramCache programCache;
  std::vector<const ShaderProgram*> programs;  // per scene shader, as written; nullptr: failed
  std::vector<RenderStates> states;
  std::vector<Item> items;
  std::vector<Light> lights;
  // The lights of the objects drawn on the clustered path; nullopt when there are none.
  std::optional<ClusteredLights> clustered;
  // The maps of the lights whose shadows objects take; nullopt when there are none.
  std::optional<ShadowMaps> shadows;
  glm::vec3 sceneCamera{0.0f};  // the scene's camera: an object around it is a sky, casting none
  std::vector<std::pair<std::string, std::string>> shaderSources;  // vs, fs: what setValues keeps
  std::vector<Object> objects;  // the scene's, drawn or not: what setValues and frameStats use
  size_t modelCount = 0, textureCount = 0, cubeCount = 0;
  int lightComponents = 0;  // the lights' share of the flat varyings, as lightDefines takes it
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  std::optional<Fog> fog;
  float farPlane = 500.0f;

  // The scene's per-frame values: objects, lights, ambient, fog, the camera's far plane.
  void takeValues(const Scene& scene);
  // What every object of a pass of `view` shares.
  FrameValues frameValues(const View& view) const;
  // The scene pass: every visible item drawn as `pass` says, into what is bound (the pass's
  // owner has bound its target, set the viewport and cleared).
  void drawItems(const Pass& pass);
  // Before drawing a frame: the clustered lights and the shadow maps at the view's time.
  void prepareFrame(const View& view);
  void prepareShadows(const View& view);
  void drawObject(const Item& item, const Pass& pass, const FrameValues& frame);
  void finishPass(const Pass& pass);
  Box worldBox(const Item& item) const;
};

}  // namespace phong
