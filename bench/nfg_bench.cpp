// parseNfg against tinyobjloader: one 1000 x 1000 grid (a million vertices), as NFG and as OBJ.
#include <benchmark/benchmark.h>
#include <tiny_obj_loader.h>

#include <cmath>
#include <string>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "formats/obj.h"
#include "formats/writers.h"

namespace {

constexpr int kSide = 1000;
constexpr size_t kVertices = size_t{kSide} * kSide;

// A rolling terrain: heights, their normals, tangents along x, binormals along z, uvs.
phong::NfgMesh makeGrid() {
  phong::NfgMesh mesh;
  mesh.vertices.reserve(kVertices);
  for (int z = 0; z < kSide; ++z) {
    for (int x = 0; x < kSide; ++x) {
      const float u = float(x) / float(kSide - 1), v = float(z) / float(kSide - 1);
      const float fx = u * 200.0f - 100.0f, fz = v * 200.0f - 100.0f;
      const float h = 4.0f * std::sin(fx * 0.1f) * std::cos(fz * 0.07f);
      const float dx = 0.4f * std::cos(fx * 0.1f) * std::cos(fz * 0.07f);
      const float dz = -0.28f * std::sin(fx * 0.1f) * std::sin(fz * 0.07f);
      phong::NfgVertex vert;
      vert.pos = {fx, h, fz};
      const float n = std::sqrt(dx * dx + 1.0f + dz * dz);
      vert.norm = {-dx / n, 1.0f / n, -dz / n};
      const float t = std::sqrt(1.0f + dx * dx);
      vert.tgt = {1.0f / t, dx / t, 0.0f};
      const float b = std::sqrt(1.0f + dz * dz);
      vert.binorm = {0.0f, dz / b, 1.0f / b};
      vert.uv = {u, v};
      mesh.vertices.push_back(vert);
    }
  }
  const auto side = static_cast<uint32_t>(kSide);
  mesh.indices.reserve(size_t{kSide - 1} * (kSide - 1) * 6);
  for (uint32_t z = 0; z + 1 < side; ++z) {
    for (uint32_t x = 0; x + 1 < side; ++x) {
      const uint32_t i = z * side + x;
      mesh.indices.insert(mesh.indices.end(), {i, i + side, i + 1, i + 1, i + side, i + side + 1});
    }
  }
  return mesh;
}

struct Inputs {
  std::string nfg;
  std::string obj;
};

const Inputs& inputs() {
  static const Inputs kInputs = [] {
    const phong::NfgMesh mesh = makeGrid();
    return Inputs{phong::writeNfg(mesh), phong::writeObj(mesh)};
  }();
  return kInputs;
}

void report(benchmark::State& state, size_t bytes) {
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(bytes));
  state.SetLabel(std::to_string(bytes / 1000000) + " MB of text");
  state.counters["vertices/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * double(kVertices), benchmark::Counter::kIsRate);
}

void BM_ParseNfg(benchmark::State& state) {
  const std::string& text = inputs().nfg;
  for (auto _ : state) {
    phong::Diagnostics diags;
    phong::NfgMesh mesh = phong::parseNfg(text, "grid.nfg", diags);
    if (mesh.vertices.size() != kVertices) {
      state.SkipWithError(("parseNfg failed: " + phong::format(diags)).c_str());
      break;
    }
    benchmark::DoNotOptimize(mesh.vertices.data());
    benchmark::ClobberMemory();
  }
  report(state, text.size());
}
BENCHMARK(BM_ParseNfg)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_TinyObjLoader(benchmark::State& state) {
  const std::string& text = inputs().obj;
  tinyobj::ObjReaderConfig config;
  config.triangulate = false;  // the faces are triangles already
  config.vertex_color = false;
  for (auto _ : state) {
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, "", config) ||
        reader.GetAttrib().vertices.size() != 3 * kVertices) {
      state.SkipWithError(("tinyobjloader failed: " + reader.Error()).c_str());
      break;
    }
    benchmark::DoNotOptimize(reader.GetAttrib().vertices.data());
    benchmark::ClobberMemory();
  }
  report(state, text.size());
}
BENCHMARK(BM_TinyObjLoader)->Unit(benchmark::kMillisecond)->Iterations(5);

// The scene loader's OBJ path: our checking pass, tinyobjloader, then the NfgMesh with tangents.
void BM_ParseObj(benchmark::State& state) {
  const std::string& text = inputs().obj;
  for (auto _ : state) {
    phong::Diagnostics diags;
    phong::NfgMesh mesh = phong::parseObj(text, "grid.obj", diags);
    if (mesh.vertices.size() != kVertices) {
      state.SkipWithError(("parseObj failed: " + phong::format(diags)).c_str());
      break;
    }
    benchmark::DoNotOptimize(mesh.vertices.data());
    benchmark::ClobberMemory();
  }
  report(state, text.size());
}
BENCHMARK(BM_ParseObj)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
