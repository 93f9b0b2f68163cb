#include "scene/scene_finder.h"

#include <algorithm>
#include <cctype>

#include "formats/diagnostics.h"
#include "formats/rm.h"
#include "formats/text.h"
#include "scene/paths.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

constexpr int kDepth = 4;           // folders below the one opened that are searched
constexpr size_t kMaxEntries = 20000;  // entries looked at, at most

// Where `kind` stands as a word in `stem` (both upper case), or npos.
size_t wordAt(const std::string& stem, const std::string& kind) {
  for (size_t at = stem.find(kind); at != std::string::npos; at = stem.find(kind, at + 1)) {
    const bool before = at == 0 || !std::isalpha(static_cast<unsigned char>(stem[at - 1]));
    const size_t end = at + kind.size();
    const bool after = end == stem.size() || !std::isalpha(static_cast<unsigned char>(stem[end]));
    if (before && after) return at;
  }
  return std::string::npos;
}

// Every path RM.txt names, and how many of them resolve with `bases` first.
size_t resolvedCount(const RmFile& rm, const fs::path& rmDir, const std::vector<fs::path>& bases) {
  std::vector<fs::path> roots = bases;
  roots.push_back(rmDir);
  roots.push_back(rmDir / "..");
  std::vector<const PathRef*> paths;
  for (const ModelDesc& m : rm.models) paths.push_back(&m.file);
  for (const TextureDesc& t : rm.textures) paths.push_back(&t.file);
  for (const CubeTextureDesc& c : rm.cubeTextures)
    for (const PathRef& f : c.files) paths.push_back(&f);
  for (const ShaderDesc& s : rm.shaders) {
    paths.push_back(&s.vs);
    paths.push_back(&s.fs);
  }
  for (const HeightMapDesc& h : rm.heightMaps) paths.push_back(&h.file);
  size_t found = 0;
  for (const PathRef* p : paths) {
    std::vector<fs::path> tried;
    found += resolvePath(p->path, roots, true, tried).has_value();
  }
  return found;
}

}  // namespace

std::string FoundScene::arguments() const {
  std::string out = sm.generic_string();
  if (!rm.empty()) out += " --rm " + rm.generic_string();
  for (const fs::path& b : bases) out += " --base " + b.generic_string();
  return out;
}

bool isSceneFile(const fs::path& name, std::string_view kind) {
  return iequals(name.extension().string(), ".txt") &&
         wordAt(upper(name.stem().string()), upper(kind)) != std::string::npos;
}

std::vector<FoundScene> findScenes(const fs::path& folder) {
  std::vector<fs::path> sms, dirs;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec), end;
  for (size_t seen = 0; !ec && it != end && seen < kMaxEntries; it.increment(ec), ++seen) {
    if (it.depth() >= kDepth) it.disable_recursion_pending();
    const fs::path& p = it->path();
    if (it->is_directory(ec))
      dirs.push_back(p);
    else if (it->is_regular_file(ec) && isSceneFile(p.filename(), "SM"))
      sms.push_back(p);
  }
  const auto rank = [&](const fs::path& p) {
    return std::make_tuple(p.filename() != "SM.txt", std::distance(p.begin(), p.end()), p);
  };
  std::sort(sms.begin(), sms.end(), [&](const fs::path& a, const fs::path& b) { return rank(a) < rank(b); });
  std::sort(dirs.begin(), dirs.end(), [](const fs::path& a, const fs::path& b) {
    return std::make_pair(std::distance(a.begin(), a.end()), a) <
           std::make_pair(std::distance(b.begin(), b.end()), b);
  });

  std::vector<FoundScene> out;
  for (const fs::path& sm : sms) {
    FoundScene s;
    s.sm = sm;
    // The RM file named as the SM file (SM1.txt: RM1.txt), else the loader's RM.txt beside it.
    std::string name = sm.filename().string();
    const size_t at = wordAt(upper(fs::path(name).stem().string()), "SM");
    name.replace(at, 2, name[at] == 's' ? "rm" : name[at + 1] == 'm' ? "Rm" : "RM");
    fs::path rmPath = sm.parent_path() / "RM.txt";
    if (name != "RM.txt" && fs::is_regular_file(sm.parent_path() / name, ec)) {
      s.rm = sm.parent_path() / name;
      rmPath = s.rm;
    }
    std::string why;
    if (std::optional<std::string> text = readFile(rmPath, kMaxTextFile, why)) {
      Diagnostics ignored;
      const RmFile rm = parseRm(*text, rmPath.string(), ignored);
      size_t best = resolvedCount(rm, rmPath.parent_path(), {});
      for (const fs::path& d : dirs)
        if (const size_t n = resolvedCount(rm, rmPath.parent_path(), {d}); n > best) {
          best = n;
          s.bases = {d};
        }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace phong
