// The scenes of the frame-time benchmarks (render_bench.cpp, render_count.cpp): the bundled
// default scene, lit or unlit, its sphere alone, large in the frame, under n point lights, and
// the many lights gallery scene's floor and objects under 4 unranged or n ranged lights.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace phong_bench {

constexpr int kWidth = 960, kHeight = 720;
inline const std::filesystem::path kSource = PHONG_SOURCE_DIR;

inline phong::Scene loadBundled(const char* name) {
  phong::LoadOptions o;
  o.sm = kSource / "scenes" / name / "SM.txt";
  o.engineShaders = kSource / "shaders";
  phong::Diagnostics d;
  std::optional<phong::Scene> s = phong::loadScene(o, d);
  if (!s) {
    std::cerr << phong::format(d);
    std::exit(1);
  }
  return std::move(*s);
}

inline phong::Scene defaultScene() { return loadBundled("tarea10"); }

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

// scenes/lights' floor (24 x 24) and nine objects, every object listing every light: with
// `ranged` false, 4 point lights without RANGE high above; else `lights` moving point lights with
// a RANGE sized so that a point of the floor is reached by about 4 of them (their footprints
// cover the floor 4 times over), at half their range above it.
inline phong::Scene lanternsWith(int lights, bool ranged) {
  phong::Scene s = loadBundled("lights");
  s.lights.clear();
  const float floorArea = 24.0f * 24.0f;
  const float range = std::sqrt(4.0f * floorArea / (3.14159265f * 0.75f * float(lights)));
  for (int i = 0; i < lights; ++i) {
    phong::Light l;
    l.id = i;
    l.type = phong::LightType::Point;
    // A fixed scatter (golden-ratio steps) over the floor.
    const float u = std::fmod(0.618034f * float(i), 1.0f), v = (float(i) + 0.5f) / float(lights);
    l.color = glm::vec3(0.4f + 0.6f * u, 0.4f + 0.6f * v, 1.0f - 0.6f * u);
    l.specularColor = l.color;
    if (ranged) {
      l.posDir = {24.0f * u - 12.0f, 0.5f * range, 24.0f * v - 12.0f};
      l.range = range;
      l.motion = phong::Motion::Circle;
      l.radius = 0.5f * range;
      l.speed = 30.0f;
    } else {
      l.posDir = {float(i % 2) * 12.0f - 6.0f, 8.0f, float(i / 2) * 12.0f - 6.0f};
      l.color *= 0.3f;
      l.specularColor = l.color;
    }
    s.lights.push_back(l);
  }
  for (phong::Object& o : s.objects) {
    o.lights.clear();
    for (int i = 0; i < lights; ++i) o.lights.push_back(i);
  }
  return s;
}

}  // namespace phong_bench
