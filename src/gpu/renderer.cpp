// The scene pass: a pass's visible items drawn with their programs, states and values.
#include "gpu/renderer.h"

#include <algorithm>
#include <chrono>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <utility>

#include "gpu/gl.h"
#include "gpu/program.h"
#include "gpu/render_target.h"
#include "gpu/renderer_impl.h"
#include "gpu/uniform_values.h"

namespace phong {

namespace {

// The texture sampler `u` of object `o` reads, and its target (0: bind nothing).
std::pair<GLenum, GLuint> textureFor(const UniformSlot& u, const Object& o,
                                     std::span<const int> shadowedLights,
                                     const SceneResources& res,
                                     const std::optional<ClusteredLights>& clustered,
                                     const std::optional<ShadowMaps>& shadows) {
  switch (u.role) {
    case UniformRole::ClusterLists:
      if (clustered) return {GL_TEXTURE_2D, clustered->listsTexture()};
      return {0, 0};
    case UniformRole::LightMask:
      if (clustered) return {GL_TEXTURE_2D, clustered->maskTexture()};
      return {0, 0};
    case UniformRole::ShadowMaps:
      if (shadows) return {GL_TEXTURE_2D_ARRAY, shadows->texture()};
      return {0, 0};
    case UniformRole::ShadowMap:
      if (u.type != GL_SAMPLER_2D || !shadows || shadowedLights.empty()) break;
      if (const GLuint t = shadows->courseTexture(shadowedLights.front()); t != 0)
        return {GL_TEXTURE_2D, t};
      break;  // white: nothing in shadow
    case UniformRole::CubeTexture:
      if (u.type != GL_SAMPLER_CUBE) break;
      if (!o.cubeTextures.empty()) {
        // Its cube texture u.index, or its first when it has fewer.
        const size_t k =
            u.index < static_cast<int>(o.cubeTextures.size()) ? static_cast<size_t>(u.index) : 0;
        const int c = o.cubeTextures[k];
        if (c >= 0 && c < static_cast<int>(res.cubes.size()))
          return {GL_TEXTURE_CUBE_MAP, res.cubes[static_cast<size_t>(c)].get()};
      } else if (!res.cubes.empty()) {
        return {GL_TEXTURE_CUBE_MAP, res.cubes[0].get()};  // one that names none reflects the sky
      }
      break;
    case UniformRole::Texture:
      if (u.type != GL_SAMPLER_2D) break;
      if (u.index < static_cast<int>(o.textures.size())) {
        const int t = o.textures[static_cast<size_t>(u.index)];
        if (t >= 0 && t < static_cast<int>(res.textures.size()))
          return {GL_TEXTURE_2D, res.textures[static_cast<size_t>(t)].get()};
      }
      break;
    default:
      break;
  }
  if (u.type == GL_SAMPLER_CUBE) return {GL_TEXTURE_CUBE_MAP, res.blankCube.get()};
  if (u.type == GL_SAMPLER_2D) return {GL_TEXTURE_2D, res.blank2D.get()};
  return {0, 0};  // another sampler type: left as it is
}

void enable(GLenum capability, bool on) {
  if (on)
    glEnable(capability);
  else
    glDisable(capability);
}

}  // namespace

glm::mat4 viewMatrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.target, camera.up);
}

glm::mat4 projectionMatrix(const Camera& camera, int width, int height) {
  const float aspect =
      camera.aspect.value_or(static_cast<float>(width) / static_cast<float>(std::max(height, 1)));
  return glm::perspective(camera.fovY, aspect, camera.nearPlane, camera.farPlane);
}

View View::of(const Camera& camera, double seconds, int width, int height) {
  return {viewMatrix(camera), projectionMatrix(camera, width, height), camera.position, seconds,
          width,  height, camera.nearPlane, camera.farPlane};
}

void beginPass(const Pass& pass) {
  if (pass.target != nullptr) pass.target->bind();
  glViewport(pass.origin.x, pass.origin.y, pass.view.width, pass.view.height);
  if (!pass.clear) return;
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (pass.mode == PassMode::Lit)
    glClearColor(kClearColour.r, kClearColour.g, kClearColour.b, 1.0f);
  else
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepthf(1.0f);
  GLbitfield buffers = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT;
  if (pass.mode == PassMode::Stats) {
    glStencilMask(0xFF);
    glClearStencil(0);
    buffers |= GL_STENCIL_BUFFER_BIT;
  }
  glClear(buffers);
}

void Renderer::draw(const View& view) { draw(Pass{view}); }

double Renderer::timeShadows(const View& view) {
  if (!impl_->shadows) return 0.0;
  impl_->shadows->invalidate();
  glFinish();
  const auto start = std::chrono::steady_clock::now();
  impl_->prepareShadows(view);
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void Renderer::draw(const Pass& pass) {
  if (pass.mode == PassMode::Lit) impl_->prepareShadows(pass.view);
  beginPass(pass);
  impl_->prepareFrame(pass.view);
  impl_->drawItems(pass);
}

FrameValues Renderer::Impl::frameValues(const View& view) const {
  std::vector<int> uniformLights;  // the lights the objects' uniforms hold
  for (const Item& item : items)
    uniformLights.insert(uniformLights.end(), item.plan.uniformLights.begin(),
                         item.plan.uniformLights.end());
  FrameValues v = phong::frameValues(view, lights, uniformLights, ambientColor, ambientWeight, fog,
                                     farPlane, clustered ? &*clustered : nullptr);
  v.shadows = shadows ? &*shadows : nullptr;
  return v;
}

void Renderer::Impl::drawItems(const Pass& pass) {
  const FrameValues frame = frameValues(pass.view);
  for (const Item& item : items)
    if (item.object.visible) drawObject(item, pass, frame);
  finishPass(pass);
}

void Renderer::Impl::finishPass(const Pass& pass) {
  if (pass.mode == PassMode::Depth || pass.mode == PassMode::Shadow)
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindVertexArray(0);
  glUseProgram(0);
}

// The world box of `item` as it stands.
Box Renderer::Impl::worldBox(const Item& item) const {
  return phong::worldBox(item.object.world(), item.boundsMin, item.boundsMax);
}

void Renderer::Impl::prepareShadows(const View& view) {
  if (!shadows) return;
  std::vector<Box> boxes;  // per item, as it stands
  for (const Item& item : items) boxes.push_back(worldBox(item));
  std::vector<const Item*> casting;
  std::vector<Box> casterBoxes;
  std::vector<glm::mat4> casterWorlds;
  for (size_t i = 0; i < items.size(); ++i) {
    const Item& item = items[i];
    if (!item.object.visible || !item.depthProgram ||
        !castsShadows(item.object, states[static_cast<size_t>(item.object.shader)], boxes[i].min,
                      boxes[i].max, sceneCamera))
      continue;
    casting.push_back(&item);
    casterBoxes.push_back(boxes[i]);
    casterWorlds.push_back(item.object.world());
  }
  std::vector<ShadowMaps::LightFrame> frames;
  for (size_t l = 0; l < lights.size(); ++l) {
    if (shadows->mapsOf(static_cast<int>(l)).count == 0) continue;
    ShadowMaps::LightFrame f{static_cast<int>(l), lightAt(lights[l], view.seconds), {}};
    for (size_t i = 0; i < items.size(); ++i) {
      const auto& shadowed = items[i].plan.shadowedLights;
      if (items[i].object.visible &&
          std::find(shadowed.begin(), shadowed.end(), static_cast<int>(l)) != shadowed.end())
        f.receivers.push_back(boxes[i]);
    }
    frames.push_back(std::move(f));
  }
  shadows->update(view, frames, {casterBoxes, casterWorlds},
                  [&](const Pass& pass, std::span<const int> casters) {
                    beginPass(pass);
                    const FrameValues frame = frameValues(pass.view);
                    for (int c : casters) drawObject(*casting[static_cast<size_t>(c)], pass, frame);
                    finishPass(pass);
                  });
}

void Renderer::Impl::prepareFrame(const View& view) {
  if (!clustered) return;
  // The depths the bounds of the visible objects that look lights up span: the clusters'
  // slices are cut between them.
  glm::vec2 depths(std::numeric_limits<float>::max(), 0.0f);
  for (const Item& item : items) {
    if (!item.object.visible || item.plan.path != LightPath::Clustered) continue;
    const glm::mat4 toView = view.view * item.object.world();
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1) ? item.boundsMax.x : item.boundsMin.x,
                        (corner & 2) ? item.boundsMax.y : item.boundsMin.y,
                        (corner & 4) ? item.boundsMax.z : item.boundsMin.z);
      const float depth = -(toView * glm::vec4(p, 1.0f)).z;
      depths = {std::min(depths.x, depth), std::max(depths.y, depth)};
    }
  }
  clustered->update(lights, view.view, view.projection, depths, view.seconds);
}

void Renderer::Impl::drawObject(const Item& item, const Pass& pass, const FrameValues& frame) {
  const Object& o = item.object;
  const bool shadow = pass.mode == PassMode::Shadow;
  const ShaderProgram& program = shadow ? *item.depthProgram : *item.program;
  const RenderStates& s = states[static_cast<size_t>(o.shader)];
  const bool stats = pass.mode == PassMode::Stats;

  enable(GL_CULL_FACE, s.culling && (!stats || pass.culling) && !shadow);
  if (s.culling) {
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  }
  enable(GL_DEPTH_TEST, s.depthTest && (!stats || pass.depthTest));
  glDepthFunc(GL_LEQUAL);  // a sky drawn at depth 1 (z = w) passes where nothing is
  enable(GL_BLEND, s.blend && pass.mode == PassMode::Lit);
  if (s.blend) glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (pass.mode == PassMode::Depth || shadow) glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);

  const ObjectUniforms v = objectValues(o, item.plan.uniformLights, item.maskRow, frame,
                                        shadow ? std::span<const int>() : item.plan.shadowedLights);
  glUseProgram(program.id());
  for (const UniformSlot& u : program.uniforms()) {
    if (u.unit < 0) {
      setUniform(u, frame, v);
      continue;
    }
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u.unit));
    if (const auto [target, texture] = textureFor(u, o, item.plan.shadowedLights, resources, clustered, shadows);
        target != 0)
      glBindTexture(target, texture);
  }
  glBindVertexArray(shadow ? item.depthVao.get() : item.vao.get());
  glDrawElements(GL_TRIANGLES, resources.meshes[static_cast<size_t>(o.model)].indexCount,
                 GL_UNSIGNED_INT, nullptr);
}

}  // namespace phong
