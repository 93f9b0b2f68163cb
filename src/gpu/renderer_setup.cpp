// Renderer::create uploads a scene and builds its programs; setValues takes a changed scene's
// values; the queries tell how objects are drawn.
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "gpu/gl.h"
#include "gpu/light_variants.h"
#include "gpu/program.h"
#include "gpu/program_cache.h"
#include "gpu/renderer.h"
#include "gpu/renderer_impl.h"
#include "gpu/uploads.h"

namespace phong {

namespace {

// Whether `a` and `b` draw the same things: only their per-frame values may differ.
bool sameStructure(const Object& a, const Object& b) {
  return a.model == b.model && a.textures == b.textures && a.cubeTextures == b.cubeTextures &&
         a.shader == b.shader && a.lights == b.lights && a.heightMap == b.heightMap;
}

// Whether `program` reads a course shader's shadow inputs.
bool readsCourseShadow(const ShaderProgram& program) {
  for (const UniformSlot& u : program.uniforms())
    if (u.role == UniformRole::LightSpaceMatrix || u.role == UniformRole::ShadowMap) return true;
  return false;
}

std::string objectName(const Object& o) {
  return "object " + std::to_string(o.head.id) +
         (o.head.label.empty() ? "" : " ('" + o.head.label + "')");
}

// The program `o` is drawn with: for a shader that asks for it (the engine's phong.fs), one
// compiled for the object's lights (`defines` is set to that signature). Its messages would
// repeat those of the shader's own build, so they are dropped. A variant that does not build is
// a fault of the engine's shaders: the objects it was for are drawn with the shader's own
// program (the same picture, only slower), with a warning.
const ShaderProgram* programFor(Renderer::Impl& r, const Scene& scene, const Object& o,
                                const LightPlan& plan, const std::string& clusterDefines,
                                std::string& defines, Diagnostics& out) {
  const Shader& shader = scene.shaders[static_cast<size_t>(o.shader)];
  const ShaderProgram* own = r.programs[static_cast<size_t>(o.shader)];
  const ShadowMaps* shadows = r.shadows ? &*r.shadows : nullptr;
  defines = signatureOf(o, plan, scene, *own, r.lightComponents, clusterDefines, shadows);
  if (defines.empty()) return own;
  const ShaderProgram* variant = r.programCache.get(sceneProgramKey(o.shader, defines), [&] {
    Diagnostics messages;
    std::optional<ShaderProgram> built =
        ShaderProgram::build(withDefines(shader, defines), messages);
    // With flat inputs where the vertex shader may be one that writes them (phong.vs or a copy),
    // else (or when that does not link) with every value read from the uniforms.
    if (!built && passesLights(shader))
      built = ShaderProgram::build(
          withDefines(shader, lightDefines(o, plan.uniformLights, scene.lights,
                                           readsSpecularPower(*own), false, 0,
                                           plan.shadowedLights, shadows) +
                                  clusterDefines),
          messages);
    if (!built) {
      std::string why = "no message";
      for (const Diagnostic& m : messages.items())
        if (m.severity == Severity::Error) {
          why = m.message;
          break;
        }
      Diagnostic d;
      d.severity = Severity::Warning;
      d.file = scene.smPath.string();
      d.line = o.head.place.line;
      d.col = o.head.place.col;
      d.message = objectName(o) + ": " + own->name() +
                  " specialised for its lights does not build (" + why +
                  "), so it is drawn with the general program" +
                  (clusterDefines.empty() ? ": the same picture, more slowly"
                                          : ", without the lights it would look up per pixel");
      out.add(std::move(d));
    }
    return built;
  });
  return variant ? variant : own;
}

// Shader `index`'s vertex stage with a fragment stage that writes nothing: a shadow's depth pass.
const ShaderProgram* depthProgram(Renderer::Impl& r, const Scene& scene, int index) {
  return r.programCache.get({"shadow depth " + std::to_string(index), {}}, [&] {
    Shader depth = scene.shaders[static_cast<size_t>(index)];
    depth.fsPath = "shadow_depth.fs";
    depth.fsMap = {};
    depth.fsSource = isGlsl100(depth.vsSource)
                         ? "precision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n"
                         : "#version 300 es\nprecision mediump float;\nvoid main() {}\n";
    Diagnostics messages;  // the vertex stage's are the shader's own, reported with it
    return ShaderProgram::build(depth, messages);
  });
}

// The maps of every light some object of `drawn` takes the shadow of; when GL cannot hold them,
// none, and no object takes a shadow.
void makeShadowMaps(Renderer::Impl& r, const Scene& scene,
                    std::vector<std::pair<const Object*, LightPlan>>& drawn,
                    std::span<const int> courseLights, Diagnostics& out) {
  std::vector<int> lights;
  for (const auto& [object, plan] : drawn)
    for (int l : plan.shadowedLights)
      if (std::find(lights.begin(), lights.end(), l) == lights.end()) lights.push_back(l);
  if (lights.empty()) return;
  std::sort(lights.begin(), lights.end());
  std::string error;
  r.shadows = ShadowMaps::create(scene.lights, lights, courseLights, error);
  if (r.shadows) return;
  Diagnostic d;
  d.severity = Severity::Warning;
  d.file = scene.smPath.string();
  d.message = error + ": the scene is drawn without shadows";
  out.add(std::move(d));
  for (auto& [object, plan] : drawn) plan.shadowedLights.clear();
}

// The programs the objects that may cast draw their depth with.
void prepareCasters(Renderer::Impl& r, const Scene& scene) {
  if (!r.shadows) return;
  r.sceneCamera = scene.camera.position;
  for (Renderer::Impl::Item& item : r.items) {
    const RenderStates& states = r.states[static_cast<size_t>(item.object.shader)];
    if (!states.depthTest || states.blend) continue;
    item.depthProgram = depthProgram(r, scene, item.object.shader);
    if (item.depthProgram)
      item.depthVao = makeVertexArray(r.resources.meshes[static_cast<size_t>(item.object.model)],
                                      *item.depthProgram);
  }
}

// The corners of the box around `vertices`.
std::pair<glm::vec3, glm::vec3> bounds(const std::vector<NfgVertex>& vertices) {
  glm::vec3 lo(0.0f), hi(0.0f);
  for (size_t i = 0; i < vertices.size(); ++i) {
    lo = i == 0 ? vertices[i].pos : glm::min(lo, vertices[i].pos);
    hi = i == 0 ? vertices[i].pos : glm::max(hi, vertices[i].pos);
  }
  return {lo, hi};
}

}  // namespace

void Renderer::Impl::takeValues(const Scene& scene) {
  objects = scene.objects;
  lights = scene.lights;
  ambientColor = scene.ambientColor;
  ambientWeight = scene.ambientWeight;
  fog = scene.fog;
  farPlane = scene.camera.farPlane;
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

std::optional<Renderer> Renderer::create(const Scene& scene, Diagnostics& out) {
  const size_t errorsBefore = out.errorCount();
  auto r = std::make_unique<Impl>();
  r->resources = SceneResources::upload(scene);
  for (size_t i = 0; i < scene.shaders.size(); ++i) {
    const Shader& s = scene.shaders[i];
    r->programs.push_back(r->programCache.get(sceneProgramKey(static_cast<int>(i)),
                                              [&] { return ShaderProgram::build(s, out); }));
    r->states.push_back(s.states);
  }
  GLint maxVaryings = 0;
  glGetIntegerv(GL_MAX_VARYING_VECTORS, &maxVaryings);
  r->lightComponents = 4 * std::max(0, maxVaryings - kLightPassingStageVaryings - 4);
  // Which objects are drawn, and how their lights reach them (shading/light_plan.h).
  std::vector<std::pair<const Object*, LightPlan>> drawn;
  std::vector<int> clusteredLights;  // the union of the clustered plans', ascending
  std::vector<int> courseLights;     // the lights whose shadows course shaders read
  for (const Object& o : scene.objects) {
    const bool drawable = o.model >= 0 && o.model < static_cast<int>(r->resources.meshes.size()) &&
                          o.shader >= 0 && o.shader < static_cast<int>(r->programs.size());
    if (!drawable || !r->programs[static_cast<size_t>(o.shader)]) continue;
    const ShaderProgram& program = *r->programs[static_cast<size_t>(o.shader)];
    LightPlan plan = planLights(
        o, scene.lights, specialisesLights(scene.shaders[static_cast<size_t>(o.shader)].fsSource));
    if (static_cast<int>(plan.uniformLights.size()) > program.maxLights()) {
      Diagnostic d;
      d.severity = Severity::Warning;
      d.file = scene.smPath.string();
      d.line = o.head.place.line;
      d.col = o.head.place.col;
      d.message = objectName(o) + " lists " + std::to_string(plan.uniformLights.size()) +
                  " lights, but its shader (" + program.name() +
                  (program.glsl100() ? ", GLSL ES 1.00" : "") + ") takes at most " +
                  std::to_string(program.maxLights()) + ": it is lit by the first " +
                  std::to_string(program.maxLights()) + " (phong.vs/phong.fs take any number)";
      out.add(std::move(d));
      plan.uniformLights.resize(static_cast<size_t>(std::max(0, program.maxLights())));
    }
    if (readsCourseShadow(program))
      if (const int l = courseShadowLight(o, scene.lights); l >= 0) {
        plan.shadowedLights = {l};
        if (std::find(courseLights.begin(), courseLights.end(), l) == courseLights.end())
          courseLights.push_back(l);
      }
    if (plan.path == LightPath::Clustered) {
      std::vector<int> merged;
      std::set_union(clusteredLights.begin(), clusteredLights.end(), plan.clusteredLights.begin(),
                     plan.clusteredLights.end(), std::back_inserter(merged));
      clusteredLights = std::move(merged);
    }
    drawn.emplace_back(&o, std::move(plan));
  }
  if (!clusteredLights.empty()) r->clustered.emplace(std::move(clusteredLights));
  makeShadowMaps(*r, scene, drawn, courseLights, out);

  for (auto& [object, plan] : drawn) {
    const Object& o = *object;
    int maskRow = -1;
    std::string clusterDefines;
    if (plan.path == LightPath::Clustered) {
      maskRow = r->clustered->addMask(plan.clusteredLights);
      clusterDefines = ClusteredLights::defines(maskRow >= 0, scene.lights, plan.clusteredLights);
    }
    std::string defines;
    const ShaderProgram* program = programFor(*r, scene, o, plan, clusterDefines, defines, out);
    const auto [lo, hi] = bounds(scene.models[static_cast<size_t>(o.model)].mesh.vertices);
    r->items.push_back(
        {o, program, makeVertexArray(r->resources.meshes[static_cast<size_t>(o.model)], *program),
         static_cast<size_t>(&o - scene.objects.data()), lo, hi, std::move(defines),
         std::move(plan), maskRow, nullptr, {}});
  }
  if (r->clustered) r->clustered->upload();
  prepareCasters(*r, scene);
  r->modelCount = scene.models.size();
  r->textureCount = scene.textures.size();
  r->cubeCount = scene.cubeTextures.size();
  for (const Shader& s : scene.shaders) r->shaderSources.emplace_back(s.vsSource, s.fsSource);
  r->takeValues(scene);

  if (GLenum e = glGetError(); e != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", e);
    Diagnostic d;
    d.file = scene.rmPath.string();
    d.message = std::string("OpenGL error ") + code + " while uploading the scene's resources";
    out.add(std::move(d));
  }
  if (out.errorCount() > errorsBefore) return std::nullopt;
  return Renderer(std::move(r));
}

bool Renderer::setValues(const Scene& scene) {
  Impl& r = *impl_;
  if (scene.objects.size() != r.objects.size() || scene.models.size() != r.modelCount ||
      scene.textures.size() != r.textureCount || scene.cubeTextures.size() != r.cubeCount ||
      scene.shaders.size() != r.shaderSources.size() || scene.lights.size() != r.lights.size())
    return false;
  for (size_t i = 0; i < scene.shaders.size(); ++i)
    if (scene.shaders[i].vsSource != r.shaderSources[i].first ||
        scene.shaders[i].fsSource != r.shaderSources[i].second)
      return false;
  for (size_t i = 0; i < scene.lights.size(); ++i) {
    const Light &is = scene.lights[i], &was = r.lights[i];
    if (is.type != was.type || is.shadow != was.shadow || is.shadowSize != was.shadowSize ||
        is.shadowSoftness != was.shadowSoftness)
      return false;
  }
  for (size_t i = 0; i < scene.objects.size(); ++i)
    if (!sameStructure(scene.objects[i], r.objects[i])) return false;
  for (const Impl::Item& item : r.items) {
    const Object& o = scene.objects[item.sceneIndex];
    const LightPlan plan = planLights(o, scene.lights, true);  // compared for clustered ones
    if (item.plan.path == LightPath::Clustered &&
        (plan.uniformLights != item.plan.uniformLights ||
         plan.clusteredLights != item.plan.clusteredLights))
      return false;
    const ShaderProgram& own = *r.programs[static_cast<size_t>(o.shader)];
    const std::string clusterDefines =
        item.plan.path == LightPath::Clustered
            ? ClusteredLights::defines(item.maskRow >= 0, scene.lights, item.plan.clusteredLights)
            : std::string();
    if (signatureOf(o, item.plan, scene, own, r.lightComponents, clusterDefines,
                    r.shadows ? &*r.shadows : nullptr) !=
        item.lightDefines)
      return false;
  }
  for (Impl::Item& item : r.items) item.object = scene.objects[item.sceneIndex];
  r.takeValues(scene);
  return true;
}

Renderer::ReadValues Renderer::readValues(size_t object) const {
  ReadValues out;
  for (const Impl::Item& item : impl_->items) {
    if (item.sceneIndex != object) continue;
    // The shader's general program: a variant may have a value compiled in (a whole power).
    const ShaderProgram& general = *impl_->programs[static_cast<size_t>(item.object.shader)];
    for (const UniformSlot& u : general.uniforms()) {
      out.specularPower |= u.role == UniformRole::SpecularPower;
      out.reflectivity |= u.role == UniformRole::Reflectivity;
      out.refractionIndex |= u.role == UniformRole::RefractionIndex;
      out.fireDmax |= u.role == UniformRole::FireDmax;
      out.tiling |= u.role == UniformRole::Tiling;
    }
  }
  return out;
}

const LightPlan* Renderer::lightPlan(size_t object) const {
  for (const Impl::Item& item : impl_->items)
    if (item.sceneIndex == object) return &item.plan;
  return nullptr;
}

const ShadowMaps* Renderer::shadowMaps() const {
  return impl_->shadows ? &*impl_->shadows : nullptr;
}

void Renderer::redrawShadows() {
  if (impl_->shadows) impl_->shadows->invalidate();
}

size_t Renderer::variantCount() const { return impl_->programCache.variantCount(); }

const ShaderBindings* Renderer::bindings(size_t shader) const {
  if (shader >= impl_->programs.size() || !impl_->programs[shader]) return nullptr;
  return &impl_->programs[shader]->bindings();
}

}  // namespace phong
