#include "gpu/uploads.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>

namespace phong {

namespace {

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

}  // namespace

SceneResources SceneResources::upload(const Scene& scene) {
  SceneResources r;
  for (const Model& m : scene.models) r.meshes.push_back(uploadMesh(m.mesh));
  for (const Texture& t : scene.textures) r.textures.push_back(uploadTexture(t.image, t.sampler));
  for (const CubeTexture& c : scene.cubeTextures) r.cubes.push_back(uploadCube(c.faces, c.sampler));
  r.blank2D = uploadTexture(whitePixel(), Sampler{Wrap::Repeat, Filter::Nearest, Filter::Nearest});
  std::array<Image, 6> faces;
  faces.fill(whitePixel());
  r.blankCube = uploadCube(faces, Sampler{Wrap::Clamp, Filter::Nearest, Filter::Nearest});
  return r;
}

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

}  // namespace phong
