#include "gpu/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <span>
#include <string>
#include <vector>

#include "gpu/gl.h"
#include "gpu/light_variants.h"
#include "gpu/program.h"
#include "gpu/renderer_impl.h"

namespace phong {

namespace {

// ---- Uploads -------------------------------------------------------------------------------

Mesh uploadMesh(const NfgMesh& mesh) {
  Mesh m;
  m.vertices = gl::Buffer::create();
  m.indices = gl::Buffer::create();
  glBindBuffer(GL_ARRAY_BUFFER, m.vertices.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(NfgVertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  // The element buffer is bound with each object's vertex array; here it is only filled. WebGL
  // fixes a buffer's kind at its first binding, so it is filled bound as an element buffer, in a
  // vertex array of its own: no other vertex array's state changes.
  GLint boundArray = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &boundArray);
  const gl::VertexArray filling = gl::VertexArray::create();
  glBindVertexArray(filling.get());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices.get());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)), mesh.indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(static_cast<GLuint>(boundArray));
  m.indexCount = static_cast<GLsizei>(mesh.indices.size());
  return m;
}

GLint glWrap(Wrap w) {
  switch (w) {
    case Wrap::Repeat:
      return GL_REPEAT;
    case Wrap::Clamp:
      return GL_CLAMP_TO_EDGE;
    case Wrap::Mirror:
      return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

GLint glFilter(Filter f) {
  switch (f) {
    case Filter::Nearest:
      return GL_NEAREST;
    case Filter::Linear:
      return GL_LINEAR;
    case Filter::NearestMipmapNearest:
      return GL_NEAREST_MIPMAP_NEAREST;
    case Filter::LinearMipmapNearest:
      return GL_LINEAR_MIPMAP_NEAREST;
    case Filter::NearestMipmapLinear:
      return GL_NEAREST_MIPMAP_LINEAR;
    case Filter::LinearMipmapLinear:
      return GL_LINEAR_MIPMAP_LINEAR;
  }
  return GL_LINEAR;
}

bool usesMipmaps(Filter f) { return f != Filter::Nearest && f != Filter::Linear; }

void setSampler(GLenum target, const Sampler& s) {
  glTexParameteri(target, GL_TEXTURE_WRAP_S, glWrap(s.wrap));
  glTexParameteri(target, GL_TEXTURE_WRAP_T, glWrap(s.wrap));
  if (target == GL_TEXTURE_CUBE_MAP) glTexParameteri(target, GL_TEXTURE_WRAP_R, glWrap(s.wrap));
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, glFilter(s.minFilter));
  // Magnification has no mipmaps: a mipmap filter there means its base filter.
  const GLint mag = glFilter(s.magFilter);
  glTexParameteri(
      target, GL_TEXTURE_MAG_FILTER,
      mag == GL_NEAREST || mag == GL_NEAREST_MIPMAP_NEAREST || mag == GL_NEAREST_MIPMAP_LINEAR
          ? GL_NEAREST
          : GL_LINEAR);
}

// Image rows are bottom-up, which is what glTexImage2D reads.
void uploadImage(GLenum target, const Image& image) {
  const GLenum format = image.channels == 4 ? GL_RGBA : GL_RGB;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(target, 0, static_cast<GLint>(format), image.width, image.height, 0, format,
               GL_UNSIGNED_BYTE, image.pixels.data());
}

gl::Texture uploadTexture(const Image& image, const Sampler& sampler) {
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, t.get());
  uploadImage(GL_TEXTURE_2D, image);
  setSampler(GL_TEXTURE_2D, sampler);
  if (usesMipmaps(sampler.minFilter)) glGenerateMipmap(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
  return t;
}

gl::Texture uploadCube(const std::array<Image, 6>& faces, const Sampler& sampler) {
  gl::Texture t = gl::Texture::create();
  glBindTexture(GL_TEXTURE_CUBE_MAP, t.get());
  for (size_t i = 0; i < faces.size(); ++i)
    uploadImage(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(i), faces[i]);
  setSampler(GL_TEXTURE_CUBE_MAP, sampler);
  if (usesMipmaps(sampler.minFilter)) glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  return t;
}

Image whitePixel() { return Image{1, 1, 4, {255, 255, 255, 255}}; }

// Where each attribute lies in an NfgVertex, and how many floats it has.
struct AttributeLayout {
  AttributeRole role;
  size_t offset;
  GLint components;
};
constexpr AttributeLayout kLayout[] = {
    {AttributeRole::Position, offsetof(NfgVertex, pos), 3},
    {AttributeRole::Uv, offsetof(NfgVertex, uv), 2},
    {AttributeRole::Normal, offsetof(NfgVertex, norm), 3},
    {AttributeRole::Binormal, offsetof(NfgVertex, binorm), 3},
    {AttributeRole::Tangent, offsetof(NfgVertex, tgt), 3},
};

gl::VertexArray makeVertexArray(const Mesh& mesh, const ShaderProgram& program) {
  gl::VertexArray vao = gl::VertexArray::create();
  glBindVertexArray(vao.get());
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vertices.get());
  for (const AttributeSlot& slot : program.attributes()) {
    const auto a = std::find_if(std::begin(kLayout), std::end(kLayout),
                                [&](const AttributeLayout& l) { return l.role == slot.role; });
    if (slot.location < 0 || a == std::end(kLayout)) continue;
    const auto location = static_cast<GLuint>(slot.location);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, a->components, GL_FLOAT, GL_FALSE, sizeof(NfgVertex),
                          reinterpret_cast<const void*>(a->offset));
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.get());
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return vao;
}

// ---- Uniform values ------------------------------------------------------------------------

// Everything one object's uniforms take, computed before any is set.
struct DrawValues {
  glm::mat4 wvp{1.0f}, world{1.0f}, view{1.0f}, projection{1.0f}, viewProjection{1.0f};
  glm::mat4 worldView{1.0f};
  glm::mat3 normal{1.0f};
  glm::vec3 eye{0.0f};
  float time = 0.0f, tiling = 1.0f;
  glm::vec3 ambientColor{0.0f};
  float ambientWeight = 0.0f, specularPower = 10.0f;
  float reflectivity = 0.0f, refractionIndex = 0.0f, fireDmax = 0.0f;  // the Object's
  Fog fog;
  glm::vec3 lightPosition{0.0f};  // the first light's
  int lightCount = 0;
  glm::mat4 clusterView{1.0f};  // the clustered path's
  glm::vec4 clusterFrame{1.0f};
  int maskRow = -1;
  // Per light, packed: 1, 3 or 2 floats each.
  std::vector<float> type, posDir, color, specularColor, spotDirection, spotCos, range, directional;
};

void pack(std::vector<float>& to, glm::vec3 v) { to.insert(to.end(), {v.x, v.y, v.z}); }

// Sets a float/int/vector uniform (or array) from values of `components` floats each, adapting
// to how the shader declared it: a vec4 gets w = 1, an int is rounded. An array's elements past
// the data are zero (no light), so nothing is left over from the object drawn before.
void setValues(const UniformSlot& u, std::span<const float> data, int components) {
  const auto given = static_cast<int>(data.size() / static_cast<size_t>(components));
  const int count = u.size;
  auto at = [&](int i, int c) {
    if (i >= given) return 0.0f;
    return c < components ? data[static_cast<size_t>(i * components + c)] : (c == 3 ? 1.0f : 0.0f);
  };
  switch (u.type) {
    case GL_BOOL:
    case GL_INT: {
      std::vector<GLint> v;
      for (int i = 0; i < count; ++i)
        v.push_back(static_cast<GLint>(at(i, 0) + (at(i, 0) < 0 ? -0.5f : 0.5f)));
      glUniform1iv(u.location, count, v.data());
      return;
    }
    case GL_FLOAT:
    case GL_FLOAT_VEC2:
    case GL_FLOAT_VEC3:
    case GL_FLOAT_VEC4: {
      const int n = u.type == GL_FLOAT        ? 1
                    : u.type == GL_FLOAT_VEC2 ? 2
                    : u.type == GL_FLOAT_VEC3 ? 3
                                              : 4;
      std::vector<float> v;
      for (int i = 0; i < count; ++i)
        for (int c = 0; c < n; ++c) v.push_back(at(i, c));
      if (n == 1)
        glUniform1fv(u.location, count, v.data());
      else if (n == 2)
        glUniform2fv(u.location, count, v.data());
      else if (n == 3)
        glUniform3fv(u.location, count, v.data());
      else
        glUniform4fv(u.location, count, v.data());
      return;
    }
    default:
      return;  // ShaderProgram::build only keeps types that fit
  }
}

void setValue(const UniformSlot& u, float v) { setValues(u, std::span<const float>(&v, 1), 1); }
void setValue(const UniformSlot& u, glm::vec3 v) {
  setValues(u, std::span<const float>(&v.x, 3), 3);
}

void setMatrix(const UniformSlot& u, const glm::mat4& m) {
  if (u.type == GL_FLOAT_MAT4) glUniformMatrix4fv(u.location, 1, GL_FALSE, glm::value_ptr(m));
}

// A light field: the whole array, or the one light a struct array's member holds.
void setLightValues(const UniformSlot& u, const std::vector<float>& v, int components) {
  if (u.element < 0) return setValues(u, std::span<const float>(v), components);
  const auto from = static_cast<size_t>(u.element * components);
  const std::span<const float> all(v);
  setValues(u, from < v.size() ? all.subspan(from, static_cast<size_t>(components)) : all.first(0),
            components);
}

void setUniform(const UniformSlot& u, const DrawValues& v) {
  switch (u.role) {
    case UniformRole::WorldViewProjection:
      return setMatrix(u, v.wvp);
    case UniformRole::World:
      return setMatrix(u, v.world);
    case UniformRole::View:
      return setMatrix(u, v.view);
    case UniformRole::Projection:
      return setMatrix(u, v.projection);
    case UniformRole::ViewProjection:
      return setMatrix(u, v.viewProjection);
    case UniformRole::WorldView:
      return setMatrix(u, v.worldView);
    case UniformRole::NormalMatrix:
      if (u.type == GL_FLOAT_MAT3)
        glUniformMatrix3fv(u.location, 1, GL_FALSE, glm::value_ptr(v.normal));
      else
        setMatrix(u, glm::mat4(v.normal));
      return;
    case UniformRole::CameraPosition:
      return setValue(u, v.eye);
    case UniformRole::Time:
      return setValue(u, v.time);
    case UniformRole::Tiling:
      return setValue(u, v.tiling);
    case UniformRole::FogColor:
      return setValue(u, v.fog.color);
    case UniformRole::FogStart:
      return setValue(u, v.fog.start);
    case UniformRole::FogRange:
      return setValue(u, v.fog.range);
    case UniformRole::FogEnd:
      return setValue(u, v.fog.start + v.fog.range);
    case UniformRole::AmbientColor:
      return setValue(u, v.ambientColor);
    case UniformRole::AmbientWeight:
      return setValue(u, v.ambientWeight);
    case UniformRole::SpecularPower:
      return setValue(u, v.specularPower);
    case UniformRole::Reflectivity:
      return setValue(u, v.reflectivity);
    case UniformRole::RefractionIndex:
      return setValue(u, v.refractionIndex);
    case UniformRole::FireDmax:
      return setValue(u, v.fireDmax);
    case UniformRole::NumLights:
      return setValue(u, static_cast<float>(v.lightCount));
    case UniformRole::LightPosition:
      return setValue(u, v.lightPosition);
    case UniformRole::LightType:
      return setLightValues(u, v.type, 1);
    case UniformRole::LightPosDir:
      return setLightValues(u, v.posDir, 3);
    case UniformRole::LightColor:
      return setLightValues(u, v.color, 3);
    case UniformRole::LightSpecularColor:
      return setLightValues(u, v.specularColor, 3);
    case UniformRole::LightSpotDirection:
      return setLightValues(u, v.spotDirection, 3);
    case UniformRole::LightSpotCos:
      return setLightValues(u, v.spotCos, 2);
    case UniformRole::LightRange:
      return setLightValues(u, v.range, 1);
    case UniformRole::LightIsDirectional:
      return setLightValues(u, v.directional, 1);
    case UniformRole::ClusterView:
      return setMatrix(u, v.clusterView);
    case UniformRole::ClusterFrame:
      if (u.type == GL_FLOAT_VEC4) glUniform4fv(u.location, 1, glm::value_ptr(v.clusterFrame));
      return;
    case UniformRole::LightMaskRow:
      return setValue(u, static_cast<float>(v.maskRow));
    case UniformRole::ClusterLists:
    case UniformRole::LightMask:
    case UniformRole::Texture:
    case UniformRole::CubeTexture:
    case UniformRole::Unknown:
      return;  // samplers: their units are fixed at link time
  }
}

// Whether `a` and `b` draw the same things: only their per-frame values may differ.
bool sameStructure(const Object& a, const Object& b) {
  return a.model == b.model && a.textures == b.textures && a.cubeTextures == b.cubeTextures &&
         a.shader == b.shader && a.lights == b.lights && a.heightMap == b.heightMap;
}

std::string objectName(const Object& o) {
  return "object " + std::to_string(o.head.id) +
         (o.head.label.empty() ? "" : " ('" + o.head.label + "')");
}

}  // namespace

// ---- Matrices ------------------------------------------------------------------------------

glm::mat4 viewMatrix(const Camera& camera) {
  return glm::lookAt(camera.position, camera.target, camera.up);
}

glm::mat4 projectionMatrix(const Camera& camera, int width, int height) {
  const float aspect =
      camera.aspect.value_or(static_cast<float>(width) / static_cast<float>(std::max(height, 1)));
  return glm::perspective(camera.fovY, aspect, camera.nearPlane, camera.farPlane);
}

// ---- Renderer ------------------------------------------------------------------------------

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

std::optional<Renderer> Renderer::create(const Scene& scene, Diagnostics& out) {
  const size_t errorsBefore = out.errorCount();
  auto r = std::make_unique<Impl>();
  for (const Model& m : scene.models) r->meshes.push_back(uploadMesh(m.mesh));
  for (const Texture& t : scene.textures) r->textures.push_back(uploadTexture(t.image, t.sampler));
  for (const CubeTexture& c : scene.cubeTextures)
    r->cubes.push_back(uploadCube(c.faces, c.sampler));
  r->blank2D = uploadTexture(whitePixel(), Sampler{Wrap::Repeat, Filter::Nearest, Filter::Nearest});
  {
    std::array<Image, 6> faces;
    faces.fill(whitePixel());
    r->blankCube = uploadCube(faces, Sampler{Wrap::Clamp, Filter::Nearest, Filter::Nearest});
  }
  for (const Shader& s : scene.shaders) {
    r->programs.push_back(ShaderProgram::build(s, out));
    r->states.push_back(s.states);
  }
  // The program an object is drawn with: for a shader that asks for it (the engine's phong.fs),
  // one compiled for the object's lights. Its messages would repeat those of the shader's own
  // build above, so they are dropped. A variant that does not build is a fault of the engine's
  // shaders: the objects it was for are drawn with the shader's own program (the same picture,
  // only slower), with a warning.
  GLint maxVaryings = 0;
  glGetIntegerv(GL_MAX_VARYING_VECTORS, &maxVaryings);
  const int lightComponents = 4 * std::max(0, maxVaryings - kLightPassingStageVaryings - 4);
  r->lightComponents = lightComponents;
  auto programFor = [&](const Object& o, const LightPlan& plan, const std::string& clusterDefines,
                        std::string& defines) -> const ShaderProgram* {
    const Shader& shader = scene.shaders[static_cast<size_t>(o.shader)];
    const ShaderProgram* own = &*r->programs[static_cast<size_t>(o.shader)];
    defines = signatureOf(o, plan, scene, *own, lightComponents, clusterDefines);
    if (defines.empty()) return own;
    // With flat inputs where the vertex shader may be one that writes them (phong.vs or a copy),
    // else (or when that does not link) with every value read from the uniforms.
    const bool mayPass = passesLights(shader);
    const bool integerPower = readsSpecularPower(*own);
    auto [at, added] = r->variantOf.try_emplace({o.shader, defines}, nullptr);
    if (added) {
      Diagnostics messages;
      auto build = [&](const std::string& d) {
        Shader variant = shader;
        variant.vsSource = insertAfterVersion(shader.vsSource, d);
        variant.fsSource = insertAfterVersion(shader.fsSource, d);
        return ShaderProgram::build(variant, messages);
      };
      std::optional<ShaderProgram> built = build(defines);
      if (!built && mayPass)
        built = build(lightDefines(o, plan.uniformLights, scene.lights, integerPower, false, 0) +
                      clusterDefines);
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
      at->second = &r->variants.emplace_back(std::move(built));
    }
    return *at->second ? &**at->second : own;
  };

  // Which objects are drawn, and how their lights reach them (shading/light_plan.h).
  std::vector<std::pair<const Object*, LightPlan>> drawn;
  std::vector<int> clusteredLights;  // the union of the clustered plans', ascending
  for (const Object& o : scene.objects) {
    const bool drawable = o.model >= 0 && o.model < static_cast<int>(r->meshes.size()) &&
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
                  std::to_string(program.maxLights()) +
                  " (phong.vs/phong.fs take any number)";
      out.add(std::move(d));
      plan.uniformLights.resize(static_cast<size_t>(std::max(0, program.maxLights())));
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

  for (auto& [object, plan] : drawn) {
    const Object& o = *object;
    int maskRow = -1;
    std::string clusterDefines;
    if (plan.path == LightPath::Clustered) {
      maskRow = r->clustered->addMask(plan.clusteredLights);
      clusterDefines =
          ClusteredLights::defines(maskRow >= 0, scene.lights, plan.clusteredLights);
    }
    std::string defines;
    const ShaderProgram* program = programFor(o, plan, clusterDefines, defines);
    const std::vector<NfgVertex>& vertices =
        scene.models[static_cast<size_t>(o.model)].mesh.vertices;
    glm::vec3 lo(0.0f), hi(0.0f);
    for (size_t i = 0; i < vertices.size(); ++i) {
      const glm::vec3 p = vertices[i].pos;
      lo = i == 0 ? p : glm::min(lo, p);
      hi = i == 0 ? p : glm::max(hi, p);
    }
    r->items.push_back({o, program,
                        makeVertexArray(r->meshes[static_cast<size_t>(o.model)], *program),
                        static_cast<size_t>(&o - scene.objects.data()), lo, hi,
                        std::move(defines), std::move(plan), maskRow});
  }
  if (r->clustered) r->clustered->upload();
  r->objects = scene.objects;
  r->modelCount = scene.models.size();
  r->textureCount = scene.textures.size();
  r->cubeCount = scene.cubeTextures.size();
  for (const Shader& s : scene.shaders) r->shaderSources.emplace_back(s.vsSource, s.fsSource);
  r->lights = scene.lights;
  r->ambientColor = scene.ambientColor;
  r->ambientWeight = scene.ambientWeight;
  r->fog = scene.fog;
  r->farPlane = scene.camera.farPlane;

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
  for (size_t i = 0; i < scene.lights.size(); ++i)
    if (scene.lights[i].type != r.lights[i].type) return false;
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
    const std::string clusterDefines = item.plan.path == LightPath::Clustered
                                           ? ClusteredLights::defines(item.maskRow >= 0,
                                                                      scene.lights,
                                                                      item.plan.clusteredLights)
                                           : std::string();
    if (signatureOf(o, item.plan, scene, own, r.lightComponents, clusterDefines) !=
        item.lightDefines)
      return false;
  }
  for (Impl::Item& item : r.items) item.object = scene.objects[item.sceneIndex];
  r.objects = scene.objects;
  r.lights = scene.lights;
  r.ambientColor = scene.ambientColor;
  r.ambientWeight = scene.ambientWeight;
  r.fog = scene.fog;
  r.farPlane = scene.camera.farPlane;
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

size_t Renderer::variantCount() const { return impl_->variants.size(); }

const ShaderBindings* Renderer::bindings(size_t shader) const {
  if (shader >= impl_->programs.size() || !impl_->programs[shader]) return nullptr;
  return &impl_->programs[shader]->bindings();
}

void Renderer::draw(const Camera& camera, double seconds, int width, int height) {
  draw(viewMatrix(camera), projectionMatrix(camera, width, height), camera.position, seconds, width,
       height);
}

void Renderer::draw(const glm::mat4& view, const glm::mat4& projection, const glm::vec3& eye,
                    double seconds, int width, int height) {
  glViewport(0, 0, width, height);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(kClearColour.r, kClearColour.g, kClearColour.b, 1.0f);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  impl_->prepareFrame(view, projection, seconds);
  for (const Impl::Item& item : impl_->items)
    if (item.object.visible) impl_->drawObject(item, view, projection, eye, seconds);
  glBindVertexArray(0);
  glUseProgram(0);
}

void Renderer::Impl::prepareFrame(const glm::mat4& view, const glm::mat4& projection,
                                  double seconds) {
  if (!clustered) return;
  // The depths the bounds of the visible objects that look lights up span: the clusters'
  // slices are cut between them.
  glm::vec2 depths(std::numeric_limits<float>::max(), 0.0f);
  for (const Item& item : items) {
    if (!item.object.visible || item.plan.path != LightPath::Clustered) continue;
    const glm::mat4 toView = view * item.object.world();
    for (int corner = 0; corner < 8; ++corner) {
      const glm::vec3 p((corner & 1) ? item.boundsMax.x : item.boundsMin.x,
                        (corner & 2) ? item.boundsMax.y : item.boundsMin.y,
                        (corner & 4) ? item.boundsMax.z : item.boundsMin.z);
      const float depth = -(toView * glm::vec4(p, 1.0f)).z;
      depths = {std::min(depths.x, depth), std::max(depths.y, depth)};
    }
  }
  clustered->update(lights, view, projection, depths, seconds);
}

void Renderer::Impl::drawObject(const Item& item, const glm::mat4& view,
                                const glm::mat4& projection, const glm::vec3& eye, double seconds) {
  const Object& o = item.object;
  const ShaderProgram& program = *item.program;
  const RenderStates& s = states[static_cast<size_t>(o.shader)];

  if (s.culling && drawOverride.culling) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
  } else {
    glDisable(GL_CULL_FACE);
  }
  if (s.depthTest && drawOverride.depthTest) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);  // a sky drawn at depth 1 (z = w) passes where nothing is
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  if (s.blend && !drawOverride.stats) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }

  DrawValues v;
  v.world = o.world();
  v.view = view;
  v.projection = projection;
  v.viewProjection = projection * view;
  v.wvp = v.viewProjection * v.world;
  v.worldView = view * v.world;
  v.normal = glm::inverseTranspose(glm::mat3(v.world));
  v.eye = eye;
  v.time = static_cast<float>(seconds);
  v.tiling = o.tiling;
  v.ambientColor = ambientColor;
  v.ambientWeight = o.ambientWeight.value_or(ambientWeight);
  v.specularPower = o.specularPower;
  v.reflectivity = o.reflectivity;
  v.refractionIndex = o.refractionIndex;
  v.fireDmax = o.fireDmax;
  // No fog: it starts far beyond anything drawn.
  v.fog = o.fog ? *o.fog : fog ? *fog : Fog{kClearColour, farPlane * 1000.0f, 1.0f};
  if (clustered) {
    v.clusterView = clustered->view();
    v.clusterFrame = clustered->frame();
    v.maskRow = item.maskRow;
  }
  for (int index : item.plan.uniformLights) {
    const LightState l = lightAt(lights[static_cast<size_t>(index)], seconds);
    if (v.lightCount == 0)
      v.lightPosition =
          l.type == LightType::Directional ? lights[static_cast<size_t>(index)].posDir : l.position;
    v.type.push_back(lightTypeCode(l.type));
    pack(v.posDir, l.type == LightType::Directional ? l.direction : l.position);
    pack(v.color, l.color);
    pack(v.specularColor, l.specularColor);
    pack(v.spotDirection, l.spotDirection);
    v.spotCos.insert(v.spotCos.end(), {l.cosInner, l.cosOuter});
    v.range.push_back(l.range);
    v.directional.push_back(l.type == LightType::Directional ? 1.0f : 0.0f);
    ++v.lightCount;
  }

  glUseProgram(program.id());
  for (const UniformSlot& u : program.uniforms()) {
    if (u.unit >= 0) {
      glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(u.unit));
      if (u.role == UniformRole::ClusterLists || u.role == UniformRole::LightMask) {
        if (clustered)
          glBindTexture(GL_TEXTURE_2D, u.role == UniformRole::ClusterLists
                                           ? clustered->listsTexture()
                                           : clustered->maskTexture());
      } else if (u.type == GL_SAMPLER_CUBE) {
        GLuint cube = blankCube.get();
        if (u.role == UniformRole::CubeTexture && !o.cubeTextures.empty()) {
          // Its cube texture u.index, or its first when it has fewer.
          const size_t k =
              u.index < static_cast<int>(o.cubeTextures.size()) ? static_cast<size_t>(u.index) : 0;
          if (o.cubeTextures[k] >= 0 && o.cubeTextures[k] < static_cast<int>(cubes.size()))
            cube = cubes[static_cast<size_t>(o.cubeTextures[k])].get();
        } else if (u.role == UniformRole::CubeTexture && !cubes.empty()) {
          cube = cubes[0].get();  // an object that names none reflects the scene's sky
        }
        glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
      } else if (u.type == GL_SAMPLER_2D) {
        GLuint texture = blank2D.get();
        if (u.role == UniformRole::Texture && u.index < static_cast<int>(o.textures.size())) {
          const int t = o.textures[static_cast<size_t>(u.index)];
          if (t >= 0 && t < static_cast<int>(textures.size()))
            texture = textures[static_cast<size_t>(t)].get();
        }
        glBindTexture(GL_TEXTURE_2D, texture);
      }
      continue;
    }
    setUniform(u, v);
  }
  glBindVertexArray(item.vao.get());
  glDrawElements(GL_TRIANGLES, meshes[static_cast<size_t>(o.model)].indexCount, GL_UNSIGNED_INT,
                 nullptr);
}

}  // namespace phong
