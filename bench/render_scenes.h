// The scenes of the frame-time benchmarks (render_bench.cpp, render_count.cpp): the bundled
// default scene, lit or unlit, and its sphere alone, large in the frame, under n point lights.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace phong_bench {

constexpr int kWidth = 960, kHeight = 720;
inline const std::filesystem::path kSource = PHONG_SOURCE_DIR;

inline phong::Scene defaultScene() {
  phong::LoadOptions o;
  o.sm = kSource / "scenes/tarea10/SM.txt";
  o.engineShaders = kSource / "shaders";
  phong::Diagnostics d;
  std::optional<phong::Scene> s = phong::loadScene(o, d);
  if (!s) {
    std::cerr << phong::format(d);
    std::exit(1);
  }
  return std::move(*s);
}

// Every object drawn with the bare textured shader instead.
inline void makeUnlit(phong::Scene& s) {
  if (std::string why; !phong::drawUnlit(s, kSource / "shaders", why)) {
    std::cerr << "cannot read the unlit shaders: " << why << "\n";
    std::exit(1);
  }
}

// The default scene's plastic ball (its first object drawn with phong.fs) alone, filling much
// of the frame, with `lights` point lights (0: unlit).
inline phong::Scene sphereWithLights(int lights) {
  phong::Scene s = defaultScene();
  auto ball = std::find_if(s.objects.begin(), s.objects.end(), [&](const phong::Object& o) {
    return s.shaders[static_cast<size_t>(o.shader)].fsPath.ends_with("phong.fs");
  });
  if (ball == s.objects.end()) {
    std::cerr << "the default scene has no object drawn with phong.fs\n";
    std::exit(1);
  }
  phong::Object sphere = *ball;
  sphere.position = {0, 0, 0};
  sphere.scale = glm::vec3(2.0f);
  sphere.lights.clear();
  s.objects = {sphere};
  s.camera.position = {0, 0, 5};
  s.camera.target = {0, 0, 0};
  s.lights.clear();
  for (int i = 0; i < lights; ++i) {
    phong::Light l;
    l.id = i;
    l.type = phong::LightType::Point;
    l.posDir = {float(i % 5) - 2.0f, 3.0f, 4.0f};
    l.color = glm::vec3(0.3f);
    l.specularColor = l.color;
    s.lights.push_back(l);
    s.objects[0].lights.push_back(i);
  }
  if (lights == 0) makeUnlit(s);
  return s;
}

}  // namespace phong_bench
