// The clustered path's GPU half (issue 9): each frame the lights' values and the cluster lists
// (shading/light_clusters.h) go into integer textures that lighting.fs.glsl reads with
// texelFetch, as OpenGL ES 3.0 (and so WebGL2) has them; per object that lists only some of the
// clustered lights, a row of a mask texture says which.
#pragma once

#include <glm/mat4x4.hpp>
#include <span>
#include <string>
#include <vector>

#include "gpu/gl.h"
#include "scene/scene.h"
#include "shading/light_clusters.h"

namespace phong {

class ClusteredLights {
 public:
  static constexpr int kTextureWidth = 1024;  // lighting.fs.glsl's CLUSTER_ROW

  // `lights`: the scene light indices the clusters hold, ascending.
  explicit ClusteredLights(std::vector<int> lights);

  bool empty() const { return lights_.empty(); }
  // The variant's define: "#define PHONG_CLUSTERED ivec3(16, 9, 24)\n".
  std::string define() const;

  // Reserves the mask rows of an object clustering `objectLights` (ascending, a subset of the
  // lights); -1 when it takes all of them and needs no mask. Call before upload().
  int addMask(std::span<const int> objectLights);
  // Creates the textures; the masks are fixed from here on.
  void upload();

  // Lights at `seconds` assigned to the clusters of this view.
  void update(std::span<const Light> sceneLights, const glm::mat4& view,
              const glm::mat4& projection, double seconds);

  GLuint lightsTexture() const { return lightsTexture_.get(); }
  GLuint listsTexture() const { return listsTexture_.get(); }
  GLuint maskTexture() const { return maskTexture_.get(); }
  const glm::mat4& view() const { return view_; }
  glm::vec4 frame() const { return frame_; }
  // The assignment's result of the last update (for tests and benchmarks).
  const LightClusters& clusters() const { return clusters_; }
  // Whether the last update had more list entries than the texture holds (the rest dropped).
  bool truncated() const { return truncated_; }

 private:
  std::vector<int> lights_;
  ClusterGrid grid_;
  std::vector<uint8_t> mask_;  // rows of kTextureWidth
  gl::Texture lightsTexture_, listsTexture_, maskTexture_;
  int listRows_ = 0, maxRows_ = 0;
  std::vector<RangedLight> ranged_;
  std::vector<uint32_t> values_, lists_;
  LightClusters clusters_;
  glm::mat4 view_{1.0f};
  glm::vec4 frame_{1.0f};
  bool truncated_ = false;
};

// The camera of a perspective projection matrix (glm::perspective's): fov, aspect, near, far.
ClusterView clusterViewOf(const glm::mat4& view, const glm::mat4& projection);

}  // namespace phong
