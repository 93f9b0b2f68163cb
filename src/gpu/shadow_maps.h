// The shadow maps of a scene's shadowed lights: squares in the layers of one depth texture
// array (shading/shadow_layout.h), fitted to the view every frame (shading/shadow_frustum.h) and
// drawn again only when the light, the fitted frustum or a caster in its reach changed.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gpu/gl.h"
#include "gpu/pass.h"
#include "scene/scene.h"
#include "shading/shadow_frustum.h"
#include "shading/shadow_layout.h"

namespace phong {

class ShadowMaps {
 public:
  // Room for the maps of the scene lights `lights` (indices into `all`), and for those of them in
  // `courseLights` (directional or spot lights a course shader reads) a copy of their map as a
  // plain 2D depth texture: such a directional light has one map, no cascades. Nothing, with
  // `error`, when GL cannot hold them.
  static std::optional<ShadowMaps> create(std::span<const Light> all, std::span<const int> lights,
                                          std::span<const int> courseLights, std::string& error);

  // What a frame's maps are fitted to and drawn from.
  struct Casters {
    std::span<const Box> boxes;          // world boxes of the objects that cast
    std::span<const glm::mat4> worlds;   // their transforms: a change draws their maps again
  };
  struct LightFrame {
    int light = 0;              // scene index
    LightState state;           // where it stands now
    std::vector<Box> receivers;  // world boxes of the objects that take its shadow
  };
  // Draws the casters `casters` (indices into Casters) as `pass` says, a depth pass into the
  // bound framebuffer at pass.origin.
  using DrawCasters = std::function<void(const Pass& pass, std::span<const int> casters)>;

  // Fits every map to `view` and draws again the ones that changed; the framebuffer bound
  // before is bound again.
  void update(const View& view, std::span<const LightFrame> lights, const Casters& casters,
              const DrawCasters& draw);

  // Scene light `light`'s maps (count 0: it has none).
  ShadowLayout::Range mapsOf(int light) const;
  // Map `map`'s values as shaders/shadows.fs.glsl reads them: 16 floats of matrix (world to
  // layer u, v and depth; a directional light's unused cascades map every point outside), 4 of
  // info (layer, normal offset, then the filter step and a directional light's cascades, or a
  // point light's depth z + w / m in a face from the major-axis distance m).
  std::span<const float> matrix(int map) const;
  std::span<const float> info(int map) const;
  // The texels map `map`'s taps may read, half a texel inside its square: (u0, v0, u1, v1) in
  // its layer, and its layer. Fixed for the renderer's life.
  std::array<float, 4> rect(int map) const;
  int layer(int map) const { return layout_.maps[static_cast<size_t>(map)].layer; }
  // Map `map`'s frustum as last fitted (a directional light's unused cascades: as before).
  const ShadowFrustum& frustum(int map) const { return states_[static_cast<size_t>(map)].frustum; }
  // How many of scene light `light`'s maps the last update fitted (a directional light's
  // cascades; none when nothing that takes its shadow was in view).
  int mapsUsed(int light) const;

  // A course shader's view of scene light `light`'s shadow (LIGHT_SPACE_MATRIX, SHADOW_MAP): world
  // to its map's clip space, and the 2D depth texture its map is copied to; nullptr and 0 when it
  // has none.
  const glm::mat4* courseMatrix(int light) const;
  GLuint courseTexture(int light) const;

  // Every map drawn again at the next update.
  void invalidate();

  GLuint texture() const { return texture_.get(); }
  int layers() const { return layout_.layers; }
  int layerSize() const { return layout_.layerSize; }
  int lightCount() const { return static_cast<int>(lights_.size()); }
  size_t bytes() const;  // the depth texture array's and the course copies' 
  int mapCount() const { return static_cast<int>(layout_.maps.size()); }
  // Depth passes the last update drew, and in all.
  int passesDrawn() const { return passesDrawn_; }
  long passesDrawnInAll() const { return passesInAll_; }

 private:
  ShadowMaps() = default;

  struct MapState {
    ShadowFrustum frustum;
    glm::mat4 viewProjection{0.0f};
    std::vector<int> casters;
    std::vector<glm::mat4> worlds;
    bool drawn = false;
  };
  // Whether it drew: a map whose frustum and casters are as before is kept.
  bool drawMap(int map, const ShadowFrustum& f, double seconds, const Casters& casters,
               const DrawCasters& draw);
  void copyForCourse(size_t index, int map);
  int lightIndex(int light) const;  // in lights_, or -1

  struct Course {
    gl::Texture texture;  // 0: the light has no course copy
    glm::mat4 viewProjection{1.0f};
  };

  ShadowLayout layout_;
  std::vector<int> lights_;  // scene index per layout light
  std::vector<float> softness_;
  std::vector<LightType> types_;
  std::vector<Course> course_;  // per layout light
  gl::Framebuffer courseFramebuffer_;
  gl::Texture texture_;
  gl::Framebuffer framebuffer_;
  std::vector<MapState> states_;
  std::vector<float> matrices_, infos_;
  int passesDrawn_ = 0;
  long passesInAll_ = 0;
};

}  // namespace phong
