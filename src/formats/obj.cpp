// OBJ meshes: a checking pass of our own over the lines tinyobjloader reads without complaint
// (bad or missing numbers, face indices out of range, truncated faces), then tinyobjloader for
// the load itself (polygons, groups, negative indices, triangulation), then one NfgMesh.
#include "formats/obj.h"

#include <tiny_obj_loader.h>

#include <cmath>
#include <cstring>
#include <exception>
#include <istream>
#include <limits>
#include <streambuf>
#include <unordered_map>
#include <vector>

#include "formats/mesh_fill.h"
#include "formats/text.h"

namespace phong {
namespace {

struct Word {
  std::string_view text;
  int col = 0;  // 1-based
};

// One line of the text as tinyobjloader sees it: split at '\n', a '\r' before it dropped,
// blank-separated words, '#' starting a comment line.
struct ObjLine {
  int number = 0;
  std::vector<Word> words;
};

bool isBlank(char c) { return c == ' ' || c == '\t'; }

void splitWords(std::string_view raw, std::vector<Word>& words) {
  words.clear();
  size_t i = 0;
  while (i < raw.size()) {
    while (i < raw.size() && isBlank(raw[i])) ++i;
    if (i == raw.size()) break;
    const size_t start = i;
    while (i < raw.size() && !isBlank(raw[i])) ++i;
    words.push_back({raw.substr(start, i - start), static_cast<int>(start) + 1});
  }
}

// Calls onLine for every line that holds something; stops (false) at a byte tinyobjloader would
// read differently from us: a NUL, or a carriage return that does not end a line.
template <class OnLine>
bool forEachLine(std::string_view text, SourceReporter& report, OnLine onLine) {
  ObjLine line;
  size_t pos = 0;
  while (pos < text.size()) {
    ++line.number;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view raw = text.substr(pos, end - pos);
    pos = end + 1;
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    for (size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] == '\0' || raw[i] == '\r') {
        report.error(line.number, static_cast<int>(i) + 1, 1,
                     raw[i] == '\0' ? "a NUL byte: this is not an OBJ text file"
                                    : "a carriage return inside a line: expected LF or CRLF "
                                      "line endings");
        return false;
      }
    }
    splitWords(raw, line.words);
    if (line.words.empty() || line.words[0].text[0] == '#') continue;
    if (!onLine(line)) return false;
  }
  return true;
}

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

// Element kinds a face corner refers to.
enum Kind { kPosition, kUv, kNormal, kKinds };
constexpr const char* kKindNames[kKinds] = {"vertex (v)", "texture coordinate (vt)", "normal (vn)"};

// The checking pass: everything tinyobjloader would read as 0, skip or leave out of range.
class Checker {
 public:
  Checker(std::string_view text, SourceReporter& report) : text_(text), report_(report) {}

  bool run() {
    // First the totals: a positive index may name an element defined further down.
    const bool bytesOk = forEachLine(text_, report_, [&](const ObjLine& l) {
      const std::string_view k = l.words[0].text;
      if (k == "v") ++total_[kPosition];
      if (k == "vt") ++total_[kUv];
      if (k == "vn") ++total_[kNormal];
      return true;
    });
    if (!bytesOk) return false;
    int lines = 0;
    forEachLine(text_, report_, [&](const ObjLine& l) {
      check(l);
      keep(l, lines);
      return !report_.tooManyErrors();
    });
    return report_.sink().errorCount() == errorsBefore_;
  }

  // The material libraries named, with where.
  struct Library {
    std::string name;
    int line = 0, col = 0;
  };
  const std::vector<Library>& libraries() const { return libraries_; }

  // What tinyobjloader is given: the checked v, vt, vn and f lines, words one blank apart, on
  // their own line numbers; every other line empty. Its readers of the lines we do not use
  // (skin weights, tags, smoothing groups, materials) never see unchecked input.
  const std::string& checkedText() const { return checked_; }

 private:
  void keep(const ObjLine& l, int& lines) {
    checked_.append(static_cast<size_t>(l.number - 1 - lines), '\n');
    lines = l.number;
    const std::string_view k = l.words[0].text;
    if (k == "v" || k == "vt" || k == "vn" || k == "f")
      for (size_t i = 0; i < l.words.size(); ++i) {
        if (i) checked_ += ' ';
        checked_ += l.words[i].text;
      }
    checked_ += '\n';
  }

  void check(const ObjLine& l) {
    const std::string_view k = l.words[0].text;
    if (k == "v") {
      if (numbers(l, "v", 3, 6, "3 numbers (x, y, z), optionally with w or r, g, b") &&
          l.words.size() == 6)
        report_.error(l.number, l.words[5].col, 1,
                      "v: found 5 numbers: expected 3 (x, y, z), 4 (with w) or 6 (with r, g, b)");
      ++seen_[kPosition];
    } else if (k == "vt") {
      numbers(l, "vt", 1, 3, "1 to 3 numbers (u, v, w)");
      ++seen_[kUv];
    } else if (k == "vn") {
      numbers(l, "vn", 3, 3, "3 numbers (x, y, z)");
      ++seen_[kNormal];
    } else if (k == "f") {
      face(l);
    } else if ((k == "l" || k == "p") && !warnedLines_) {
      warnedLines_ = true;
      report_.warning(l.number, l.words[0].col, 1,
                      "line and point elements ('l', 'p') are not drawn: skipped (only faces "
                      "make the mesh)");
    } else if (k == "mtllib") {
      for (size_t i = 1; i < l.words.size(); ++i)
        libraries_.push_back({std::string(l.words[i].text), l.number, l.words[i].col});
    }
  }

  bool numbers(const ObjLine& l, const char* what, size_t least, size_t most,
               const char* expected) {
    const size_t found = l.words.size() - 1;
    for (size_t i = 1; i < l.words.size() && i <= most; ++i) {
      double d = 0.0;
      const Word& w = l.words[i];
      const NumberStatus s = parseDouble(w.text, d);
      if (s == NumberStatus::Ok && std::abs(d) > double(std::numeric_limits<float>::max())) {
        report_.error(l.number, w.col, static_cast<int>(w.text.size()),
                      std::string(what) + ": " + quote(w.text) + " is too large for a float");
        return false;
      }
      if (s != NumberStatus::Ok) {
        report_.error(l.number, w.col, static_cast<int>(w.text.size()),
                      std::string(what) + ": expected a number, found " + quote(w.text) +
                          (s == NumberStatus::NotFinite ? " (out of range)" : ""));
        return false;
      }
    }
    if (found < least || found > most) {
      const int col = found < least ? lineEnd(l) : l.words[most + 1].col;
      report_.error(l.number, col, 1,
                    std::string("expected ") + expected + " after " + what + ", found " +
                        std::to_string(found));
      return false;
    }
    return true;
  }

  static int lineEnd(const ObjLine& l) {
    const Word& last = l.words.back();
    return last.col + static_cast<int>(last.text.size());
  }

  void face(const ObjLine& l) {
    if (l.words.size() < 4) {
      report_.error(l.number, lineEnd(l), 1,
                    "a face needs at least 3 corners, found " + std::to_string(l.words.size() - 1));
      return;
    }
    for (size_t i = 1; i < l.words.size(); ++i)
      if (!corner(l, l.words[i])) return;
  }

  // "v", "v/vt", "v//vn" or "v/vt/vn": 1-based indices, negative ones counted back from here.
  bool corner(const ObjLine& l, const Word& w) {
    std::string_view parts[3];
    size_t n = 0;
    for (size_t from = 0;;) {
      const size_t slash = w.text.find('/', from);
      if (n == 3) {
        report_.error(l.number, w.col, static_cast<int>(w.text.size()),
                      "face corner " + quote(w.text) +
                          ": expected v, v/vt, v//vn or v/vt/vn (at most two '/')");
        return false;
      }
      parts[n++] = w.text.substr(
          from, slash == std::string_view::npos ? std::string_view::npos : slash - from);
      if (slash == std::string_view::npos) break;
      from = slash + 1;
    }
    if (parts[0].empty() || (n == 2 && parts[1].empty()) || (n == 3 && parts[2].empty())) {
      report_.error(l.number, w.col, static_cast<int>(w.text.size()),
                    "face corner " + quote(w.text) + ": expected v, v/vt, v//vn or v/vt/vn");
      return false;
    }
    int col = w.col;
    for (size_t k = 0; k < n; ++k) {
      if (!parts[k].empty() && !index(l.number, col, parts[k], static_cast<Kind>(k), w.text))
        return false;
      col += static_cast<int>(parts[k].size()) + 1;
    }
    return true;
  }

  bool index(int line, int col, std::string_view s, Kind kind, std::string_view corner) {
    const int len = static_cast<int>(s.size());
    long long i = 0;
    if (!parseInteger(s, i)) {
      report_.error(line, col, len,
                    "face corner " + quote(corner) + ": expected a whole number for the " +
                        kKindNames[kind] + " index, found " + quote(s));
      return false;
    }
    if (i == 0) {
      report_.error(line, col, len,
                    "face corner " + quote(corner) + ": " + kKindNames[kind] +
                        " index 0: OBJ indices start at 1 (or count back from -1)");
      return false;
    }
    // A positive index may name an element defined later; a negative one counts back from here.
    const long long available = i > 0 ? total_[kind] : seen_[kind];
    const bool inRange = i > 0 ? i <= available : -i <= available;
    if (!inRange) {
      report_.error(line, col, len,
                    "face corner " + quote(corner) + ": " + kKindNames[kind] + " index " +
                        std::string(s) +
                        " is out of range: " + (i > 0 ? "the file has " : "defined so far: ") +
                        std::to_string(available) + " of them");
      return false;
    }
    return true;
  }

  std::string_view text_;
  SourceReporter& report_;
  size_t errorsBefore_ = report_.sink().errorCount();
  long long total_[kKinds] = {0, 0, 0};
  long long seen_[kKinds] = {0, 0, 0};
  bool warnedLines_ = false;
  std::vector<Library> libraries_;
  std::string checked_;
};

// An istream over the text, without copying it.
class ViewBuffer : public std::streambuf {
 public:
  explicit ViewBuffer(std::string_view s) {
    char* p = const_cast<char*>(s.data());
    setg(p, p, p + s.size());
  }
};

// tinyobjloader's messages, one a line; "(line 12.)" or "line: 12" gives the place.
void reportLibraryMessages(const std::string& messages, bool errors, SourceReporter& report) {
  size_t from = 0;
  while (from < messages.size()) {
    size_t end = messages.find('\n', from);
    if (end == std::string::npos) end = messages.size();
    std::string m = messages.substr(from, end - from);
    from = end + 1;
    while (!m.empty() && (m.back() == '.' || m.back() == ' ')) m.pop_back();
    if (m.empty() || m == "." || m.rfind("material [", 0) == 0) continue;  // materials unused
    int line = 0;
    const size_t at = m.find("line");
    if (at != std::string::npos) {
      size_t d = at + 4;
      while (d < m.size() && (m[d] == ' ' || m[d] == ':')) ++d;
      while (d < m.size() && m[d] >= '0' && m[d] <= '9' && line < 100000000)
        line = line * 10 + (m[d++] - '0');
    }
    m = "tinyobjloader: " + m;
    if (errors)
      report.error(line, 0, 0, m);
    else
      report.warning(line, 0, 0, m);
  }
}

struct CornerKey {
  int v, vt, vn;
  bool operator==(const CornerKey&) const = default;
};
struct CornerHash {
  size_t operator()(const CornerKey& k) const {
    const uint64_t h = (uint64_t(uint32_t(k.v)) * 0x9E3779B97F4A7C15ull) ^
                       (uint64_t(uint32_t(k.vt)) * 0xC2B2AE3D27D4EB4Full) ^
                       (uint64_t(uint32_t(k.vn)) * 0x165667B19E3779F9ull);
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

class MeshBuilder {
 public:
  MeshBuilder(const tinyobj::attrib_t& a, SourceReporter& report) : a_(a), report_(report) {}

  bool build(const std::vector<tinyobj::shape_t>& shapes, NfgMesh& mesh) {
    for (const tinyobj::shape_t& s : shapes)
      for (const tinyobj::index_t& c : s.mesh.indices)
        if (!inRange(c)) {
          report_.error("tinyobjloader returned a face index out of range");
          return false;
        }
    const bool aligned = isAligned(shapes);
    if (aligned) {
      // Written with one index for all three (as NFG-to-OBJ writers do): keep NFG's order.
      const size_t n = a_.vertices.size() / 3;
      mesh.vertices.resize(n);
      missingNormal_.resize(n);
      for (size_t i = 0; i < n; ++i) {
        // A vertex no face uses may lie past the last vt or vn.
        const bool uv = usesUvs_ && i < a_.texcoords.size() / 2;
        const bool normal = usesNormals_ && i < a_.normals.size() / 3;
        mesh.vertices[i] = vertexOf({int(i), uv ? int(i) : -1, normal ? int(i) : -1});
        missingNormal_[i] = !normal;
      }
    }
    std::unordered_map<CornerKey, uint32_t, CornerHash> ids;
    auto idOf = [&](const tinyobj::index_t& c) -> uint32_t {
      if (aligned) return static_cast<uint32_t>(c.vertex_index);
      const CornerKey k{c.vertex_index, c.texcoord_index, c.normal_index};
      auto [it, added] = ids.try_emplace(k, static_cast<uint32_t>(mesh.vertices.size()));
      if (added) {
        mesh.vertices.push_back(vertexOf(k));
        missingNormal_.push_back(k.vn < 0);
      }
      return it->second;
    };
    for (const tinyobj::shape_t& s : shapes) {
      size_t first = 0;
      for (unsigned int corners : s.mesh.num_face_vertices) {
        if (first + corners > s.mesh.indices.size()) {
          report_.error("tinyobjloader returned a face past the end of its indices");
          return false;
        }
        // Triangulated already; a polygon left whole is fanned.
        for (unsigned int k = 1; k + 1 < corners; ++k) {
          mesh.indices.push_back(idOf(s.mesh.indices[first]));
          mesh.indices.push_back(idOf(s.mesh.indices[first + k]));
          mesh.indices.push_back(idOf(s.mesh.indices[first + k + 1]));
        }
        first += corners;
      }
    }
    if (mesh.vertices.size() > std::numeric_limits<uint32_t>::max()) {
      report_.error("more vertices than 32-bit indices can name");
      return false;
    }
    computeNormals(mesh, missingNormal_);
    computeTangents(mesh, std::vector<bool>(mesh.vertices.size(), true));
    return true;
  }

 private:
  bool inRange(const tinyobj::index_t& c) const {
    return c.vertex_index >= 0 && size_t(c.vertex_index) < a_.vertices.size() / 3 &&
           (c.texcoord_index < 0 || size_t(c.texcoord_index) < a_.texcoords.size() / 2) &&
           (c.normal_index < 0 || size_t(c.normal_index) < a_.normals.size() / 3);
  }

  // Every corner names one element index for all it has, each of uv and normal is given on
  // every corner or on none.
  bool isAligned(const std::vector<tinyobj::shape_t>& shapes) {
    bool anyUv = false, allUv = true, anyNormal = false, allNormal = true;
    for (const tinyobj::shape_t& s : shapes)
      for (const tinyobj::index_t& c : s.mesh.indices) {
        if (c.texcoord_index >= 0 && c.texcoord_index != c.vertex_index) return false;
        if (c.normal_index >= 0 && c.normal_index != c.vertex_index) return false;
        anyUv |= c.texcoord_index >= 0;
        allUv &= c.texcoord_index >= 0;
        anyNormal |= c.normal_index >= 0;
        allNormal &= c.normal_index >= 0;
      }
    if ((anyUv && !allUv) || (anyNormal && !allNormal)) return false;
    usesUvs_ = anyUv;
    usesNormals_ = anyNormal;
    return true;
  }

  NfgVertex vertexOf(const CornerKey& k) const {
    NfgVertex v;
    const size_t p = size_t(k.v) * 3;
    v.pos = {a_.vertices[p], a_.vertices[p + 1], a_.vertices[p + 2]};
    if (k.vt >= 0) v.uv = {a_.texcoords[size_t(k.vt) * 2], a_.texcoords[size_t(k.vt) * 2 + 1]};
    if (k.vn >= 0) {
      const size_t n = size_t(k.vn) * 3;
      v.norm = {a_.normals[n], a_.normals[n + 1], a_.normals[n + 2]};
    }
    return v;
  }

  const tinyobj::attrib_t& a_;
  SourceReporter& report_;
  bool usesUvs_ = false, usesNormals_ = false;
  std::vector<bool> missingNormal_;
};

}  // namespace

NfgMesh parseObj(std::string_view text, std::string_view file, Diagnostics& out,
                 const ObjOptions& options) {
  SourceReporter report(out, std::string(file), text);
  const size_t errorsBefore = out.errorCount();
  Checker checker(text, report);
  if (!checker.run()) return {};
  if (options.materialExists)
    for (const Checker::Library& lib : checker.libraries())
      if (!options.materialExists(lib.name))
        report.warning(lib.line, lib.col, static_cast<int>(lib.name.size()),
                       "material library " + quote(lib.name) +
                           " not found: ignored (materials are not used; textures come from "
                           "SM.txt)");

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  ViewBuffer buffer(checker.checkedText());
  std::istream in(&buffer);
  bool ok = false;
  try {
    ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, /*readMatFn=*/nullptr,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false);
  } catch (const std::exception& e) {
    report.error(std::string("tinyobjloader failed: ") + e.what());
    return {};
  }
  reportLibraryMessages(warn, false, report);
  reportLibraryMessages(err, true, report);
  if (!ok && out.errorCount() == errorsBefore)
    report.error("tinyobjloader could not read the file");
  if (out.errorCount() != errorsBefore) return {};

  NfgMesh mesh;
  MeshBuilder builder(attrib, report);
  if (!builder.build(shapes, mesh)) return {};
  if (mesh.indices.empty()) report.warning("no faces: the mesh draws nothing");
  return mesh;
}

}  // namespace phong
