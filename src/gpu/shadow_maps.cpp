#include "gpu/shadow_maps.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "gpu/gl.h"
#include "gpu/render_target.h"

namespace phong {

namespace {

// The depth pass's slope-scaled offset (glPolygonOffset's factor, times the light's filter
// reach in texels, and units): a surface's own depth lies behind what the map holds for it at
// every texel its filter reads (filterReach), at any slope.
constexpr float kOffsetFactor = 1.5f;
constexpr float kOffsetUnits = 2.0f;
// The receiver's point moves along its normal by this many texels of the map, scaled by the sine
// of the angle between the normal and the light, before it is compared: on a plane, a margin of
// as many texels of its depth slope at any angle. Shadow edges move by as much (at most), so it
// stays one texel and the depth offset above covers the filter.
constexpr float kNormalOffsetTexels = 1.0f;

}  // namespace

std::optional<ShadowMaps> ShadowMaps::create(std::span<const Light> all,
                                             std::span<const int> lights,
                                             std::span<const int> courseLights,
                                             std::string& error) {
  ShadowMaps s;
  s.layout_ = layoutShadowMaps(all, lights);
  s.lights_.assign(lights.begin(), lights.end());
  for (int l : lights) {
    s.softness_.push_back(all[static_cast<size_t>(l)].shadowSoftness);
    s.types_.push_back(all[static_cast<size_t>(l)].type);
  }
  s.course_.resize(lights.size());
  GLint maxSize = 0, maxLayers = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &maxLayers);
  if (s.layout_.layerSize > maxSize || s.layout_.layers > maxLayers) {
    error = "the shadow maps need " + std::to_string(s.layout_.layers) + " layers of " +
            std::to_string(s.layout_.layerSize) + "x" + std::to_string(s.layout_.layerSize) +
            "; this GL takes at most " + std::to_string(maxLayers) + " of " +
            std::to_string(maxSize) + "x" + std::to_string(maxSize);
    return std::nullopt;
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  const GLuint before = boundFramebuffer();
  s.texture_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D_ARRAY, s.texture_.get());
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_DEPTH_COMPONENT24, s.layout_.layerSize,
                 s.layout_.layerSize, std::max(s.layout_.layers, 1));
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  // A course shader samples its copy as a plain texture: depth in r, nearest, no comparison.
  for (size_t i = 0; i < lights.size(); ++i) {
    if (std::find(courseLights.begin(), courseLights.end(), lights[i]) == courseLights.end() ||
        s.types_[i] == LightType::Point)
      continue;
    const int size = s.layout_.maps[static_cast<size_t>(s.layout_.lights[i].first)].size;
    s.course_[i].texture = gl::Texture::create();
    glBindTexture(GL_TEXTURE_2D, s.course_[i].texture.get());
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT24, size, size);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (!s.courseFramebuffer_) s.courseFramebuffer_ = gl::Framebuffer::create();
  }
  if (glGetError() != GL_NO_ERROR) {
    error = "cannot make the shadow maps' depth texture (" + std::to_string(s.layout_.layers) +
            " layers of " + std::to_string(s.layout_.layerSize) + "x" +
            std::to_string(s.layout_.layerSize) + ", " +
            std::to_string(s.layout_.bytes() / (1024 * 1024)) + " MB)";
    return std::nullopt;
  }
  // Depth only: the framebuffer draws and reads no colour.
  s.framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, s.framebuffer_.get());
  const GLenum none = GL_NONE;
  glDrawBuffers(1, &none);
  glReadBuffer(GL_NONE);
  glBindFramebuffer(GL_FRAMEBUFFER, before);
  const size_t maps = s.layout_.maps.size();
  s.states_.resize(maps);
  s.matrices_.assign(maps * 16, 0.0f);
  s.infos_.assign(maps * 4, 0.0f);
  for (size_t m = 0; m < maps; ++m) s.infos_[m * 4] = static_cast<float>(s.layout_.maps[m].layer);
  return s;
}

int ShadowMaps::lightIndex(int light) const {
  const auto at = std::find(lights_.begin(), lights_.end(), light);
  return at == lights_.end() ? -1 : static_cast<int>(at - lights_.begin());
}

ShadowLayout::Range ShadowMaps::mapsOf(int light) const {
  const int i = lightIndex(light);
  return i < 0 ? ShadowLayout::Range{} : layout_.lights[static_cast<size_t>(i)];
}

const glm::mat4* ShadowMaps::courseMatrix(int light) const {
  const int i = lightIndex(light);
  if (i < 0 || !course_[static_cast<size_t>(i)].texture) return nullptr;
  return &course_[static_cast<size_t>(i)].viewProjection;
}

GLuint ShadowMaps::courseTexture(int light) const {
  const int i = lightIndex(light);
  return i < 0 ? 0 : course_[static_cast<size_t>(i)].texture.get();
}

size_t ShadowMaps::bytes() const {
  size_t total = layout_.bytes();
  for (size_t i = 0; i < course_.size(); ++i)
    if (course_[i].texture) {
      const MapPlace& first = layout_.maps[static_cast<size_t>(layout_.lights[i].first)];
      total += static_cast<size_t>(first.size) * static_cast<size_t>(first.size) *
               static_cast<size_t>(kShadowDepthBytes);
    }
  return total;
}

void ShadowMaps::invalidate() {
  for (MapState& s : states_) s.drawn = false;
}

int ShadowMaps::mapsUsed(int light) const {
  const int i = lightIndex(light);
  if (i < 0) return 0;
  const ShadowLayout::Range maps = layout_.lights[static_cast<size_t>(i)];
  if (types_[static_cast<size_t>(i)] != LightType::Directional) return maps.count;
  return static_cast<int>(infos_[static_cast<size_t>(maps.first) * 4 + 3]);
}

std::span<const float> ShadowMaps::matrix(int map) const {
  return std::span<const float>(matrices_).subspan(static_cast<size_t>(map) * 16, 16);
}
std::array<float, 4> ShadowMaps::rect(int map) const {
  const MapPlace& p = layout_.maps[static_cast<size_t>(map)];
  const float L = static_cast<float>(layout_.layerSize);
  const float x = static_cast<float>(p.x), y = static_cast<float>(p.y),
              s = static_cast<float>(p.size);
  return {(x + 0.5f) / L, (y + 0.5f) / L, (x + s - 0.5f) / L, (y + s - 0.5f) / L};
}

std::span<const float> ShadowMaps::info(int map) const {
  return std::span<const float>(infos_).subspan(static_cast<size_t>(map) * 4, 4);
}

void ShadowMaps::update(const View& view, std::span<const LightFrame> lights,
                        const Casters& casters, const DrawCasters& draw) {
  passesDrawn_ = 0;
  const GLuint before = boundFramebuffer();
  bool bound = false;
  auto bind = [&] {
    if (bound) return;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    glEnable(GL_POLYGON_OFFSET_FILL);
    bound = true;
  };
  for (const LightFrame& frame : lights) {
    const int found = lightIndex(frame.light);
    if (found < 0) continue;
    const auto index = static_cast<size_t>(found);
    const ShadowLayout::Range range = layout_.lights[index];
    const float softness = softness_[index];
    const int size = layout_.maps[static_cast<size_t>(range.first)].size;
    const float guard = filterReach(softness);
    std::vector<ShadowFrustum> frusta;
    const LightState& l = frame.state;
    if (l.type == LightType::Directional) {
      if (const auto depths = receiverDepths(view.view, view.projection, view.nearPlane,
                                             view.farPlane, frame.receivers)) {
        // A course shader reads one map.
        const int count = course_[index].texture ? 1 : cascadeCount(depths->x, depths->y);
        const std::vector<float> splits = cascadeSplits(depths->x, depths->y, count);
        for (int k = 0; k < count; ++k)
          frusta.push_back(fitDirectional(l.direction, view.view, view.projection,
                                          splits[static_cast<size_t>(k)],
                                          splits[static_cast<size_t>(k) + 1], frame.receivers,
                                          casters.boxes, size));
      }
      infos_[static_cast<size_t>(range.first) * 4 + 3] = static_cast<float>(frusta.size());
    } else {
      std::vector<Box> boxes(casters.boxes.begin(), casters.boxes.end());
      boxes.insert(boxes.end(), frame.receivers.begin(), frame.receivers.end());
      if (l.type == LightType::Spot) {
        const float outer = glm::degrees(std::acos(std::clamp(l.cosOuter, -1.0f, 1.0f)));
        frusta.push_back(
            spotFrustum(l.position, l.spotDirection, outer, l.range, boxes, size, guard));
      } else {
        const auto faces = pointFrustums(l.position, l.range, boxes, size, guard);
        frusta.assign(faces.begin(), faces.end());
      }
    }
    for (size_t k = 0; k < frusta.size(); ++k) {
      const int map = range.first + static_cast<int>(k);
      const MapPlace& place = layout_.maps[static_cast<size_t>(map)];
      const ShadowFrustum& f = frusta[k];
      // NDC to the map's square of its layer: u, v in the layer, depth 0..1.
      const float L = static_cast<float>(layout_.layerSize);
      const float s = static_cast<float>(place.size);
      glm::mat4 toLayer(1.0f);
      toLayer[0][0] = 0.5f * s / L;
      toLayer[1][1] = 0.5f * s / L;
      toLayer[2][2] = 0.5f;
      toLayer[3] = glm::vec4((static_cast<float>(place.x) + 0.5f * s) / L,
                             (static_cast<float>(place.y) + 0.5f * s) / L, 0.5f, 1.0f);
      const glm::mat4 m = toLayer * f.viewProjection();
      std::copy_n(glm::value_ptr(m), 16, matrices_.begin() + static_cast<long>(map) * 16);
      float* i = &infos_[static_cast<size_t>(map) * 4];
      i[1] = f.texelWorld * kNormalOffsetTexels;
      i[2] = filterStep(softness) / L;
      if (l.type == LightType::Point) {
        // A point's depth in a face from its major-axis distance m: z + w / m.
        i[2] = 0.5f - 0.5f * f.projection[2][2];
        i[3] = 0.5f * f.projection[3][2];
      }
      bind();
      glPolygonOffset(kOffsetFactor * guard, kOffsetUnits);
      const bool drawn = drawMap(map, f, view.seconds, casters, draw);
      if (k == 0 && course_[index].texture) {
        course_[index].viewProjection = f.viewProjection();
        if (drawn) copyForCourse(index, map);
      }
    }
    // The cascades not fitted take every point to (-1, -1, 2): outside.
    for (int k = static_cast<int>(frusta.size()); k < range.count; ++k) {
      float* m = &matrices_[static_cast<size_t>(range.first + k) * 16];
      std::fill_n(m, 12, 0.0f);
      m[12] = -1.0f;
      m[13] = -1.0f;
      m[14] = 2.0f;
      m[15] = 1.0f;
    }
  }
  if (bound) {
    glDisable(GL_POLYGON_OFFSET_FILL);
    glBindFramebuffer(GL_FRAMEBUFFER, before);
  }
}

void ShadowMaps::copyForCourse(size_t index, int map) {
  const MapPlace& place = layout_.maps[static_cast<size_t>(map)];
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, courseFramebuffer_.get());
  glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                         course_[index].texture.get(), 0);
  glBlitFramebuffer(place.x, place.y, place.x + place.size, place.y + place.size, 0, 0,
                    place.size, place.size, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
}

bool ShadowMaps::drawMap(int map, const ShadowFrustum& f, double seconds, const Casters& casters,
                         const DrawCasters& draw) {
  MapState& state = states_[static_cast<size_t>(map)];
  state.frustum = f;
  std::vector<int> inReach;
  std::vector<glm::mat4> worlds;
  for (size_t c = 0; c < casters.boxes.size(); ++c)
    if (intersects(f, casters.boxes[c])) {
      inReach.push_back(static_cast<int>(c));
      worlds.push_back(casters.worlds[c]);
    }
  const glm::mat4 vp = f.viewProjection();
  if (state.drawn && state.viewProjection == vp && state.casters == inReach &&
      state.worlds == worlds)
    return false;
  state = {f, vp, inReach, std::move(worlds), true};

  const MapPlace& place = layout_.maps[static_cast<size_t>(map)];
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, texture_.get(), 0, place.layer);
  glEnable(GL_SCISSOR_TEST);
  glScissor(place.x, place.y, place.size, place.size);
  glDepthMask(GL_TRUE);
  glClearDepthf(1.0f);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  Pass pass;
  pass.view.view = f.view;
  pass.view.projection = f.projection;
  pass.view.eye = glm::vec3(glm::inverse(f.view)[3]);
  pass.view.seconds = seconds;
  pass.view.width = pass.view.height = place.size;
  pass.view.nearPlane = f.nearPlane;
  pass.view.farPlane = f.farPlane;
  pass.mode = PassMode::Shadow;
  pass.clear = false;
  pass.origin = {place.x, place.y};
  draw(pass, inReach);
  ++passesDrawn_;
  ++passesInAll_;
  return true;
}

}  // namespace phong
