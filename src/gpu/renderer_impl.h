// The renderer's state, shared by renderer.cpp (uploads, drawing) and frame_stats.cpp.
#pragma once

#include <cstddef>
#include <deque>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gpu/clustered_lights.h"
#include "gpu/gl.h"
#include "gpu/program.h"
#include "gpu/renderer.h"
#include "scene/scene.h"
#include "shading/light_plan.h"

namespace phong {

// Varyings of its own (each a whole vector, at worst) an engine vertex stage that passes lights
// may declare; lighting.vs.glsl adds four (v_surroundings, v_fog) and lights take the rest.
constexpr int kLightPassingStageVaryings = 5;

struct Mesh {
  gl::Buffer vertices, indices;
  GLsizei indexCount = 0;
};

struct Renderer::Impl {
  struct Item {
    Object object;
    const ShaderProgram* program = nullptr;  // programs[object.shader] or one of its variants
    gl::VertexArray vao;
    size_t sceneIndex = 0;                       // in Scene::objects
    glm::vec3 boundsMin{0.0f}, boundsMax{0.0f};  // its mesh's, in model space
    std::string lightDefines;  // its program's light signature; empty for an unspecialised one
    LightPlan plan;            // which lights its uniforms hold and which the clusters give
    int maskRow = -1;          // its rows in the clusters' light mask; -1: it takes them all
  };
  // What frameStats changes in drawObject's states: no blending (so a pixel's alpha is its
  // front fragment's), and depth test or culling off to find why an object has no pixel.
  struct DrawOverride {
    bool stats = false, depthTest = true, culling = true;
  };
  DrawOverride drawOverride;
  // frameStats's full-screen pass writing an object's number, built at its first call (no
  // program where that build fails).
  struct IdPass {
    std::optional<ShaderProgram> program;
    GLint idLocation = -1;  // u_id
    gl::VertexArray vao;    // empty: the vertices come from gl_VertexID
  };
  std::optional<IdPass> idPass;
  std::vector<Mesh> meshes;
  std::vector<gl::Texture> textures, cubes;
  std::vector<std::optional<ShaderProgram>> programs;
  // Programs specialised per light signature, by shader index and PHONG_LIGHTS definition;
  // nullopt where that build failed and the object falls back to programs[shader]. A deque, so
  // that the items' pointers stay valid as it grows.
  std::deque<std::optional<ShaderProgram>> variants;
  std::map<std::pair<int, std::string>, std::optional<ShaderProgram>*> variantOf;
  std::vector<RenderStates> states;
  gl::Texture blank2D, blankCube;  // for samplers an object has no texture for
  std::vector<Item> items;
  std::vector<Light> lights;
  // The lights of the objects drawn on the clustered path; nullopt when there are none.
  std::optional<ClusteredLights> clustered;
  std::vector<std::pair<std::string, std::string>> shaderSources;  // vs, fs: what setValues keeps
  std::vector<Object> objects;  // the scene's, drawn or not: what setValues and frameStats use
  size_t modelCount = 0, textureCount = 0, cubeCount = 0;
  int lightComponents = 0;  // the lights' share of the flat varyings, as lightDefines takes it
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f;
  std::optional<Fog> fog;
  float farPlane = 500.0f;

  // Before drawing a frame: the clustered lights at `seconds` in this view.
  void prepareFrame(const glm::mat4& view, const glm::mat4& projection, double seconds);
  void drawObject(const Item& item, const glm::mat4& view, const glm::mat4& projection,
                  const glm::vec3& eye, double seconds);
};

}  // namespace phong
