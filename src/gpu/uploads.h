// Uploads a scene's meshes, textures and cube textures to the current context.
#pragma once

#include <vector>

#include "gpu/gl.h"
#include "gpu/program.h"
#include "scene/scene.h"

namespace phong {

struct Mesh {
  gl::Buffer vertices, indices;
  GLsizei indexCount = 0;
};

// Everything of a scene an object's draw reads but its program.
struct SceneResources {
  std::vector<Mesh> meshes;                  // per Scene::models
  std::vector<gl::Texture> textures, cubes;  // per Scene::textures, Scene::cubeTextures
  gl::Texture blank2D, blankCube;            // white: for samplers an object has no texture for

  static SceneResources upload(const Scene& scene);
};

// A vertex array feeding `program`'s attributes from `mesh` (NfgVertex layout).
gl::VertexArray makeVertexArray(const Mesh& mesh, const ShaderProgram& program);

}  // namespace phong
