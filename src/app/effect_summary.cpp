#include "app/effect_summary.h"

#include <algorithm>
#include <set>

#include "app/summary.h"
#include "scene/paths.h"

namespace phong {

namespace {

std::string inputName(const PassInput& in) {
  if (in.kind == InputKind::None) return "-";
  return std::to_string(in.fbo) + (in.kind == InputKind::Colour ? "c" : "d");
}

std::string numbers(const std::vector<float>& data) {
  std::string out;
  for (float v : data) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(v));
    out += (out.empty() ? "" : ", ") + std::string(text);
  }
  return out.empty() ? "none" : out;
}

std::string shaderName(const Shader& s) {
  return fileName(s.vsPath) + " + " + fileName(s.fsPath);
}

// Warnings about one EM.txt effect: what its passes make that nothing shows.
void warnUnseen(const Scene& scene, const PostEffect& e, const PostEffects* effects,
                SourceReporter& report) {
  std::set<int> read, written{1};  // the scene is drawn into FBO 1
  for (const EffectPass& p : e.passes) {
    for (const PassInput& in : p.inputs) {
      if (in.kind == InputKind::None) continue;
      read.insert(in.fbo);
      if (!written.count(in.fbo))
        report.warning(p.line, 0, 0,
                       "effect " + std::to_string(e.id) + " (" + e.name + ") reads FBO " +
                           std::to_string(in.fbo) +
                           ", which no earlier pass draws into: it reads black");
    }
    if (p.target > 0) written.insert(p.target);
  }
  for (const EffectPass& p : e.passes)
    if (p.target > 0 && !read.count(p.target))
      report.warning(p.line, 0, 0,
                     "effect " + std::to_string(e.id) + " (" + e.name + ") draws into FBO " +
                         std::to_string(p.target) +
                         ", which no pass reads: this pass does not show");
  if (!effects) return;
  for (const EffectPass& p : e.passes) {
    const ShaderProgram* program = effects->program(static_cast<size_t>(p.shader));
    if (!program) continue;
    std::set<size_t> sampled;
    for (const UniformBinding& u : program->bindings().uniforms) {
      if (!isEffectMeaning(u.role) || !isSamplerShape(meaningOf(u.role).shape)) continue;
      const std::optional<size_t> at = effectInputPosition(u.role, u.index, p.inputs);
      if (!at) {
        report.warning(p.line, 0, 0,
                       "sampler '" + u.input.name + "' of " +
                           shaderName(scene.effectShaders[static_cast<size_t>(p.shader)]) +
                           " reads " + meaningName(u.role, u.index) +
                           ", which this pass does not give: it reads black");
        continue;
      }
      for (int k = 0; k < std::max(u.input.size, 1); ++k)
        sampled.insert(*at + static_cast<size_t>(k));
    }
    // The numbers its shader reads: OtherData[0] for the step, EFFECT_DATA k, and depth of
    // field's four after it when there are five.
    int used = -1;
    for (const UniformBinding& u : program->bindings().uniforms) {
      if (u.role == UniformRole::EffectStep) used = std::max(used, 0);
      if (u.role == UniformRole::EffectData)
        used = std::max(used, u.index + std::max(u.input.size, 1) - 1);
      if (p.data.size() >= 5 &&
          (u.role == UniformRole::EffectNear || u.role == UniformRole::EffectFar ||
           u.role == UniformRole::EffectFade || u.role == UniformRole::EffectClarity))
        used = std::max(used, 4);
    }
    if (static_cast<int>(p.data.size()) > used + 1 && !(p.data.size() == 1 && p.data[0] == 0.0f))
      report.warning(p.line, 0, 0,
                     "OtherData gives " + std::to_string(p.data.size()) + " number" +
                         (p.data.size() == 1 ? "" : "s") + "; " +
                         shaderName(scene.effectShaders[static_cast<size_t>(p.shader)]) +
                         (used < 0 ? " reads none of it: it does nothing"
                                   : " reads the first " + std::to_string(used + 1) +
                                         ": the rest do nothing"));
    for (size_t i = 0; i < kPassInputs; ++i)
      if (p.inputs[i].kind != InputKind::None && !sampled.count(i))
        report.warning(p.line, 0, 0,
                       "input " + std::to_string(i) + " (" + inputName(p.inputs[i]) +
                           ") of this pass is read by no sampler of its shader");
  }
}

}  // namespace

std::string summarizeEffects(const Scene& scene, const PostEffects* effects, Diagnostics& out) {
  std::string text;
  const std::string em = scene.emPath.empty() ? std::string() : scene.emPath.string();
  SourceReporter report(out, em, {});
  std::string engine;
  for (const PostEffect& e : scene.effects) {
    if (e.engine) {
      engine += (engine.empty() ? "" : ", ") + e.name + " (" + std::to_string(e.passes.size()) +
                (e.passes.size() == 1 ? " pass)" : " passes)");
      continue;
    }
    text += "  effect " + std::to_string(e.id) + " " + (e.name.empty() ? "(no name)" : e.name) +
            ": " + std::to_string(e.passes.size()) + " pass" + (e.passes.size() == 1 ? "" : "es") +
            (effects && !effects->drawable(e)
                 ? " (not drawable: a shader did not build)"
                 : "") +
            "\n";
    for (const EffectPass& p : e.passes) {
      text += "    " + (p.name.empty() ? std::string("(no name)") : p.name) + ": shader " +
              std::to_string(scene.effectShaders[static_cast<size_t>(p.shader)].head.id) + " (" +
              shaderName(scene.effectShaders[static_cast<size_t>(p.shader)]) + "), inputs " +
              inputName(p.inputs[0]) + " " + inputName(p.inputs[1]) + " " +
              inputName(p.inputs[2]) + " -> " +
              (p.target == 0 ? std::string("screen") : "FBO " + std::to_string(p.target)) +
              ", data " + numbers(p.data) + "\n";
    }
    warnUnseen(scene, e, effects, report);
  }
  std::string head = em.empty() ? "effects: no EM.txt" : "effects of " + em;
  if (!em.empty()) {
    size_t fbos = 0;
    for (const PostEffect& e : scene.effects)
      if (!e.engine) fbos = std::max(fbos, e.divisors.size());
    head += " (" + std::to_string(fbos) + " FBOs)";
  }
  text = head + ":\n" + text;
  text += "  the engine's: " + (engine.empty() ? std::string("none") : engine) + "\n";
  if (effects)
    for (size_t i = 0; i < scene.effectShaders.size(); ++i) {
      const Shader& s = scene.effectShaders[i];
      const ShaderProgram* program = effects->program(i);
      if (!program) continue;
      bool engineShader = true;
      for (const PostEffect& e : scene.effects)
        for (const EffectPass& p : e.passes)
          if (!e.engine && p.shader == static_cast<int>(i)) engineShader = false;
      if (engineShader) continue;
      text += bindingTable("effect shader " + std::to_string(s.head.id) + " (" + shaderName(s) + ")",
                           program->bindings());
    }
  return text;
}

}  // namespace phong
