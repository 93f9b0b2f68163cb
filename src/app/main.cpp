// phong: load, check and render scenes written as RM.txt + SM.txt.
#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdio>
#include <iostream>

#include "app/bench_cmd.h"
#include "app/convert_cmd.h"
#include "app/effect_summary.h"
#include "app/engine_paths.h"
#include "app/exit_status.h"
#include "app/render_cmd.h"
#include "app/set_cmd.h"
#include "app/share_cmd.h"
#include "app/summary.h"
#include "app/view_cmd.h"
#include "gpu/context.h"
#include "gpu/post_effects.h"
#include "gpu/renderer.h"
#include "scene/scene.h"
#include "scene/scene_finder.h"

namespace {

using phong::kBadInput;
using phong::kOk;
using phong::kUsage;

struct SceneArgs {
  std::string sm;
  std::string rm;
  std::vector<std::string> bases;
  std::string angles = "auto";  // auto, deg or rad
  std::vector<std::string> sets;  // --set KEY=VALUE
  std::string em;                 // --em FILE
  std::string effect;             // --effect NAME|ID (not check)
};

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

void addSceneOptions(CLI::App* cmd, SceneArgs& a, bool effect = true) {
  cmd->add_option("--em", a.em,
                  "the post effects file (default: EM.txt beside the RM.txt, when there is one)");
  if (effect)
    cmd->add_option("--effect", a.effect,
                    "draw the frame through a post effect: an EM.txt effect's name or ID, or "
                    "the engine's bw, blur, bloom or dof");
  cmd->add_option("scene", a.sm, "the scene's SM.txt (default: the bundled scenes/tarea10)");
  cmd->add_option("--rm", a.rm, "the resource file (default: RM.txt beside the SM.txt)");
  cmd->add_option("--base", a.bases, "an extra folder to look for asset paths in (repeatable)");
  cmd->add_option("--angles", a.angles,
                  "ROTATION units: auto (degrees when any exceeds 2*pi), deg or rad")
      ->option_text("auto|deg|rad")
      ->check([](const std::string& v) -> std::string {
        const std::string unit = lowercase(v);
        if (unit == "auto" || unit == "deg" || unit == "rad") return "";
        return "expected auto, deg or rad, found '" + v + "'";
      });
  cmd->add_option("--set", a.sets,
                  "KEY=VALUE: a value of the SM.txt changed for this run only, as phong set "
                  "would write it (repeatable)")
      ->check(phong::checkEditArgument);
}

// A folder where the SM file belongs: the scene found in it (scene/scene_finder.h), said as the
// command it amounts to. False, with why or the choices printed, when it holds none or several.
bool sceneInFolder(SceneArgs& a, const char* verb) {
  std::error_code ec;
  if (a.sm.empty() || !std::filesystem::is_directory(a.sm, ec)) return true;
  const std::vector<phong::FoundScene> found = phong::findScenes(a.sm);
  const std::string say = std::string("phong ") + verb;
  if (found.empty()) {
    std::cerr << say << ": " << a.sm
              << " is a folder with no SM file in it (a .txt file with SM in its name, such as "
                 "SM.txt): give the scene's SM file\n";
    return false;
  }
  if (found.size() > 1) {
    std::cerr << say << ": " << a.sm << " holds " << found.size() << " scenes; name one:\n";
    for (const phong::FoundScene& f : found) std::cerr << "  " << say << " " << f.arguments() << "\n";
    return false;
  }
  phong::FoundScene chosen = found[0];
  if (!a.rm.empty()) chosen.rm = a.rm;
  if (!a.bases.empty()) chosen.bases.assign(a.bases.begin(), a.bases.end());
  a.sm = chosen.sm.string();
  a.rm = chosen.rm.string();
  a.bases.clear();
  for (const std::filesystem::path& b : chosen.bases) a.bases.push_back(b.string());
  std::cerr << say << ": the scene in " << found[0].sm.parent_path().string() << ": " << say << " "
            << chosen.arguments() << "\n";
  return true;
}

phong::LoadOptions loadOptions(const SceneArgs& a) {
  phong::LoadOptions o;
  o.sm = a.sm.empty() ? phong::defaultScene() : std::filesystem::path(a.sm);
  o.rm = a.rm;
  for (const std::string& b : a.bases) o.bases.emplace_back(b);
  const std::string unit = lowercase(a.angles);
  o.angles = unit == "deg"   ? phong::AngleUnit::Degrees
             : unit == "rad" ? phong::AngleUnit::Radians
                             : phong::AngleUnit::Auto;
  o.engineShaders = phong::engineShaderDir();
  o.em = a.em;
  o.effect = a.effect;
  o.effectsNeeded = !a.effect.empty();
  for (const std::string& s : a.sets) {
    std::string error;
    o.edits.push_back(*phong::parseSmEdit(s, error));  // checked by the option's validator
  }
  return o;
}

std::string counts(const phong::Diagnostics& d) {
  auto plural = [](size_t n, const char* w) {
    return std::to_string(n) + " " + w + (n == 1 ? "" : "s");
  };
  return plural(d.errorCount(), "error") + ", " + plural(d.warningCount(), "warning");
}

// Builds the scene's shader programs as render would (compile, link, and the engine's checks
// of their uniforms), on a headless context; what the summary says of them, and how each
// shader's inputs were bound.
std::string compileShaders(const phong::Scene& scene, phong::Diagnostics& diags,
                           std::string& bindings) {
  std::string error;
  std::optional<phong::GlContext> context = phong::GlContext::createHeadless(1, 1, error);
  if (!context) return "not compiled: no OpenGL ES context (" + error + ")";
  if (std::optional<phong::Renderer> r = phong::Renderer::create(scene, diags))
    bindings = phong::formatBindings(scene, *r);
  const phong::PostEffects effects = phong::PostEffects::create(scene, diags);
  bindings += phong::summarizeEffects(scene, &effects, diags);
  return "compiled and linked with " + context->description();
}

int check(const SceneArgs& args, bool compile) {
  phong::Diagnostics diags;
  phong::LoadOptions options = loadOptions(args);
  options.effectsNeeded = true;
  std::optional<phong::Scene> scene = phong::loadScene(options, diags);
  std::string shaders = "not compiled (--no-compile)", bindings;
  if (scene && compile) shaders = compileShaders(*scene, diags, bindings);
  if (scene && !compile) bindings = phong::summarizeEffects(*scene, nullptr, diags);
  std::cerr << phong::format(diags);
  if (!scene || diags.hasErrors()) {
    std::cerr << "phong check: the scene is not valid (" << counts(diags) << ")\n";
    return kBadInput;
  }
  std::cout << phong::summarize(*scene);
  std::cout << "shaders: " << shaders << "\n" << bindings;
  std::cout << "ok: " << counts(diags) << "\n";
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"phong: a real-time renderer for RM.txt + SM.txt scenes, lit with Phong lighting"};
  app.require_subcommand(1);
  SceneArgs checkArgs;
  CLI::App* checkCmd = app.add_subcommand("check", "load and validate a scene, print a summary");
  addSceneOptions(checkCmd, checkArgs, false);
  bool noCompile = false;
  checkCmd->add_flag("--no-compile", noCompile,
                     "check the files only: do not compile the shaders (needs no OpenGL)");
  SceneArgs renderScene;
  phong::RenderArgs renderArgs;
  CLI::App* renderCmd =
      app.add_subcommand("render", "render a frame (or --frames) headless to a PNG or JPEG (or a video)");
  addSceneOptions(renderCmd, renderScene);
  phong::addRenderOptions(renderCmd, renderArgs);
  SceneArgs viewScene;
  phong::ViewArgs viewArgs;
  CLI::App* viewCmd = app.add_subcommand("view", "show the scene live in a window");
  addSceneOptions(viewCmd, viewScene);
  phong::addViewOptions(viewCmd, viewArgs);
  SceneArgs benchScene;
  phong::BenchArgs benchArgs;
  CLI::App* benchCmd =
      app.add_subcommand("bench", "time loading the scene and drawing frames, lit and unlit");
  addSceneOptions(benchCmd, benchScene);
  phong::addBenchOptions(benchCmd, benchArgs);
  SceneArgs shareScene;
  phong::ShareArgs shareArgs;
  CLI::App* shareCmd = app.add_subcommand(
      "share", "write the scene as one HTML file (the page and the scene's files) that opens anywhere");
  addSceneOptions(shareCmd, shareScene);
  phong::addShareOptions(shareCmd, shareArgs);
  phong::SetArgs setArgs;
  CLI::App* setCmd =
      app.add_subcommand("set", "write values into an SM.txt, changing nothing else");
  phong::addSetOptions(setCmd, setArgs);
  phong::ConvertArgs convertArgs;
  CLI::App* convertCmd = app.add_subcommand("convert", "write an OBJ or glTF model as an NFG mesh");
  phong::addConvertOptions(convertCmd, convertArgs);
  app.set_version_flag("--version", "phong " PHONG_VERSION);
  // `phong` alone: the commands, a line each, as git says them.
  if (argc == 1) {
    std::cout << app.get_description() << "\n\nusage: phong COMMAND [SCENE] [OPTIONS]  (SCENE: an SM.txt, "
                 "or the folder that holds one)\n\n";
    for (const CLI::App* cmd : app.get_subcommands([](const CLI::App*) { return true; })) {
      std::string name = cmd->get_name();
      name.resize(std::max<size_t>(name.size(), 9), ' ');
      std::cout << "  " << name << cmd->get_description() << "\n";
    }
    std::cout << "\nphong COMMAND --help lists a command's options; docs/CLI.md has them all.\n";
    return kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsage;
  }
  for (auto [cmd, scene] : {std::pair{checkCmd, &checkArgs}, {renderCmd, &renderScene},
                            {viewCmd, &viewScene}, {benchCmd, &benchScene}, {shareCmd, &shareScene}})
    if (*cmd && !sceneInFolder(*scene, cmd->get_name().c_str())) return kUsage;
  if (*checkCmd) return check(checkArgs, !noCompile);
  if (*renderCmd) return phong::runRender(loadOptions(renderScene), renderArgs);
  if (*viewCmd) return phong::runView(loadOptions(viewScene), viewArgs);
  if (*benchCmd) return phong::runBench(loadOptions(benchScene), benchArgs);
  if (*shareCmd) return phong::runShare(loadOptions(shareScene), shareArgs);
  if (*convertCmd) return phong::runConvert(convertArgs);
  if (*setCmd) return phong::runSet(setArgs);
  return kUsage;
}
