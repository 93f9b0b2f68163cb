// glTF meshes: tinygltf reads the JSON (or GLB) and the buffers; we check every index, type and
// byte range it hands over before reading a byte, then flatten the scene into one NfgMesh.
#include "formats/gltf.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "formats/mesh_fill.h"
#include "formats/tinygltf_config.h"

namespace phong {
namespace {

// ---- Where things are in the JSON text (for messages only) ---------------------------------

// A step of a path from the JSON root: an object key, or (key empty) an array index.
struct Step {
  std::string_view key;
  size_t index = 0;
};
using Path = std::vector<Step>;

std::string describe(const Path& path) {
  std::string s;
  for (const Step& st : path) {
    if (st.key.empty())
      s += "[" + std::to_string(st.index) + "]";
    else
      s += (s.empty() ? "" : ".") + std::string(st.key);
  }
  return s;
}

// Finds a value's offset in JSON text that tinygltf has parsed already. Iterative, no allocation.
class JsonLocator {
 public:
  explicit JsonLocator(std::string_view text) : t_(text) {}

  size_t find(const Path& path) const {
    size_t p = ws(0);
    for (const Step& st : path) {
      if (p >= t_.size()) return npos;
      if (!st.key.empty()) {
        if (t_[p] != '{') return npos;
        p = ws(p + 1);
        for (;;) {
          if (p >= t_.size() || t_[p] != '"') return npos;
          const size_t keyEnd = skipString(p);
          const std::string_view key = t_.substr(p + 1, keyEnd - p - 2);
          p = ws(keyEnd);
          if (p >= t_.size() || t_[p] != ':') return npos;
          p = ws(p + 1);
          if (key == st.key) break;
          p = ws(skipValue(p));
          if (p >= t_.size() || t_[p] != ',') return npos;
          p = ws(p + 1);
        }
      } else {
        if (t_[p] != '[') return npos;
        p = ws(p + 1);
        for (size_t i = 0; i < st.index; ++i) {
          if (p >= t_.size() || t_[p] == ']') return npos;
          p = ws(skipValue(p));
          if (p >= t_.size() || t_[p] != ',') return npos;
          p = ws(p + 1);
        }
        if (p >= t_.size() || t_[p] == ']') return npos;
      }
    }
    return p;
  }

  static constexpr size_t npos = std::string_view::npos;

 private:
  size_t ws(size_t p) const {
    while (p < t_.size() && (t_[p] == ' ' || t_[p] == '\t' || t_[p] == '\n' || t_[p] == '\r')) ++p;
    return p;
  }
  // From an opening quote to just past the closing one.
  size_t skipString(size_t p) const {
    for (++p; p < t_.size(); ++p) {
      if (t_[p] == '\\')
        ++p;
      else if (t_[p] == '"')
        return p + 1;
    }
    return t_.size();
  }
  size_t skipValue(size_t p) const {
    if (p >= t_.size()) return p;
    if (t_[p] == '"') return skipString(p);
    if (t_[p] != '{' && t_[p] != '[') {
      while (p < t_.size() && std::strchr(",}] \t\r\n", t_[p]) == nullptr) ++p;
      return p;
    }
    size_t depth = 0;
    while (p < t_.size()) {
      const char c = t_[p];
      if (c == '"') {
        p = skipString(p);
        continue;
      }
      if (c == '{' || c == '[') ++depth;
      if ((c == '}' || c == ']') && --depth == 0) return p + 1;
      ++p;
    }
    return p;
  }

  std::string_view t_;
};

// tinygltf reads "extras" and "extensions" recursively: JSON nested deeper than any glTF needs
// is refused before it is handed over, so that a hostile file cannot exhaust the stack.
constexpr size_t kMaxJsonDepth = 64;

// The offset of the first bracket past kMaxJsonDepth levels, or npos.
size_t tooDeep(std::string_view t) {
  size_t depth = 0;
  bool inString = false;
  for (size_t i = 0; i < t.size(); ++i) {
    const char c = t[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) return i;
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

// Reports against the JSON: at the line of a path's value in a .gltf, without a line in a .glb.
class Reporter {
 public:
  Reporter(Diagnostics& out, std::string_view file, std::string_view json, bool binary)
      : report_(out, std::string(file), binary ? std::string_view() : json),
        json_(json),
        binary_(binary) {}

  void error(const Path& at, const std::string& message) { place(at, message, true); }
  void warning(const Path& at, const std::string& message) { place(at, message, false); }
  void errorAtOffset(size_t offset, int length, const std::string& message) {
    int line = 0, col = 0;
    lineCol(offset, line, col);
    report_.error(line, col, length, message);
  }
  SourceReporter& source() { return report_; }
  bool binary() const { return binary_; }
  std::string_view json() const { return json_; }

 private:
  void place(const Path& at, const std::string& message, bool isError) {
    const std::string m = describe(at) + ": " + message;
    int line = 0, col = 0;
    if (!binary_) lineCol(JsonLocator(json_).find(at), line, col);
    if (isError)
      report_.error(line, col, 1, m);
    else
      report_.warning(line, col, 1, m);
  }
  void lineCol(size_t offset, int& line, int& col) const {
    if (binary_ || offset >= json_.size()) return;
    line = 1;
    size_t lineStart = 0;
    for (size_t i = 0; i < offset; ++i)
      if (json_[i] == '\n') {
        ++line;
        lineStart = i + 1;
      }
    col = static_cast<int>(offset - lineStart) + 1;
  }

  SourceReporter report_;
  std::string_view json_;
  bool binary_;
};

// ---- Files and images for tinygltf ----------------------------------------------------------

// What tinygltf's file callbacks see: buffers read through the caller, each once.
struct ExternalFiles {
  const GltfOptions* options = nullptr;
  std::map<std::string, std::vector<unsigned char>> read;
  std::map<std::string, std::string> missing;  // uri -> why
};

std::string withoutDotSlash(const std::string& p) {
  return p.rfind("./", 0) == 0 ? p.substr(2) : p;
}

bool fileExists(const std::string& path, void* user) {
  auto& files = *static_cast<ExternalFiles*>(user);
  const std::string uri = withoutDotSlash(path);
  if (files.read.count(uri)) return true;
  if (files.missing.count(uri)) return false;
  std::string why = "external files are not read here";
  std::optional<std::string> bytes;
  if (files.options->readExternal) bytes = files.options->readExternal(uri, why);
  if (!bytes) {
    files.missing[uri] = why;
    return false;
  }
  files.read[uri].assign(bytes->begin(), bytes->end());
  return true;
}

std::string expandPath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
  auto& files = *static_cast<ExternalFiles*>(user);
  auto it = files.read.find(withoutDotSlash(path));
  if (it == files.read.end()) {
    if (err) *err = "not read";
    return false;
  }
  *out = it->second;
  return true;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
  if (err) *err = "phong writes no glTF files";
  return false;
}

// Images are not used (textures come from SM.txt): accepted unread.
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;
}

// ---- tinygltf's messages ----------------------------------------------------------------------

std::vector<std::string> linesOf(const std::string& s) {
  std::vector<std::string> lines;
  size_t from = 0;
  while (from < s.size()) {
    size_t end = s.find('\n', from);
    if (end == std::string::npos) end = s.size();
    std::string l = s.substr(from, end - from);
    while (!l.empty() && (l.back() == ' ' || l.back() == '\r')) l.pop_back();
    if (!l.empty()) lines.push_back(std::move(l));
    from = end + 1;
  }
  return lines;
}

// nlohmann::json's "... parse error at line 3, column 5: syntax error ...": where and what.
bool jsonSyntaxError(const std::string& m, int& line, int& col, std::string& what) {
  const size_t at = m.find("parse error at line ");
  if (at == std::string::npos) return false;
  const char* p = m.c_str() + at + std::strlen("parse error at line ");
  char* end = nullptr;
  const long l = std::strtol(p, &end, 10);
  if (end == p || std::strncmp(end, ", column ", 9) != 0) return false;
  p = end + 9;
  const long c = std::strtol(p, &end, 10);
  if (end == p || l < 1 || c < 0 || l > 1000000000 || c > 1000000000) return false;
  line = static_cast<int>(l);
  col = static_cast<int>(c);
  what = *end == ':' ? std::string(end + 1) : std::string(end);
  while (!what.empty() && what.front() == ' ') what.erase(0, 1);
  return true;
}

void reportLibraryMessages(const std::string& err, const std::string& warn,
                           const ExternalFiles& files, Reporter& r) {
  bool reportedMissing = false;
  for (const auto& [uri, why] : files.missing) {
    // Where the file names it: the uri as written, in quotes.
    const size_t at = r.json().find("\"" + uri + "\"");
    const std::string m = "cannot read the buffer file '" + uri + "': " + why;
    if (!r.binary() && at != std::string_view::npos)
      r.errorAtOffset(at, static_cast<int>(uri.size()) + 2, m);
    else
      r.source().error(m);
    reportedMissing = true;
  }
  for (const std::string& m : linesOf(err)) {
    int line = 0, col = 0;
    std::string what;
    if (jsonSyntaxError(m, line, col, what)) {
      if (r.binary())
        r.source().error("bad JSON in the GLB's JSON chunk, line " + std::to_string(line) +
                         ", column " + std::to_string(col) + ": " + what);
      else
        r.source().error(line, col, 1, "bad JSON: " + what);
      continue;
    }
    // The missing file, said once above.
    if (reportedMissing && m.rfind("File not found", 0) == 0) continue;
    r.source().error("tinygltf: " + m);
  }
  for (const std::string& m : linesOf(warn)) r.source().warning("tinygltf: " + m);
}

// ---- Accessors --------------------------------------------------------------------------------

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type";
  }
}

const char* componentName(int c) {
  switch (c) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT";
    default:
      return "an unknown component type";
  }
}

size_t componentSize(int c) {
  switch (c) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// An accessor checked against its buffer view and buffer: every element lies inside.
struct Elements {
  const uint8_t* base = nullptr;  // null: no buffer view, every element is zero
  size_t stride = 0;
  size_t count = 0;
  int components = 1;
  int componentType = 0;
  bool normalized = false;

  // Component c of element i, as a float (normalized integers scaled to [0, 1]).
  float at(size_t i, int c) const {
    if (!base) return 0.0f;
    const uint8_t* p = base + i * stride + size_t(c) * componentSize(componentType);
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return float(*p) / (normalized ? 255.0f : 1.0f);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t s;
        std::memcpy(&s, p, 2);
        return float(s) / (normalized ? 65535.0f : 1.0f);
      }
      default:
        return 0.0f;
    }
  }
  uint32_t index(size_t i) const {
    if (!base) return 0;
    const uint8_t* p = base + i * stride;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return *p;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t s;
        std::memcpy(&s, p, 2);
        return s;
      }
      default: {
        uint32_t u;
        std::memcpy(&u, p, 4);
        return u;
      }
    }
  }
};

// The most elements an accessor without a buffer view (all zeros) may have.
constexpr size_t kMaxZeroElements = size_t(1) << 20;

struct Expected {
  int type;
  std::vector<int> componentTypes;
  bool normalizedIntegers = false;  // integer component types must be normalized
};

// ---- The scene, flattened -------------------------------------------------------------------

class Flattener {
 public:
  Flattener(const tinygltf::Model& model, Reporter& report) : m_(model), r_(report) {}

  bool run(NfgMesh& mesh) {
    // A required extension (Draco compression, quantized attributes, ...) changes what the
    // accessors mean: reading them as plain data would give a wrong mesh without a word.
    for (size_t i = 0; i < m_.extensionsRequired.size(); ++i) {
      r_.error({{"extensionsRequired"}, {"", i}},
               "the file requires the extension " + m_.extensionsRequired[i] +
                   ", which phong does not support (it reads plain glTF 2.0 only)");
      return false;
    }
    if (m_.scenes.empty()) {
      for (size_t i = 0; i < m_.meshes.size(); ++i)
        if (!addMesh(i, glm::dmat4(1.0), mesh)) return false;
      return finish(mesh);
    }
    const size_t scene = m_.defaultScene >= 0 ? size_t(m_.defaultScene) : 0;
    if (scene >= m_.scenes.size()) {
      r_.error({{"scene"}}, "names scene " + std::to_string(scene) + ", but the file has " +
                                std::to_string(m_.scenes.size()));
      return false;
    }
    std::vector<bool> visited(m_.nodes.size(), false);
    struct Pending {
      int node;
      glm::dmat4 parent;
      Path from;  // where the node is named, for messages
    };
    std::vector<Pending> stack;
    const std::vector<int>& roots = m_.scenes[scene].nodes;
    for (size_t i = roots.size(); i-- > 0;)
      stack.push_back({roots[i], glm::dmat4(1.0), {{"scenes"}, {"", scene}, {"nodes"}, {"", i}}});
    while (!stack.empty()) {
      Pending p = std::move(stack.back());
      stack.pop_back();
      if (p.node < 0 || size_t(p.node) >= m_.nodes.size()) {
        r_.error(p.from, "names node " + std::to_string(p.node) + ", but the file has " +
                             std::to_string(m_.nodes.size()));
        return false;
      }
      const size_t n = size_t(p.node);
      if (visited[n]) {
        r_.error(p.from, "node " + std::to_string(n) +
                             " is placed twice (nodes must form trees, without cycles)");
        return false;
      }
      visited[n] = true;
      const tinygltf::Node& node = m_.nodes[n];
      glm::dmat4 local;
      if (!localTransform(n, local)) return false;
      const glm::dmat4 world = p.parent * local;
      if (node.mesh >= 0) {
        if (size_t(node.mesh) >= m_.meshes.size()) {
          r_.error({{"nodes"}, {"", n}, {"mesh"}}, "names mesh " + std::to_string(node.mesh) +
                                                       ", but the file has " +
                                                       std::to_string(m_.meshes.size()));
          return false;
        }
        if (!addMesh(size_t(node.mesh), world, mesh)) return false;
      }
      for (size_t c = node.children.size(); c-- > 0;)
        stack.push_back({node.children[c], world, {{"nodes"}, {"", n}, {"children"}, {"", c}}});
    }
    return finish(mesh);
  }

 private:
  bool localTransform(size_t n, glm::dmat4& out) {
    const tinygltf::Node& node = m_.nodes[n];
    const Path at{{"nodes"}, {"", n}};
    auto sized = [&](const std::vector<double>& v, size_t want, const char* what) {
      if (v.empty() || v.size() == want) return true;
      r_.error(at, std::string(what) + " has " + std::to_string(v.size()) + " numbers, expected " +
                       std::to_string(want));
      return false;
    };
    if (!sized(node.matrix, 16, "matrix") || !sized(node.translation, 3, "translation") ||
        !sized(node.rotation, 4, "rotation") || !sized(node.scale, 3, "scale"))
      return false;
    if (node.matrix.size() == 16) {
      out = glm::make_mat4(node.matrix.data());  // column-major, as glm
    } else {
      glm::dmat4 t(1.0), s(1.0);
      if (!node.translation.empty())
        t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
      if (!node.scale.empty())
        for (int k = 0; k < 3; ++k) s[k][k] = node.scale[size_t(k)];
      glm::dmat4 rot(1.0);
      if (!node.rotation.empty()) {
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 0.0) || !std::isfinite(len)) {
          r_.error(at, "rotation is not a unit quaternion (length " + std::to_string(len) + ")");
          return false;
        }
        rot = glm::mat4_cast(q / len);
      }
      out = t * rot * s;
    }
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k)
        if (!std::isfinite(out[c][k])) {
          r_.error(at, "its transform holds a number that is not finite");
          return false;
        }
    return true;
  }

  // Checks accessor `index` (named at `from`) against what `use` expects.
  std::optional<Elements> elements(int index, const Path& from, const std::string& use,
                                   const Expected& want) {
    if (index < 0 || size_t(index) >= m_.accessors.size()) {
      r_.error(from, use + " names accessor " + std::to_string(index) + ", but the file has " +
                         std::to_string(m_.accessors.size()));
      return std::nullopt;
    }
    const size_t ai = size_t(index);
    const tinygltf::Accessor& a = m_.accessors[ai];
    const Path at{{"accessors"}, {"", ai}};
    bool typeOk = a.type == want.type;
    bool componentOk = false;
    for (int c : want.componentTypes) componentOk |= a.componentType == c;
    if (componentOk && want.normalizedIntegers && a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      componentOk = a.normalized;
    if (!typeOk || !componentOk) {
      std::string expected;
      for (int c : want.componentTypes)
        expected += (expected.empty() ? "" : " or ") + std::string(componentName(c));
      r_.error(at, "the " + use + " is " + typeName(a.type) + " of " +
                       componentName(a.componentType) + (a.normalized ? " (normalized)" : "") +
                       ": expected " + typeName(want.type) + " of " + expected +
                       (want.normalizedIntegers ? " (integers normalized)" : ""));
      return std::nullopt;
    }
    if (a.sparse.isSparse) {
      r_.error(at, "sparse accessors are not supported (the " + use + ")");
      return std::nullopt;
    }
    Elements e;
    e.count = a.count;
    e.components = want.type == TINYGLTF_TYPE_SCALAR ? 1 : want.type;  // VECn is n
    e.componentType = a.componentType;
    e.normalized = a.normalized;
    if (a.bufferView < 0) {
      // All zeros, as the specification says; a count no buffer backs is kept reasonable.
      if (e.count > kMaxZeroElements) {
        r_.error(at, "has no buffer view and " + std::to_string(e.count) +
                         " elements: more than the " + std::to_string(kMaxZeroElements) +
                         " zeros it may stand for");
        return std::nullopt;
      }
      return e;
    }
    if (size_t(a.bufferView) >= m_.bufferViews.size()) {
      r_.error(at, "names buffer view " + std::to_string(a.bufferView) + ", but the file has " +
                       std::to_string(m_.bufferViews.size()));
      return std::nullopt;
    }
    const size_t vi = size_t(a.bufferView);
    const tinygltf::BufferView& v = m_.bufferViews[vi];
    const Path viewAt{{"bufferViews"}, {"", vi}};
    if (v.buffer < 0 || size_t(v.buffer) >= m_.buffers.size()) {
      r_.error(viewAt, "names buffer " + std::to_string(v.buffer) + ", but the file has " +
                           std::to_string(m_.buffers.size()));
      return std::nullopt;
    }
    const std::vector<unsigned char>& data = m_.buffers[size_t(v.buffer)].data;
    if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset) {
      r_.error(viewAt, "bytes " + std::to_string(v.byteOffset) + " to " +
                           std::to_string(v.byteOffset) + " + " + std::to_string(v.byteLength) +
                           " lie outside buffer " + std::to_string(v.buffer) + " (" +
                           std::to_string(data.size()) + " bytes)");
      return std::nullopt;
    }
    const size_t element = size_t(e.components) * componentSize(a.componentType);
    e.stride = v.byteStride ? v.byteStride : element;
    if (e.stride < element) {
      r_.error(viewAt, "byteStride " + std::to_string(v.byteStride) +
                           " is smaller than the elements of accessor " + std::to_string(ai) +
                           " (" + std::to_string(element) + " bytes)");
      return std::nullopt;
    }
    if (e.count > 0) {
      // The last element's end, without overflow: offset + (count - 1) * stride + element.
      const size_t room = v.byteLength;
      const bool fits = a.byteOffset <= room && element <= room - a.byteOffset &&
                        (e.count - 1) <= (room - a.byteOffset - element) / e.stride;
      if (!fits) {
        r_.error(at, "the " + use + " (" + std::to_string(e.count) + " elements of " +
                         std::to_string(element) + " bytes, stride " + std::to_string(e.stride) +
                         ", from byte " + std::to_string(a.byteOffset) +
                         ") reads past the end of buffer view " + std::to_string(vi) + " (" +
                         std::to_string(room) + " bytes)");
        return std::nullopt;
      }
    }
    e.base = data.data() + v.byteOffset + a.byteOffset;
    return e;
  }

  bool addMesh(size_t mi, const glm::dmat4& world, NfgMesh& mesh) {
    const tinygltf::Mesh& gm = m_.meshes[mi];
    for (size_t pi = 0; pi < gm.primitives.size(); ++pi)
      if (!addPrimitive(mi, pi, world, mesh)) return false;
    return true;
  }

  bool addPrimitive(size_t mi, size_t pi, const glm::dmat4& world, NfgMesh& mesh) {
    const tinygltf::Primitive& prim = m_.meshes[mi].primitives[pi];
    const Path at{{"meshes"}, {"", mi}, {"primitives"}, {"", pi}};
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP) {
      r_.warning(at, "draws points or lines (mode " + std::to_string(mode) +
                         "): skipped (only triangles make the mesh)");
      return true;
    }
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN) {
      r_.error(at, "mode " + std::to_string(mode) + " is not a glTF primitive mode (0 to 6)");
      return false;
    }
    auto attribute = [&](const char* name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -2 : it->second;
    };
    const int posIndex = attribute("POSITION");
    if (posIndex == -2) {
      r_.error(at, "has no POSITION attribute");
      return false;
    }
    const Path attrAt{{"meshes"}, {"", mi}, {"primitives"}, {"", pi}, {"attributes"}};
    const std::string where =
        "of meshes[" + std::to_string(mi) + "].primitives[" + std::to_string(pi) + "]";
    const Expected vec3{TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}};
    const std::optional<Elements> pos = elements(posIndex, attrAt, "POSITION " + where, vec3);
    if (!pos) return false;
    std::optional<Elements> norm, tangent, uv;
    const size_t count = pos->count;
    auto optional = [&](const char* name, const Expected& want, std::optional<Elements>& out) {
      const int index = attribute(name);
      if (index == -2) return true;
      out = elements(index, attrAt, std::string(name) + " " + where, want);
      if (!out) return false;
      if (out->count != count) {
        r_.error({{"accessors"}, {"", size_t(index)}},
                 "the " + std::string(name) + " " + where + " has " + std::to_string(out->count) +
                     " elements, but POSITION has " + std::to_string(count));
        return false;
      }
      return true;
    };
    if (!optional("NORMAL", vec3, norm) ||
        !optional("TANGENT", {TINYGLTF_TYPE_VEC4, {TINYGLTF_COMPONENT_TYPE_FLOAT}}, tangent) ||
        !optional("TEXCOORD_0",
                  {TINYGLTF_TYPE_VEC2,
                   {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                    TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                   true},
                  uv))
      return false;

    // Corner list: the indices, or 0..count-1.
    std::vector<uint32_t> corners;
    if (prim.indices >= 0) {
      const std::optional<Elements> idx =
          elements(prim.indices, at, "indices " + where,
                   {TINYGLTF_TYPE_SCALAR,
                    {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}});
      if (!idx) return false;
      corners.reserve(idx->count);
      for (size_t i = 0; i < idx->count; ++i) {
        const uint32_t k = idx->index(i);
        if (k >= count) {
          r_.error({{"accessors"}, {"", size_t(prim.indices)}},
                   "index " + std::to_string(k) + " (element " + std::to_string(i) +
                       " of the indices " + where + ") is out of range: POSITION has " +
                       std::to_string(count) + " vertices");
          return false;
        }
        corners.push_back(k);
      }
    } else {
      if (count > std::numeric_limits<uint32_t>::max()) {
        r_.error(at, "more vertices than 32-bit indices can name");
        return false;
      }
      corners.resize(count);
      for (size_t i = 0; i < count; ++i) corners[i] = static_cast<uint32_t>(i);
    }
    if (mode == TINYGLTF_MODE_TRIANGLES && corners.size() % 3 != 0) {
      r_.error(at, std::to_string(corners.size()) +
                       " corners do not make whole triangles (mode 4 needs a multiple of 3)");
      return false;
    }

    const size_t first = mesh.vertices.size();
    if (count > std::numeric_limits<uint32_t>::max() - first) {
      r_.error(at, "more vertices than 32-bit indices can name");
      return false;
    }
    const glm::dmat3 linear(world);
    const double det = glm::determinant(linear);
    if (!(std::abs(det) > 0.0)) {
      r_.warning(at, "is placed by a singular transform (a zero scale?): skipped");
      return true;
    }
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const bool mirrored = det < 0.0;  // turns the winding and the tangent frame's handedness
    mesh.vertices.reserve(first + count);
    for (size_t i = 0; i < count; ++i) {
      NfgVertex v;
      const glm::dvec3 p(pos->at(i, 0), pos->at(i, 1), pos->at(i, 2));
      v.pos = glm::vec3(world * glm::dvec4(p, 1.0));
      bool hasNormal = false, hasTangent = false;
      if (norm) {
        const glm::dvec3 n =
            normalMatrix * glm::dvec3(norm->at(i, 0), norm->at(i, 1), norm->at(i, 2));
        if (glm::dot(n, n) > 0.0 && std::isfinite(glm::dot(n, n))) {
          v.norm = glm::vec3(glm::normalize(n));
          hasNormal = true;
        }
      }
      if (uv) v.uv = {uv->at(i, 0), 1.0f - uv->at(i, 1)};  // glTF's v runs down the image
      if (tangent && hasNormal) {
        const glm::dvec3 t =
            linear * glm::dvec3(tangent->at(i, 0), tangent->at(i, 1), tangent->at(i, 2));
        const double w = tangent->at(i, 3) < 0.0f ? -1.0 : 1.0;
        if (glm::dot(t, t) > 0.0 && std::isfinite(glm::dot(t, t))) {
          v.tgt = glm::vec3(glm::normalize(t));
          // glTF's bitangent = cross(normal, tangent) * w points up the image: NFG's +v.
          v.binorm = glm::cross(v.norm, v.tgt) * float(mirrored ? -w : w);
          hasTangent = true;
        }
      }
      mesh.vertices.push_back(v);
      missingNormal_.push_back(!hasNormal);
      missingTangent_.push_back(!hasTangent);
    }
    const auto base = static_cast<uint32_t>(first);
    auto triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
      if (mirrored) std::swap(b, c);
      mesh.indices.insert(mesh.indices.end(), {base + a, base + b, base + c});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (size_t i = 0; i + 2 < corners.size(); i += 3)
        triangle(corners[i], corners[i + 1], corners[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < corners.size(); ++i) {
        if (i % 2 == 0)
          triangle(corners[i], corners[i + 1], corners[i + 2]);
        else
          triangle(corners[i], corners[i + 2], corners[i + 1]);
      }
    } else {
      for (size_t i = 1; i + 1 < corners.size(); ++i)
        triangle(corners[i], corners[i + 1], corners[0]);
    }
    return true;
  }

  bool finish(NfgMesh& mesh) {
    computeNormals(mesh, missingNormal_);
    computeTangents(mesh, missingTangent_);
    if (mesh.indices.empty()) r_.source().warning("no triangles: the mesh draws nothing");
    return true;
  }

  const tinygltf::Model& m_;
  Reporter& r_;
  std::vector<bool> missingNormal_, missingTangent_;
};

}  // namespace

NfgMesh parseGltf(std::span<const uint8_t> bytes, std::string_view file, Diagnostics& out,
                  const GltfOptions& options) {
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string_view json(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (binary && bytes.size() >= 28) {
    // The JSON chunk, for finding the uri of a missing buffer: its length, then "JSON".
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    json = std::memcmp(bytes.data() + 16, "JSON", 4) == 0 && length <= bytes.size() - 20
               ? json.substr(20, length)
               : std::string_view();
  }
  Reporter report(out, file, json, binary);
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    report.source().error("too large for tinygltf (over 4 GiB)");
    return {};
  }
  if (const size_t deep = tooDeep(json); deep != std::string_view::npos) {
    const std::string m =
        "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels: not a glTF file";
    if (binary)
      report.source().error(m);
    else
      report.errorAtOffset(deep, 1, m);
    return {};
  }
  ExternalFiles files;
  files.options = &options;
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&ignoreImage, nullptr);
  loader.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &writeWholeFile, &files});
  tinygltf::Model model;
  std::string err, warn;
  const size_t errorsBefore = out.errorCount();
  bool ok = false;
  try {
    const auto length = static_cast<unsigned int>(bytes.size());
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, "")
                : loader.LoadASCIIFromString(
                      &model, &err, &warn, reinterpret_cast<const char*>(bytes.data()), length, "");
  } catch (const std::exception& e) {
    err += std::string(e.what()) + "\n";
    ok = false;
  }
  reportLibraryMessages(err, warn, files, report);
  if (!ok && out.errorCount() == errorsBefore)
    report.source().error("tinygltf could not read the file");
  if (out.errorCount() != errorsBefore) return {};

  NfgMesh mesh;
  Flattener flattener(model, report);
  try {
    if (!flattener.run(mesh) || out.errorCount() != errorsBefore) return {};
  } catch (const std::exception& e) {
    report.source().error(std::string("cannot build the mesh: ") + e.what());
    return {};
  }
  return mesh;
}

}  // namespace phong
