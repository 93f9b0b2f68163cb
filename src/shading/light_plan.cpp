#include "shading/light_plan.h"

#include <algorithm>

namespace phong {

bool isRanged(const Light& light) {
  return light.type != LightType::Directional && light.range > 0.0f;
}

LightPlan planLights(const Object& o, std::span<const Light> lights, bool mayCluster) {
  LightPlan plan;
  std::vector<int> valid;
  for (int l : o.lights)
    if (l >= 0 && l < static_cast<int>(lights.size())) valid.push_back(l);
  std::vector<bool> shadowed(lights.size(), false);
  if (mayCluster && o.receiveShadow)
    for (int l : valid) {
      if (!lights[static_cast<size_t>(l)].shadow || shadowed[static_cast<size_t>(l)]) continue;
      if (static_cast<int>(plan.shadowedLights.size()) < kMaxShadowedLights) {
        shadowed[static_cast<size_t>(l)] = true;
        plan.shadowedLights.push_back(l);
      } else if (std::find(plan.unshadowedLights.begin(), plan.unshadowedLights.end(), l) ==
                 plan.unshadowedLights.end()) {
        plan.unshadowedLights.push_back(l);
      }
    }
  if (!mayCluster || static_cast<int>(valid.size()) <= kSpecialisedLights) {
    plan.uniformLights = std::move(valid);
    return plan;
  }
  plan.path = LightPath::Clustered;
  // The shadowed lights first, then unranged ones while there is room.
  for (int l : plan.shadowedLights) plan.uniformLights.push_back(l);
  for (int l : valid) {
    if (shadowed[static_cast<size_t>(l)]) continue;
    const bool compiledIn = !isRanged(lights[static_cast<size_t>(l)]) &&
                            static_cast<int>(plan.uniformLights.size()) < kSpecialisedLights;
    (compiledIn ? plan.uniformLights : plan.clusteredLights).push_back(l);
  }
  std::sort(plan.clusteredLights.begin(), plan.clusteredLights.end());
  plan.clusteredLights.erase(std::unique(plan.clusteredLights.begin(), plan.clusteredLights.end()),
                             plan.clusteredLights.end());
  return plan;
}

int courseShadowLight(const Object& o, std::span<const Light> lights) {
  if (!o.receiveShadow) return -1;
  for (int l : o.lights)
    if (l >= 0 && l < static_cast<int>(lights.size()) && lights[static_cast<size_t>(l)].shadow &&
        lights[static_cast<size_t>(l)].type != LightType::Point)
      return l;
  return -1;
}

std::string describe(const LightPlan& plan) {
  std::string out =
      plan.path == LightPath::Specialised
          ? "specialised: " + std::to_string(plan.uniformLights.size()) + " compiled in"
          : "clustered: " + std::to_string(plan.clusteredLights.size()) +
                " looked up per pixel, " + std::to_string(plan.uniformLights.size()) +
                " compiled in";
  if (!plan.shadowedLights.empty())
    out += ", " + std::to_string(plan.shadowedLights.size()) + " with shadows";
  if (!plan.unshadowedLights.empty())
    out += ", " + std::to_string(plan.unshadowedLights.size()) + " without shadow (at most " +
           std::to_string(kMaxShadowedLights) + ")";
  return out;
}

}  // namespace phong
