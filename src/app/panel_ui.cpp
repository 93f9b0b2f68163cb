#include "app/panel_ui.h"

#include <imgui.h>

#include <glm/trigonometric.hpp>
#include <string>

#include "scene/paths.h"

namespace phong {
namespace {

std::string title(const char* kind, int id, const std::string& label) {
  return std::string(kind) + " " + std::to_string(id) + (label.empty() ? "" : " " + label);
}

bool colour(const char* name, glm::vec3& c) { return ImGui::ColorEdit3(name, &c.x); }

bool lightWidgets(Light& l) {
  bool changed = false;
  ImGui::Text("TYPE %s", lightTypeName(l.type));
  // A specular colour equal to the colour stays equal as the colour changes, so the light keeps
  // its signature and no program is compiled while dragging.
  const bool linked = l.specularColor == l.color;
  if (colour("COLOR", l.color)) {
    if (linked) l.specularColor = l.color;
    changed = true;
  }
  changed |= colour("SPECULAR_COLOR", l.specularColor);
  changed |=
      ImGui::DragFloat3(l.type == LightType::Directional ? "DIR" : "POS", &l.posDir.x, 0.05f);
  if (l.motion == Motion::Circle) {
    changed |= ImGui::DragFloat("RADIUS", &l.radius, 0.05f, 0.0f, 1000.0f);
    changed |= ImGui::DragFloat("SPEED (deg/s)", &l.speed, 1.0f);
  }
  if (l.type == LightType::Spot) {
    changed |= ImGui::DragFloat3("SPOT_DIRECTION", &l.spotDirection.x, 0.02f);
    changed |= ImGui::DragFloat("SPOT_INNER (deg)", &l.spotInner, 0.25f, 0.0f, 90.0f);
    changed |= ImGui::DragFloat("SPOT_OUTER (deg)", &l.spotOuter, 0.25f, 0.0f, 90.0f);
  }
  if (l.type != LightType::Directional)
    changed |= ImGui::DragFloat("RANGE (0: infinite)", &l.range, 0.1f, 0.0f, 10000.0f);
  changed |= ImGui::Checkbox("SHADOW", &l.shadow);
  if (l.shadow) {
    // Through the sizes SM.txt takes: 0 the default, then 64, 128 ... 4096.
    int step = 0;
    while (l.shadowSize > 0 && (64 << step) < l.shadowSize && step < 6) ++step;
    if (l.shadowSize > 0) ++step;
    const std::string size = l.shadowSize > 0 ? std::to_string(l.shadowSize) : "default";
    if (ImGui::SliderInt("SHADOW_SIZE", &step, 0, 7, size.c_str(), ImGuiSliderFlags_NoInput)) {
      l.shadowSize = step > 0 ? 64 << (step - 1) : 0;
      changed = true;
    }
    changed |= ImGui::DragFloat("SHADOW_SOFTNESS (texels)", &l.shadowSoftness, 0.05f, 0.0f, 8.0f,
                                "%.2f", ImGuiSliderFlags_AlwaysClamp);
  }
  return changed;
}

bool objectWidgets(Object& o, const Renderer::ReadValues& reads) {
  bool changed = false;
  if (reads.specularPower)
    changed |= ImGui::DragFloat("SPECULAR_POWER", &o.specularPower, 0.25f, 0.0f, 1000.0f);
  if (reads.reflectivity)
    changed |= ImGui::SliderFloat("REFLECTIVITY", &o.reflectivity, 0.0f, 1.0f);
  if (reads.refractionIndex)
    changed |= ImGui::DragFloat("REFRACTION_INDEX", &o.refractionIndex, 0.005f, 0.1f, 5.0f);
  if (reads.fireDmax) changed |= ImGui::DragFloat("FIRE_DMAX", &o.fireDmax, 0.002f, 0.0f, 1.0f);
  if (reads.tiling) changed |= ImGui::DragFloat("TILING_FACTOR", &o.tiling, 0.05f, 0.0f, 1000.0f);
  changed |= ImGui::DragFloat3("POSITION", &o.position.x, 0.05f);
  glm::vec3 degrees = glm::degrees(o.rotation);
  if (ImGui::DragFloat3("ROTATION (deg)", &degrees.x, 0.5f)) {
    o.rotation = glm::radians(degrees);
    changed = true;
  }
  changed |= ImGui::DragFloat3("SCALE", &o.scale.x, 0.01f);
  changed |= ImGui::Checkbox("CAST_SHADOW", &o.castShadow);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("RECEIVE_SHADOW", &o.receiveShadow);
  return changed;
}

// Which post effect is shown (F1, F2...), and the OtherData of each pass of the one shown.
void effectWidgets(std::vector<PostEffect>& effects, PanelActions& actions) {
  if (effects.empty() || !ImGui::CollapsingHeader("Post effects")) return;
  if (ImGui::RadioButton("none (F1)", actions.effect < 0)) {
    actions.effect = -1;
    actions.effectChosen = true;
  }
  for (size_t i = 0; i < effects.size(); ++i) {
    const PostEffect& e = effects[i];
    const std::string label = (e.engine ? e.name + " (the engine's)" : e.name) +
                              (i < 10 ? " (F" + std::to_string(i + 2) + ")" : "");
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::RadioButton(label.c_str(), actions.effect == static_cast<int>(i))) {
      actions.effect = static_cast<int>(i);
      actions.effectChosen = true;
    }
    ImGui::PopID();
  }
  if (actions.effect < 0 || static_cast<size_t>(actions.effect) >= effects.size()) return;
  PostEffect& shown = effects[static_cast<size_t>(actions.effect)];
  for (size_t p = 0; p < shown.passes.size(); ++p) {
    EffectPass& pass = shown.passes[p];
    if (pass.data.empty()) continue;
    ImGui::PushID(static_cast<int>(p));
    const std::string label = std::to_string(p) + " " + pass.name;
    if (pass.data.size() <= 4)
      ImGui::DragScalarN(label.c_str(), ImGuiDataType_Float, pass.data.data(),
                         static_cast<int>(pass.data.size()), 0.01f);
    else
      for (size_t k = 0; k < pass.data.size(); ++k) {
        ImGui::PushID(static_cast<int>(k));
        ImGui::DragFloat((label + " [" + std::to_string(k) + "]").c_str(), &pass.data[k], 0.01f);
        ImGui::PopID();
      }
    ImGui::PopID();
  }
}

}  // namespace

bool scenePanel(Scene& scene, const Renderer& renderer, double& sceneTime, bool unsaved,
                PanelActions& actions) {
  bool changed = false;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 520), ImGuiCond_FirstUseEver);
  ImGui::Begin("Scene (Tab hides)");
  actions.save = ImGui::Button(unsaved ? "Save* (Ctrl+S)" : "Save (Ctrl+S)");
  ImGui::SameLine();
  actions.undo = ImGui::Button("Undo (Ctrl+Z)");
  ImGui::SameLine();
  actions.redo = ImGui::Button("Redo (Ctrl+Y)");
  ImGui::DragScalar("time (s)", ImGuiDataType_Double, &sceneTime, 0.05f, nullptr, nullptr, "%.2f");
  if (ImGui::CollapsingHeader("Ambient", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= colour("AMBIENT COLOR", scene.ambientColor);
    changed |= ImGui::SliderFloat("AMBIENT WEIGHT", &scene.ambientWeight, 0.0f, 1.0f);
  }
  for (Light& l : scene.lights) {
    ImGui::PushID(&l);
    const std::string name = title("Light", l.id, l.label) + " (" + lightTypeName(l.type) + ")";
    if (ImGui::CollapsingHeader(name.c_str())) changed |= lightWidgets(l);
    ImGui::PopID();
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    Object& o = scene.objects[i];
    ImGui::PushID(&o);
    // Named by what it is drawn with: the SM.txt of the course rarely labels its objects.
    const std::string name = title("Object", o.head.id, o.head.label) +
                             (o.type.empty() ? "" : " [" + o.type + "]") + " (" +
                             fileName(scene.models[static_cast<size_t>(o.model)].path) + ", " +
                             fileName(scene.shaders[static_cast<size_t>(o.shader)].fsPath) + ")";
    if (ImGui::CollapsingHeader(name.c_str())) changed |= objectWidgets(o, renderer.readValues(i));
    ImGui::PopID();
  }
  effectWidgets(scene.effects, actions);
  ImGui::End();
  return changed;
}

bool panelHolding() { return ImGui::IsAnyItemActive(); }

bool panelTogglePressed() {
  return !ImGui::GetIO().WantTextInput &&
         ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Tab), false);
}

}  // namespace phong
