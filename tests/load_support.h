// Helpers for tests that write a small scene to a temporary folder and load it.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/writers.h"
#include "scene/scene.h"
#include "support.h"

namespace phong::test {

inline const std::string kPlainShader = "void main() { gl_FragColor = vec4(1.0); }\n";

using Rgb = std::array<uint8_t, 3>;

inline Image solidImage(int w, int h, Rgb c) {
  Image img{w, h, 3, {}};
  for (int i = 0; i < w * h; ++i) img.pixels.insert(img.pixels.end(), c.begin(), c.end());
  return img;
}

// A mesh of `n` vertices (n >= 3) and one triangle.
inline void writeSmallMesh(const std::filesystem::path& p, size_t n = 3) {
  NfgMesh mesh;
  for (size_t i = 0; i < n; ++i) {
    NfgVertex v;
    v.pos = glm::vec3(float(i), float(i % 2), 0.0f);
    v.norm = glm::vec3(0.0f, 0.0f, 1.0f);
    v.uv = glm::vec2(float(i) / float(n), 0.5f);
    mesh.vertices.push_back(v);
  }
  mesh.indices = {0, 1, 2};
  writeFile(p, writeNfg(mesh));
}

struct LoadResult {
  std::optional<Scene> scene;
  Diagnostics diags;
  std::string text() const { return format(diags); }
  // A message of severity `s` whose formatted text holds every one of `words`.
  bool has(Severity s, const std::vector<std::string>& words) const {
    for (const Diagnostic& d : diags.items()) {
      if (d.severity != s) continue;
      bool all = true;
      for (const std::string& w : words) all &= format(d).find(w) != std::string::npos;
      if (all) return true;
    }
    return false;
  }
  size_t count(Severity s) const {
    size_t n = 0;
    for (const Diagnostic& d : diags.items()) n += d.severity == s;
    return n;
  }
};

// Loads `dir`/SM.txt with `dir`/RM.txt.
inline LoadResult loadDir(const std::filesystem::path& dir,
                          std::vector<std::filesystem::path> bases = {}) {
  LoadOptions o;
  o.sm = dir / "SM.txt";
  o.bases = std::move(bases);
  LoadResult r;
  r.scene = loadScene(o, r.diags);
  return r;
}

// The shader files s.vs / s.fs and a 3-vertex mesh m.nfg in `dir`.
inline void writeBasics(const std::filesystem::path& dir) {
  writeSmallMesh(dir / "m.nfg");
  writeFile(dir / "s.vs", kPlainShader);
  writeFile(dir / "s.fs", kPlainShader);
}

}  // namespace phong::test
