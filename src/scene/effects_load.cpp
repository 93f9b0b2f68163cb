#include "scene/effects_load.h"

#include <algorithm>
#include <map>
#include <system_error>

#include "scene/paths.h"
#include "scene/resource_files.h"

namespace phong {
namespace fs = std::filesystem;

namespace {

// ---- The engine's effects: made for phong, not the course's full-size chains ------------------

struct EngineInput {
  InputKind kind;
  int target;
};
constexpr EngineInput c(int n) { return {InputKind::Colour, n}; }
constexpr EngineInput d(int n) { return {InputKind::Depth, n}; }
constexpr EngineInput none{InputKind::None, 0};

struct EnginePass {
  const char* name;
  const char* fs;  // in the engine's shaders/ folder
  std::array<EngineInput, kPassInputs> inputs;
  int target;
  std::vector<float> data;
  PassDraw draw = PassDraw::Quad;
  int grid = 0;
  const char* vs = "post.vs";
};

struct EngineEffect {
  std::string_view name;
  std::vector<int> divisors;
  std::vector<EnginePass> passes;
};

// The separable blur's data: its step in texels, then the direction (1, 0) or (0, 1).
const std::vector<float> kAcross{1.0f, 1.0f, 0.0f}, kDown{1.0f, 0.0f, 1.0f};

std::vector<EngineEffect> engineEffects() {
  return {
      {"bw", {1}, {{"grey", "post_bw.fs", {c(1), none, none}, 0, {}}}},
      {"blur",
       {1, 1},
       {{"across", "post_blur.fs", {c(1), none, none}, 2, {2.0f, 1.0f, 0.0f}},
        {"down", "post_blur.fs", {c(2), none, none}, 0, {2.0f, 0.0f, 1.0f}}}},
      // Bright parts at an eighth of the size, blurred there and at a sixteenth, both added onto
      // a copy of the frame: full-size passes cost the most on a CPU rasteriser, so the frame is
      // copied (a blit) and the glow added as a grid of 16-pixel cells. The two sizes' blurs
      // take turns, so that no pass waits for the one just before it.
      {"bloom",
       {1, 8, 8, 8, 16, 16},
       {{"frame", "post_copy.fs", {c(1), none, none}, 0, {}, PassDraw::Copy},
        {"bright", "post_bright.fs", {c(1), none, none}, 2, {0.7f}},
        {"blur 1/16", "post_down_blur.fs", {c(2), none, none}, 5, kAcross},
        {"blur 1/8", "post_blur.fs", {c(2), none, none}, 3, kAcross},
        {"blur 1/16", "post_blur.fs", {c(5), none, none}, 6, kDown},
        {"blur 1/8", "post_blur.fs", {c(3), none, none}, 4, kDown},
        {"glow", "post_glow.fs", {c(4), c(6), none}, 0, {0.8f}, PassDraw::AddGrid, 16,
         "post_glow.vs"}}},
      // A blurred copy a quarter of the size, mixed with the sharp frame by distance from the
      // focus.
      {"dof",
       {1, 4, 4},
       {{"down", "post_down.fs", {c(1), none, none}, 2, {}},
        {"blur", "post_blur.fs", {c(2), none, none}, 3, kAcross},
        {"blur", "post_blur.fs", {c(3), none, none}, 2, kDown},
        {"focus", "post_dof.fs", {c(1), d(1), c(2)}, 0, {}}}},
  };
}

void addEngineEffects(Scene& scene, const fs::path& shaders, int firstId, Diagnostics& out) {
  const std::string file = (shaders / "post.vs").string();
  SourceReporter report(out, file, {});
  const std::vector<fs::path> roots{shaders};
  std::map<std::string, int> loaded;  // fragment shader -> index into effectShaders
  int id = firstId;
  for (const EngineEffect& e : engineEffects()) {
    PostEffect effect{id++, std::string(e.name), true, e.divisors, {}};
    bool ok = true;
    for (const EnginePass& p : e.passes) {
      auto [at, fresh] = loaded.try_emplace(p.fs, -1);
      if (fresh) {
        const PathRef vs{p.vs, {}}, fsRef{p.fs, {}};
        RecordHead head{static_cast<int>(scene.effectShaders.size()), p.fs, {}, Purpose::General};
        if (std::optional<Shader> s = readShader({head, vs, fsRef, {}, {}, ShaderKind::Effect},
                                                 roots, shaders, report, {}, out)) {
          at->second = static_cast<int>(scene.effectShaders.size());
          scene.effectShaders.push_back(std::move(*s));
        }
      }
      if (at->second < 0) {
        ok = false;
        continue;
      }
      EffectPass pass{p.name, at->second, {}, p.target, p.data, 0, p.draw, p.grid};
      for (size_t i = 0; i < kPassInputs; ++i)
        pass.inputs[i] = {p.inputs[i].kind, p.inputs[i].target, {}};
      effect.passes.push_back(std::move(pass));
    }
    if (ok) scene.effects.push_back(std::move(effect));
  }
}

// ---- EM.txt ---------------------------------------------------------------------------------

// A file named `name` below `folder` (at most a few levels down): where a course program that
// prepended its own folder to EM.txt's bare names read it.
std::optional<fs::path> searchBelow(const fs::path& folder, const std::string& name) {
  constexpr int kDepth = 4;
  constexpr int kMaxEntries = 20000;
  std::error_code ec;
  int seen = 0;
  const std::string wanted = fileName(name);
  for (fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied,
                                           ec),
       end;
       !ec && it != end && seen < kMaxEntries; it.increment(ec), ++seen) {
    if (it.depth() >= kDepth) it.disable_recursion_pending();
    if (it->is_regular_file(ec) && it->path().filename().string() == wanted) return it->path();
  }
  return std::nullopt;
}

class EmLoader {
 public:
  EmLoader(Scene& scene, const LoadOptions& options, Diagnostics& out)
      : scene_(scene), opt_(options), out_(out) {}

  void run(const fs::path& em) {
    std::string why;
    std::optional<std::string> text = readFile(em, kMaxTextFile, why);
    if (!text) {
      Diagnostic d;
      d.file = em.string();
      d.message = "cannot read the effects file (EM.txt): " + why;
      out_.add(std::move(d));
      return;
    }
    text_ = std::move(*text);
    const std::string name = em.string();
    const size_t before = out_.errorCount();
    const EmFile file = parseEm(text_, name, out_);
    if (out_.errorCount() != before) return;
    SourceReporter report(out_, name, text_);
    fs::path dir = em.parent_path();
    if (dir.empty()) dir = ".";
    roots_ = opt_.bases;
    roots_.push_back(dir);
    roots_.push_back(dir / "..");
    if (!opt_.engineShaders.empty()) roots_.push_back(opt_.engineShaders);
    std::map<int, int> shaderIndex;  // EM shader ID -> index into effectShaders
    for (const EmShaderDesc& s : file.shaders) {
      searchFor(s.vs, dir, report);
      searchFor(s.fs, dir, report);
      if (std::optional<Shader> shader =
              readShader({s.head, s.vs, s.fs, s.bindings, {}, ShaderKind::Effect}, roots_,
                         opt_.engineShaders, report, text_, out_)) {
        shaderIndex[s.head.id] = static_cast<int>(scene_.effectShaders.size());
        scene_.effectShaders.push_back(std::move(*shader));
      }
    }
    if (out_.errorCount() != before) return;
    for (const EmEffect& e : file.effects) {
      PostEffect effect{e.head.id, e.name, false,
                        std::vector<int>(static_cast<size_t>(file.fboCount), 1), {}};
      for (const EmPass& p : e.passes) {
        std::vector<float> data;
        for (const NumberRef& n : p.data) data.push_back(n.value);
        effect.passes.push_back(
            {p.name, shaderIndex.at(p.shader), p.inputs, p.target, std::move(data), p.place.line});
      }
      scene_.effects.push_back(std::move(effect));
    }
    scene_.emPath = em;
  }

 private:
  // When `ref` is not under the roots as written, the folder below EM.txt's (or its parent) that
  // holds a file of its name joins the roots (warned, with the --base that says so).
  void searchFor(const PathRef& ref, const fs::path& dir, SourceReporter& report) {
    std::vector<fs::path> tried;
    if (resolvePath(ref.path, roots_, false, tried)) return;
    std::string written = ref.path;
    std::replace(written.begin(), written.end(), '\\', '/');
    for (const fs::path& folder : {dir, dir / ".."})
      if (std::optional<fs::path> found = searchBelow(folder, written)) {
        const fs::path base = found->parent_path();
        report.warning(ref.place.line, ref.place.col, ref.place.length,
                       "'" + ref.path + "' is not where EM.txt's folder, its parent or --base " +
                           "lead: found it as '" + found->string() + "', and look there for " +
                           "the others (say so with --base " + base.string() + ")");
        roots_.insert(roots_.begin() + static_cast<long>(opt_.bases.size()), base);
        return;
      }
  }

  Scene& scene_;
  const LoadOptions& opt_;
  Diagnostics& out_;
  std::string text_;
  std::vector<fs::path> roots_;
};

// The EM.txt the options name, or the one beside the RM.txt (any letter case); empty: none.
fs::path emFile(const Scene& scene, const LoadOptions& options) {
  if (!options.em.empty()) return options.em;
  fs::path dir = scene.rmPath.parent_path();
  if (dir.empty()) dir = ".";
  std::vector<fs::path> tried;
  if (std::optional<Resolved> r = resolvePath("EM.txt", {dir}, false, tried)) return r->path;
  return {};
}

}  // namespace

void loadEffects(Scene& scene, const LoadOptions& options, Diagnostics& out) {
  scene.effectsNeeded = options.effectsNeeded || !options.em.empty();
  Diagnostics found;
  const fs::path em = emFile(scene, options);
  if (!em.empty()) EmLoader(scene, options, found).run(em);
  const bool emBroken = found.hasErrors();
  if (emBroken) {
    scene.effectShaders.clear();
    scene.effects.clear();
  }
  int nextId = 0;
  for (const PostEffect& e : scene.effects) nextId = std::max(nextId, e.id + 1);
  if (!options.engineShaders.empty())
    addEngineEffects(scene, options.engineShaders, nextId, found);
  for (Diagnostic d : found.items()) {
    if (!scene.effectsNeeded && d.severity == Severity::Error) d.severity = Severity::Warning;
    out.add(std::move(d));
  }
  if (emBroken && !scene.effectsNeeded) {
    Diagnostic note;
    note.severity = Severity::Note;
    note.file = em.string();
    note.message = "its effects are left out (with --effect or --em these are errors)";
    out.add(std::move(note));
  }
}

}  // namespace phong
