#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <span>
#include <utility>

#include "formats/model_file.h"
#include "formats/text.h"
#include "scene/cube.h"
#include "scene/effects_load.h"
#include "scene/neighbours.h"
#include "scene/paths.h"
#include "scene/resource_files.h"
#include "scene/scene.h"
#include "scene/terrain.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxMeshFile = size_t(1) << 30;
constexpr size_t kMaxImageFile = size_t(256) << 20;

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

template <class T>
int findIndex(const std::vector<T>& list, int id, Purpose purpose) {
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].head.id == id && list[i].head.purpose == purpose) return static_cast<int>(i);
  return -1;
}

template <class T>
bool hasPurpose(const std::vector<T>& list, Purpose purpose) {
  for (const T& t : list)
    if (t.head.purpose == purpose) return true;
  return false;
}

template <class T>
std::vector<int> idsOf(const std::vector<T>& list, Purpose purpose) {
  std::vector<int> ids;
  for (const T& t : list)
    if (t.head.purpose == purpose) ids.push_back(t.head.id);
  return ids;
}

// The names a folder of faces may give them, +X, -X, +Y, -Y, +Z, -Z, each with ".tga" after
// it (and a prefix before it). Front is +Z and back -Z, as the course programs uploaded them.
constexpr const char* kFaceFileNames[4][6] = {{"0", "1", "2", "3", "4", "5"},
                                              {"right", "left", "top", "bottom", "front", "back"},
                                              {"posx", "negx", "posy", "negy", "posz", "negz"},
                                              {"px", "nx", "py", "ny", "pz", "nz"}};

struct FaceFiles {
  fs::path folder;
  size_t scheme = 0;  // the row of kFaceFileNames
  int found = 0;
  std::array<fs::path, 6> files;  // empty where missing
};

// The naming scheme of kFaceFileNames with the most faces in `folder` (all six, at best), each
// name matched in any letter case; the exact spelling wins where both exist.
FaceFiles findFaceFiles(const fs::path& folder, const std::string& prefix) {
  std::vector<std::string> names;
  std::error_code ec;
  constexpr size_t kMaxEntries = 100000;  // a huge folder is not listed to its end
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end && names.size() < kMaxEntries;
       it.increment(ec))
    if (it->is_regular_file(ec)) names.push_back(it->path().filename().string());
  FaceFiles best{folder, 0, 0, {}};
  for (size_t s = 0; s < std::size(kFaceFileNames); ++s) {
    FaceFiles f{folder, s, 0, {}};
    for (size_t i = 0; i < 6; ++i) {
      const std::string want = prefix + kFaceFileNames[s][i] + ".tga";
      const std::string* match = nullptr;
      for (const std::string& n : names)
        if (n == want || (!match && iequals(n, want))) match = &n;
      if (match) {
        f.files[i] = folder / *match;
        ++f.found;
      }
    }
    if (f.found == 6) return f;
    if (f.found > best.found) best = f;
  }
  return best;
}

class Loader {
 public:
  Loader(const LoadOptions& options, Diagnostics& out) : opt_(options), out_(out) {}

  std::optional<Scene> run() {
    scene_.smPath = opt_.sm;
    scene_.rmPath = opt_.rm.empty() ? opt_.sm.parent_path() / "RM.txt" : opt_.rm;
    std::optional<std::string> smText = readText(scene_.smPath, "scene file (SM.txt)");
    std::optional<std::string> rmText = readText(scene_.rmPath, "resource file (RM.txt)");
    if (!smText || !rmText) return std::nullopt;
    const std::string rmName = scene_.rmPath.string(), smName = scene_.smPath.string();
    if (!opt_.edits.empty()) {
      smText = editSm(*smText, smName, opt_.edits, out_);
      if (!smText) return std::nullopt;
    }
    rmText_ = std::move(*rmText);
    smText_ = std::move(*smText);
    SourceReporter rmReport(out_, rmName, rmText_);
    SourceReporter smReport(out_, smName, smText_);

    const size_t before = out_.errorCount();
    RmFile rm = parseRm(rmText_, rmName, out_);
    const bool rmOk = out_.errorCount() == before;
    SmFile sm = parseSm(smText_, smName, out_);

    fs::path rmDir = scene_.rmPath.parent_path();
    if (rmDir.empty()) rmDir = ".";
    roots_ = opt_.bases;
    roots_.push_back(rmDir);
    roots_.push_back(rmDir / "..");
    shaderRoots_ = roots_;
    if (!opt_.engineShaders.empty()) shaderRoots_.push_back(opt_.engineShaders);

    loadResources(rm, rmReport);
    if (rmOk) resolveObjects(sm, rm, smReport);
    if (rmOk) applyHeightMaps(scene_, smReport);  // scene/terrain.h
    resolveLights(sm);
    if (!out_.hasErrors()) warnUnusedLights(sm, smReport);
    resolveCamera(sm, smReport);
    if (sm.fog) scene_.fog = Fog{glm::vec3(sm.fog->color), sm.fog->start, sm.fog->range};
    if (!out_.hasErrors()) loadEffects(scene_, opt_, out_);

    if (out_.hasErrors()) return std::nullopt;
    return std::move(scene_);
  }

 private:
  std::optional<std::string> readText(const fs::path& p, const char* what) {
    std::string why;
    std::optional<std::string> text = readFile(p, kMaxTextFile, why);
    if (!text) {
      Diagnostic d;
      d.file = p.string();
      d.message = std::string("cannot read the ") + what + ": " + why;
      out_.add(std::move(d));
    }
    return text;
  }

  std::optional<fs::path> find(const PathRef& ref, const char* what, SourceReporter& report,
                               bool folderOk = false) {
    return findFile(ref, what, roots_, report, folderOk);
  }
  std::optional<std::string> read(const fs::path& p, const PathRef& ref, size_t limit,
                                  SourceReporter& report) {
    return readResource(p, ref, limit, report);
  }

  std::optional<Image> loadImage(const PathRef& ref, const char* what, SourceReporter& report,
                                 const fs::path* known = nullptr) {
    std::optional<fs::path> p = known ? std::optional<fs::path>(*known) : find(ref, what, report);
    if (!p) return std::nullopt;
    std::optional<std::string> bytes = read(*p, ref, kMaxImageFile, report);
    if (!bytes) return std::nullopt;
    Image img = parseTga(bytesOf(*bytes), p->string(), out_);
    if (img.empty()) {
      report.note(ref.place.line, ref.place.col, ref.place.length, std::string("the ") + what +
                                                                       " named here");
      return std::nullopt;
    }
    return img;
  }

  std::optional<HeightMap> loadRaw(const PathRef& ref, SourceReporter& report) {
    std::optional<fs::path> p = find(ref, "height map", report);
    if (!p) return std::nullopt;
    std::optional<std::string> bytes = read(*p, ref, kMaxImageFile, report);
    if (!bytes) return std::nullopt;
    const size_t n = bytes->size();
    const size_t side = static_cast<size_t>(std::llround(std::sqrt(double(n))));
    if (n < 4 || side * side != n) {
      report.error(ref.place.line, ref.place.col, ref.place.length,
                   "height map " + quoted(p->string()) + " has " + std::to_string(n) +
                       " bytes: expected a square of 8-bit heights (n x n bytes, n >= 2)");
      return std::nullopt;
    }
    // A RAW's first row is the picture's top (as image editors export it): flip it to the
    // bottom-up rows of a loaded TGA, so that row 0 is v = 0 for both (scene/terrain.h).
    HeightMap h{p->string(), static_cast<int>(side), {}};
    h.heights.reserve(n);
    for (size_t row = side; row-- > 0;)
      h.heights.insert(h.heights.end(), bytes->begin() + std::ptrdiff_t(row * side),
                       bytes->begin() + std::ptrdiff_t((row + 1) * side));
    return h;
  }

  std::optional<HeightMap> heightMapFromImage(const PathRef& ref, SourceReporter& report) {
    std::optional<fs::path> p = find(ref, "height map", report);
    if (!p) return std::nullopt;
    std::string ext = upper(p->extension().string());
    if (ext != ".TGA") {
      PathRef raw = ref;
      return loadRaw(raw, report);
    }
    std::optional<Image> img = loadImage(ref, "height map", report, &*p);
    if (!img) return std::nullopt;
    if (img->width != img->height) {
      report.error(ref.place.line, ref.place.col, ref.place.length,
                   "height map image " + quoted(p->string()) + " is " + std::to_string(img->width) +
                       "x" + std::to_string(img->height) + ": expected a square image");
      return std::nullopt;
    }
    HeightMap h{p->string(), img->width, {}};
    h.heights.reserve(static_cast<size_t>(img->width) * static_cast<size_t>(img->height));
    for (size_t i = 0; i < img->pixels.size(); i += static_cast<size_t>(img->channels))
      h.heights.push_back(img->pixels[i]);
    return h;
  }

  // A model whose FILE is a .raw height map: the terrain grid built from it (scene/terrain.h).
  bool loadHeightMapModel(const ModelDesc& m, Model& model, SourceReporter& report) {
    std::optional<HeightMap> h = loadRaw(m.file, report);
    if (!h) return false;
    constexpr int kMaxSide = 1025;  // 1M vertices, twice over while displaced
    const Place& at = m.file.place;
    if (h->size > kMaxSide) {
      report.error(at.line, at.col, at.length,
                   "height map " + quoted(std::as_const(h->path)) + " is " +
                       std::to_string(h->size) + " x " + std::to_string(h->size) +
                       ": too large for a terrain grid (at most " + std::to_string(kMaxSide) +
                       " x " + std::to_string(kMaxSide) + ")");
      return false;
    }
    const float scale = m.heightScale ? m.heightScale->value : defaultHeightMapScale(*h);
    const float offset = m.heightOffset ? m.heightOffset->value : 0.0f;
    model.path = h->path;
    model.mesh = terrainFromHeights(*h, scale, offset);
    char what[160];
    std::snprintf(what, sizeof what, "height = byte * %g%s %c %g", double(scale),
                  m.heightScale ? "" : " (no SCALE line: a tenth of the width over 0..255)",
                  offset < 0 ? '-' : '+', double(std::fabs(offset)));
    const std::string n = std::to_string(h->size);
    report.warning(at.line, at.col, at.length,
                   "model " + std::to_string(m.head.id) +
                       " is a height map, not a mesh: built as a " + n + " x " + n +
                       " terrain grid, one unit between samples, centred on the "
                       "origin in XZ, " +
                       what + " (docs/TERRAIN.md)");
    if (m.heightMap) model.heightMap = heightMapFromImage(*m.heightMap, report);
    return true;
  }

  // No shader asks for a depth test although every one lists its states (STATES 0, or states
  // without DEPTH_TEST): the course programs turned it on once at start. Depth test on.
  void depthTestOnceAtStart(const RmFile& rm, SourceReporter& report) {
    if (rm.shaders.empty() || scene_.shaders.empty()) return;
    for (const ShaderDesc& s : rm.shaders)
      if (!s.statesListed || s.states.depthTest || s.depthTestLine) return;
    for (Shader& s : scene_.shaders) s.states.depthTest = true;
    const ShaderDesc& first = rm.shaders.front();
    const Place at = first.statesPlace.line > 0 ? first.statesPlace : first.head.place;
    report.warning(at.line, at.col, at.length,
                   "no shader turns on DEPTH_TEST (every one lists its states without it): depth "
                   "testing on for every shader, as the course programs turned it on once at "
                   "start (list STATE DEPTH_TEST, or GL_DEPTH_TEST 0 to keep it off)");
  }

  void loadResources(const RmFile& rm, SourceReporter& report) {
    for (const ModelDesc& m : rm.models) {
      Model model{m.head, {}, {}, {}};
      if (upper(fs::path(m.file.path).extension().string()) == ".RAW") {
        if (loadHeightMapModel(m, model, report)) scene_.models.push_back(std::move(model));
        continue;
      }
      for (const std::optional<NumberRef>* given : {&m.heightScale, &m.heightOffset})
        if (*given) {
          const Place& at = (*given)->place;
          report.error(at.line, at.col, at.length,
                       std::string(given == &m.heightScale ? "SCALE" : "OFFSET") +
                           " sets the heights of a height map model (a FILE ending in .raw); "
                           "model " +
                           std::to_string(m.head.id) + "'s FILE " + quoted(m.file.path) +
                           " is a mesh: expected no such line");
        }
      std::optional<fs::path> p = find(m.file, "model", report);
      if (!p) continue;
      std::optional<std::string> text = read(*p, m.file, kMaxMeshFile, report);
      if (!text) continue;
      model.path = p->string();
      const size_t before = out_.errorCount();
      model.mesh = parseModel(modelFormatOf(model.path), *text, model.path, out_,
                              filesBeside(p->parent_path(), kMaxMeshFile, &model.besideFiles));
      if (out_.errorCount() != before) {
        report.note(m.file.place.line, m.file.place.col, m.file.place.length,
                    "model " + std::to_string(m.head.id) + " is read from here");
        continue;
      }
      if (m.heightMap) model.heightMap = heightMapFromImage(*m.heightMap, report);
      scene_.models.push_back(std::move(model));
    }
    for (const TextureDesc& t : rm.textures) {
      std::optional<fs::path> p = find(t.file, "texture", report);
      if (!p) continue;
      std::optional<Image> img = loadImage(t.file, "texture", report, &*p);
      if (img) scene_.textures.push_back({t.head, p->string(), std::move(*img), t.sampler});
    }
    for (const CubeTextureDesc& c : rm.cubeTextures) loadCube(c, report);
    for (const ShaderDesc& s : rm.shaders)
      if (std::optional<Shader> shader =
              readShader({s.head, s.vs, s.fs, s.bindings, s.states}, shaderRoots_,
                         opt_.engineShaders, report, rmText_, out_))
        scene_.shaders.push_back(std::move(*shader));
    depthTestOnceAtStart(rm, report);
    for (const HeightMapDesc& h : rm.heightMaps)
      if (auto hm = loadRaw(h.file, report)) {
        heightMapHeads_.push_back(h.head);
        scene_.heightMaps.push_back(std::move(*hm));
      }
  }

  void warnCase(const PathRef& ref, const Resolved& r, SourceReporter& report) {
    if (r.caseMismatch)
      report.warning(ref.place.line, ref.place.col, ref.place.length,
                     quoted(ref.path) + " was found only by ignoring letter case, as " +
                         quoted(r.path.string()) + ": rename it for case-sensitive systems");
  }

  // The six faces of a cube FILE that names a folder (`found`) or, when nothing of that name
  // exists, a prefix their names are appended to ("sky_" -> sky_right.tga; see kFaceNames).
  bool loadFaceFolder(const CubeTextureDesc& c, const std::optional<Resolved>& found,
                      const std::vector<fs::path>& tried, CubeTexture& cube,
                      SourceReporter& report) {
    const PathRef& ref = c.files[0];
    const std::string id = std::to_string(c.head.id);
    std::string prefix;
    std::vector<fs::path> folders;  // where the faces may be, in the order searched
    if (found) {
      folders.push_back(found->path);
    } else {
      std::string norm = ref.path;
      std::replace(norm.begin(), norm.end(), '\\', '/');
      const size_t slash = norm.rfind('/');
      prefix = slash == std::string::npos ? norm : norm.substr(slash + 1);
      const std::string dir = slash == std::string::npos ? "" : norm.substr(0, slash);
      std::error_code ec;
      if (dir.empty()) {
        for (const fs::path& root : roots_)
          if (fs::is_directory(root, ec)) folders.push_back(root);
      } else {
        std::vector<fs::path> triedDir;
        std::optional<Resolved> d = resolvePath(dir, roots_, true, triedDir);
        if (d && fs::is_directory(d->path, ec)) folders.push_back(d->path);
      }
      if (folders.empty()) {
        report.error(ref.place.line, ref.place.col, ref.place.length,
                     "cannot find the cube texture " + quoted(ref.path) +
                         ": expected a cross image, a folder of six faces, or a prefix of the "
                         "faces' names in an existing folder");
        report.note(ref.place.line, 0, 0,
                    "looked for " + joinPaths(tried) + " (and the same ignoring letter case)");
        return false;
      }
    }
    FaceFiles best = findFaceFiles(folders.front(), prefix);
    for (size_t i = 1; i < folders.size() && best.found < 6; ++i)
      if (FaceFiles f = findFaceFiles(folders[i], prefix); f.found > best.found) best = f;
    const std::string where = quoted(best.folder.string());
    if (best.found == 0) {
      std::string names;
      for (const auto& scheme : kFaceFileNames) {
        names += names.empty() ? "" : "; ";
        for (size_t f = 0; f < 6; ++f) names += (f ? ", " : "") + prefix + scheme[f] + ".tga";
      }
      report.error(ref.place.line, ref.place.col, ref.place.length,
                   "cannot find the faces of cube texture " + id +
                       (prefix.empty() ? " in the folder " + where
                                       : " named " + quoted(std::as_const(prefix)) +
                                             " + a face name in " + where) +
                       ": looked for " + names + " (in any letter case)");
      return false;
    }
    for (size_t f = 0; f < 6; ++f)
      if (best.files[f].empty()) {
        const std::string name = prefix + kFaceFileNames[best.scheme][f] + ".tga";
        report.error(ref.place.line, ref.place.col, ref.place.length,
                     "cannot find the cube face " + quoted(name) + ": cube texture " + id +
                         " has " + std::to_string(best.found) + " of its six faces in " + where);
        report.note(
            ref.place.line, 0, 0,
            "looked for " + (best.folder / name).string() + " (and the same ignoring letter case)");
        return false;
      }
    cube.folder = true;
    for (size_t f = 0; f < 6; ++f) {
      const fs::path& fp = best.files[f];
      PathRef face{fp.string(), ref.place};
      std::optional<Image> img = loadImage(face, "cube face", report, &fp);
      if (!img) return false;
      cube.paths.push_back(fp.string());
      cube.faces[f] = std::move(*img);
    }
    return true;
  }

  void loadCube(const CubeTextureDesc& c, SourceReporter& report) {
    CubeTexture cube{c.head, c.layout, false, {}, {}, c.sampler};
    const std::string id = std::to_string(c.head.id);
    if (c.layout == CubeLayout::Single) {
      const PathRef& ref = c.files[0];
      std::vector<fs::path> tried;
      std::optional<Resolved> found = resolvePath(ref.path, roots_, true, tried);
      std::error_code ec;
      if (!found && upper(fs::path(ref.path).extension().string()) == ".TGA") {
        find(ref, "cube texture", report);  // a missing cross image: reports where it looked
        return;
      }
      if (!found || fs::is_directory(found->path, ec)) {
        if (found) warnCase(ref, *found, report);
        if (!loadFaceFolder(c, found, tried, cube, report)) return;
      } else {
        warnCase(ref, *found, report);
        const std::optional<fs::path> p = found->path;
        std::optional<Image> cross = loadImage(ref, "cube texture", report, &*p);
        if (!cross) return;
        std::string why;
        auto faces = splitCross(*cross, why);
        if (!faces) {
          report.error(ref.place.line, ref.place.col, ref.place.length,
                       "cube texture " + id + ": " + why +
                           " (expected width / 4 == height / 3), or a folder of six faces");
          return;
        }
        cube.paths.push_back(p->string());
        cube.faces = std::move(*faces);
        if (meanLuminance(cube.faces[2]) < meanLuminance(cube.faces[3]))
          report.warning(ref.place.line, ref.place.col, ref.place.length,
                         "cube texture " + id +
                             ": the +Y (top) cell of the cross is darker than the -Y (bottom) "
                             "cell; if the sky shows upside down, the image stores its rows in "
                             "the opposite order (flip it vertically)");
      }
    } else {
      for (size_t f = 0; f < 6; ++f) {
        const std::optional<fs::path> p = find(c.files[f], "cube face", report);
        if (!p) return;
        std::optional<Image> img = loadImage(c.files[f], "cube face", report, &*p);
        if (!img) return;
        cube.faces[f] = std::move(*img);
        cube.paths.push_back(p->string());  // the file read, as the others are
      }
    }
    if ((c.layout != CubeLayout::Single || cube.folder) && sideFacesLookUpsideDown(cube.faces)) {
      const Place& at = c.files[0].place;
      report.warning(at.line, at.col, at.length,
                     "cube texture " + id +
                         ": its side faces are darker in their first stored rows (drawn at the "
                         "top, the sky) than in their last; if the sky shows upside down, the "
                         "faces store their rows in the opposite order (flip each vertically)");
    }
    const Image& first = cube.faces[0];
    for (size_t f = 0; f < 6; ++f) {
      const Image& face = cube.faces[f];
      if (face.width != face.height || face.width != first.width) {
        static constexpr const char* kNames[] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
        const Place& at = c.files[c.files.size() == 6 ? f : 0].place;
        report.error(at.line, at.col, at.length,
                     "cube texture " + id + " face " + kNames[f] + " is " + std::to_string(face.width) +
                         "x" + std::to_string(face.height) + ": expected square faces of one size (" +
                         std::to_string(first.width) + "x" + std::to_string(first.width) + ")");
        return;
      }
    }
    scene_.cubeTextures.push_back(std::move(cube));
  }

  // The list an object of `purpose` indexes: its own per-purpose list when the RM has one.
  template <class T>
  Purpose listFor(const std::vector<T>& list, Purpose purpose) {
    return purpose != Purpose::General && hasPurpose(list, purpose) ? purpose : Purpose::General;
  }

  template <class T>
  int lookup(const std::vector<T>& loaded, const std::vector<int>& declared, const IdRef& ref,
             Purpose purpose, const char* what, int objectId, SourceReporter& report) {
    int i = findIndex(loaded, ref.id, purpose);
    if (i >= 0) return i;
    bool declaredButFailed = false;
    for (int d : declared) declaredButFailed |= d == ref.id;
    if (declaredButFailed) return -1;  // its own error was reported already
    std::string list = purpose == Purpose::General ? "" : std::string(" (") + purposeName(purpose) + " list)";
    report.error(ref.place.line, ref.place.col, ref.place.length,
                 "object " + std::to_string(objectId) + " uses " + what + " " +
                     std::to_string(ref.id) + ", which RM.txt does not define" + list);
    report.note(std::string(what) + " IDs defined" + list + ": " + joinIds(declared));
    return -1;
  }

  void resolveObjects(const SmFile& sm, const RmFile& rm, SourceReporter& report) {
    // Degrees or radians: decided once for the whole file.
    const ObjectDesc* big = nullptr;
    for (const ObjectDesc& o : sm.objects)
      for (int k = 0; k < 3; ++k)
        if (std::fabs(o.rotation[k]) > 2.0f * 3.14159265f && !big) big = &o;
    bool degrees = opt_.angles == AngleUnit::Degrees;
    if (opt_.angles == AngleUnit::Auto && big) {
      degrees = true;
      report.warning(big->rotationPlace.line, big->rotationPlace.col, big->rotationPlace.length,
                     "a ROTATION angle exceeds 2*pi: reading every ROTATION in this file as degrees "
                     "(--angles rad to keep radians)");
    }
    scene_.anglesInDegrees = degrees;

    for (const ObjectDesc& d : sm.objects) {
      Object o;
      o.head = d.head;
      o.type = d.type;
      const Purpose p = d.head.purpose;
      const int id = d.head.id;
      bool ok = true;
      {
        Purpose lp = listFor(rm.models, p);
        o.model = lookup(scene_.models, idsOf(rm.models, lp), *d.model, lp, "model", id, report);
        ok &= o.model >= 0;
      }
      {
        Purpose lp = listFor(rm.shaders, p);
        o.shader = lookup(scene_.shaders, idsOf(rm.shaders, lp), *d.shader, lp, "shader", id, report);
        ok &= o.shader >= 0;
      }
      std::vector<IdRef> cubes = d.cubeTextures;
      std::vector<IdRef> textures = d.textures;
      // A sky box's TEXTURE lines name cube textures in the per-purpose dialect.
      if (p == Purpose::Skybox && cubes.empty() && !hasPurpose(rm.textures, Purpose::Skybox))
        std::swap(cubes, textures);
      {
        // The course programs kept every texture in one list by ID: a TEXTURE line may name a
        // cube texture. Only when the ID is no 2D texture's; one that is stays the 2D texture.
        Purpose lp = listFor(rm.textures, p), lc = listFor(rm.cubeTextures, p);
        const std::vector<int> ids2d = idsOf(rm.textures, lp), idsCube = idsOf(rm.cubeTextures, lc);
        std::erase_if(textures, [&](const IdRef& t) {
          auto has = [&t](const std::vector<int>& ids) {
            return std::find(ids.begin(), ids.end(), t.id) != ids.end();
          };
          if (has(ids2d) || !has(idsCube)) return false;
          const std::string n = std::to_string(t.id);
          report.warning(t.place.line, t.place.col, t.place.length,
                         "object " + std::to_string(id) + ": TEXTURE " + n +
                             " names no 2D texture, but cube texture " + n +
                             " exists: using it as the object's cube texture (an ID of both "
                             "kinds would be the 2D texture; write CUBETEX " +
                             n + ")");
          cubes.push_back(t);
          return true;
        });
        for (const IdRef& t : textures) {
          int i = lookup(scene_.textures, idsOf(rm.textures, lp), t, lp, "texture", id, report);
          ok &= i >= 0;
          o.textures.push_back(i);
        }
      }
      {
        Purpose lp = listFor(rm.cubeTextures, p);
        if (d.impliedCube && cubes.empty()) {
          std::vector<int> ids = idsOf(rm.cubeTextures, lp);
          const Place& at = *d.impliedCube;
          if (ids.size() == 1) {
            report.warning(at.line, at.col, at.length,
                           "object " + std::to_string(id) +
                               " says it has 1 cube texture but names none (no CUBETEX line): "
                               "using cube texture " + std::to_string(ids[0]) +
                               ", the only one in RM.txt");
            cubes.push_back({ids[0], at});
          } else {
            report.error(at.line, at.col, at.length,
                         "object " + std::to_string(id) +
                             " says it has 1 cube texture but names none: expected CUBETEX id");
            report.note("cube texture IDs defined: " + joinIds(ids));
            ok = false;
          }
        }
        for (const IdRef& c : cubes) {
          int i = lookup(scene_.cubeTextures, idsOf(rm.cubeTextures, lp), c, lp, "cube texture", id, report);
          ok &= i >= 0;
          o.cubeTextures.push_back(i);
        }
      }
      for (const IdRef& l : d.lights) {
        int found = -1;
        for (size_t i = 0; i < sm.lights.size(); ++i)
          if (sm.lights[i].head.id == l.id) found = static_cast<int>(i);
        if (found < 0) {
          std::vector<int> ids;
          for (const LightDesc& ld : sm.lights) ids.push_back(ld.head.id);
          report.error(l.place.line, l.place.col, l.place.length,
                       "object " + std::to_string(id) + " uses light " + std::to_string(l.id) +
                           ", which SM.txt does not define");
          report.note("light IDs defined: " + joinIds(ids));
          ok = false;
        }
        o.lights.push_back(found);
      }
      if (d.heightMap) {
        for (size_t i = 0; i < heightMapHeads_.size(); ++i)
          if (heightMapHeads_[i].id == d.heightMap->id) o.heightMap = static_cast<int>(i);
        if (o.heightMap < 0) {
          std::vector<int> ids;
          for (const HeightMapDesc& h : rm.heightMaps) ids.push_back(h.head.id);
          bool failed = false;
          for (int x : ids) failed |= x == d.heightMap->id;
          if (!failed) {
            report.error(d.heightMap->place.line, d.heightMap->place.col, d.heightMap->place.length,
                         "object " + std::to_string(id) + " uses height map " +
                             std::to_string(d.heightMap->id) + ", which RM.txt does not define");
            report.note("height map IDs defined: " + joinIds(ids));
          }
          ok = false;
        }
      }
      o.parameters = d.parameters;
      o.specularPower = d.specularPower();
      // A parameter the object gives replaces Object's default.
      auto resolve = [&d](const char* name, float& field) {
        if (auto it = d.parameters.find(name); it != d.parameters.end()) field = it->second;
      };
      resolve("REFLECTIVITY", o.reflectivity);
      resolve("REFRACTION_INDEX", o.refractionIndex);
      resolve("FIRE_DMAX", o.fireDmax);
      o.position = d.position;
      o.rotation = degrees ? glm::radians(d.rotation) : d.rotation;
      o.scale = d.scale;
      o.tiling = d.tiling;
      o.visible = d.visible;
      o.castShadow = d.castShadow;
      o.receiveShadow = d.receiveShadow;
      if (d.fog) o.fog = Fog{glm::vec3(d.fog->color), d.fog->start, d.fog->range};
      o.ambientWeight = d.ambientWeight;
      if (ok) scene_.objects.push_back(std::move(o));
    }
  }

  void resolveLights(const SmFile& sm) {
    scene_.ambientColor = sm.ambientColor;
    scene_.ambientWeight = sm.ambientWeight;
    for (const LightDesc& d : sm.lights) {
      Light l;
      l.id = d.head.id;
      l.label = d.head.label;
      l.type = d.type;
      l.posDir = d.posDir;
      l.color = glm::vec3(d.color);
      l.specularColor = d.specularColor.value_or(glm::vec3(d.color));
      l.motion = d.motion;
      l.radius = d.radius;
      l.speed = d.speed;
      l.spotDirection = d.spotDirection;
      l.spotInner = d.spotInner;
      l.spotOuter = d.spotOuter;
      l.range = d.range.value_or(0.0f);
      l.shadow = d.shadow;
      l.shadowSize = d.shadowSize;
      l.shadowSoftness = d.shadowSoftness;
      scene_.lights.push_back(l);
    }
  }

  // Lights belong to objects: one that no object lists lights nothing.
  void warnUnusedLights(const SmFile& sm, SourceReporter& report) {
    for (size_t i = 0; i < sm.lights.size(); ++i) {
      const int index = static_cast<int>(i);
      const bool used =
          std::any_of(scene_.objects.begin(), scene_.objects.end(), [index](const Object& o) {
            return std::find(o.lights.begin(), o.lights.end(), index) != o.lights.end();
          });
      if (used) continue;
      const RecordHead& h = sm.lights[i].head;
      const std::string id = std::to_string(h.id);
      report.warning(h.place.line, h.place.col, h.place.length,
                     "light " + id + " lights nothing: no object lists it (lights belong to " +
                         "objects; add LIGHT " + id + " to those it should light)");
    }
  }

  void resolveCamera(const SmFile& sm, SourceReporter& report) {
    if (sm.cameras.empty()) return;
    const CameraDesc& c = sm.cameras.front();
    Camera& cam = scene_.camera;
    cam.position = c.position;
    cam.target = c.target;
    cam.up = c.up;
    cam.nearPlane = c.nearPlane;
    cam.farPlane = c.farPlane;
    cam.fovY = c.fovY;
    cam.aspect = c.aspect;
    cam.speed = c.speed;
    cam.rotationSpeed = c.rotationSpeed;
    // Each error points at the line that made it (the first given of the lines involved).
    auto given = [&c](std::initializer_list<const Place*> places) {
      for (const Place* p : places)
        if (p->line > 0) return *p;
      return c.place;
    };
    auto num = [](float v) {
      char b[32];
      std::snprintf(b, sizeof b, "%g", double(v));
      return std::string(b);
    };
    if (cam.farPlane <= cam.nearPlane) {
      const Place at = given({&c.farPlace, &c.nearPlace});
      report.error(at.line, at.col, at.length,
                   "camera FAR " + num(cam.farPlane) + (c.farPlace.line > 0 ? "" : " (the default)") +
                       " is not greater than NEAR " + num(cam.nearPlane) +
                       ": expected the far plane beyond the near plane");
    }
    if (c.positionPlace.line > 0 && c.targetPlace.line == 0)
      report.warning(c.positionPlace.line, c.positionPlace.col, c.positionPlace.length,
                     "camera POSITION without a TARGET: looking at the default target (" +
                         num(cam.target.x) + ", " + num(cam.target.y) + ", " + num(cam.target.z) +
                         "); add a TARGET line to aim it");
    glm::vec3 view = cam.target - cam.position;
    if (glm::length(view) < 1e-6f) {
      const Place at = given({&c.targetPlace, &c.positionPlace});
      report.error(at.line, at.col, at.length,
                   "camera TARGET equals its POSITION (" + num(cam.target.x) + ", " +
                       num(cam.target.y) + ", " + num(cam.target.z) +
                       "): expected a point to look at, away from the camera");
    } else if (glm::length(glm::cross(glm::normalize(view), cam.up)) < 1e-4f) {
      const Place at = given({&c.upPlace, &c.targetPlace, &c.positionPlace});
      report.error(at.line, at.col, at.length,
                   "camera UP is parallel to the view direction (or zero): expected an up vector "
                   "across it");
    }
  }

  const LoadOptions& opt_;
  Diagnostics& out_;
  Scene scene_;
  std::string rmText_, smText_;
  std::vector<fs::path> roots_, shaderRoots_;
  std::vector<RecordHead> heightMapHeads_;
};

}  // namespace

std::optional<Scene> loadScene(const LoadOptions& options, Diagnostics& out) {
  return Loader(options, out).run();
}

bool drawUnlit(Scene& scene, const fs::path& engineShaders, std::string& why) {
  if (engineShaders.empty()) {
    why = "the engine's shader folder was not found";
    return false;
  }
  std::optional<std::string> vs = readFile(engineShaders / "unlit.vs", kMaxTextFile, why);
  if (!vs) return false;
  std::optional<std::string> fs = readFile(engineShaders / "unlit.fs", kMaxTextFile, why);
  if (!fs) return false;
  for (Shader& shader : scene.shaders) {
    shader.vsSource = *vs;
    shader.fsSource = *fs;
    shader.vsMap = shader.fsMap = {};  // no included lines
  }
  return true;
}

}  // namespace phong
