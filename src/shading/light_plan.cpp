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
  if (!mayCluster || static_cast<int>(valid.size()) <= kSpecialisedLights) {
    plan.uniformLights = std::move(valid);
    return plan;
  }
  plan.path = LightPath::Clustered;
  for (int l : valid) {
    const bool compiledIn = !isRanged(lights[static_cast<size_t>(l)]) &&
                            static_cast<int>(plan.uniformLights.size()) < kSpecialisedLights;
    (compiledIn ? plan.uniformLights : plan.clusteredLights).push_back(l);
  }
  std::sort(plan.clusteredLights.begin(), plan.clusteredLights.end());
  plan.clusteredLights.erase(std::unique(plan.clusteredLights.begin(), plan.clusteredLights.end()),
                             plan.clusteredLights.end());
  return plan;
}

std::string describe(const LightPlan& plan) {
  if (plan.path == LightPath::Specialised)
    return "specialised: " + std::to_string(plan.uniformLights.size()) + " compiled in";
  return "clustered: " + std::to_string(plan.clusteredLights.size()) + " looked up per pixel, " +
         std::to_string(plan.uniformLights.size()) + " compiled in";
}

}  // namespace phong
