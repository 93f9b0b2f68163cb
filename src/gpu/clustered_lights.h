// The clustered path's GPU half (issue 9): each frame the cluster lists (shading/
// light_clusters.h) go into an integer texture that lighting.fs.glsl reads with texelFetch, as
// OpenGL ES 3.0 (and so WebGL2) has them. Each list holds its lights' values themselves, so a
// point light costs the fragment two texel reads (three with its own specular colour, a spot
// light four); per object that lists only some of the clustered lights, a row of a mask
// texture says which.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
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
  // How the view is cut: finer than ClusterGrid's default, as a light costs the fragment more
  // here than in a specialised program (docs/PERFORMANCE.md, many lights).
  static constexpr ClusterGrid kGrid{48, 27, 48};

  // `lights`: the scene light indices the clusters hold, ascending.
  explicit ClusteredLights(std::vector<int> lights);

  // Which of the three lists a light goes in (see update).
  static int listOf(const Light& light);
  // A variant's defines: "#define PHONG_CLUSTERED ivec3(48, 27, 48)\n", the lists its
  // `objectLights` (scene light indices) fill (PHONG_CLUSTER_LIST0..2: llvmpipe runs a loop's
  // body once even when it has nothing to do), and for an object that needs a mask (`masked`)
  // PHONG_LIGHT_MASK.
  static std::string defines(bool masked, std::span<const Light> sceneLights,
                             std::span<const int> objectLights);

  // Reserves the mask rows of an object clustering `objectLights` (ascending, a subset of the
  // lights); -1 when it takes all of them and needs no mask. Call before upload().
  int addMask(std::span<const int> objectLights);
  // Creates the mask texture; the masks are fixed from here on.
  void upload();

  // The lights at `seconds` assigned to the clusters of this view, its depth slices cut between
  // `depths` (the nearest and farthest depth anything is drawn at, within NEAR and FAR).
  void update(std::span<const Light> sceneLights, const glm::mat4& view,
              const glm::mat4& projection, glm::vec2 depths, double seconds);

  GLuint listsTexture() const { return listsTexture_.get(); }
  GLuint maskTexture() const { return maskTexture_.get(); }
  const glm::mat4& view() const { return view_; }
  glm::vec4 frame() const { return frame_; }

 private:
  std::vector<int> lights_;
  std::vector<uint8_t> mask_;  // rows of kTextureWidth
  gl::Texture listsTexture_, maskTexture_;
  int listRows_ = 0, maxRows_ = 1;
  std::vector<RangedLight> ranged_;
  std::vector<uint32_t> entries_;  // per light its texels, as the lists hold them
  std::vector<uint8_t> kinds_;     // per light its list (see update)
  std::vector<uint32_t> lists_;
  LightClusters clusters_;
  glm::mat4 view_{1.0f};
  glm::vec4 frame_{1.0f};
};

// The camera of a perspective projection matrix (glm::perspective's): fov, aspect, near, far.
ClusterView clusterViewOf(const glm::mat4& view, const glm::mat4& projection);

}  // namespace phong
