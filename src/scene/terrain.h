// Height maps: a flat grid mesh displaced by a height map, with its normals, tangents and
// binormals recomputed from the displaced surface.
//
// Conventions (in the terms of docs/FORMATS.md, "Height maps" and "TGA images"):
// - Sampling: bilinear at each vertex's uv, clamped to [0, 1]; the height map's sample (col, row)
//   sits at uv (col / (n - 1), row / (n - 1)), so its corners are the grid's corners. Row 0 is
//   v = 0, the bottom row as the TGA loader gives the rows (bottom-up, as OpenGL reads a texture):
//   a height map lies on the grid the way a texture of the same picture would.
// - A RAW height map (#Height Map) is read as an image exported top-down (its first row is the
//   picture's top row, v = 1), and flipped on load to the same bottom-up order. The corpus holds
//   the same course height map twice, as Nhan1989's heightmap.raw and as Game-GL's heightmap.tga;
//   the two agree only read this way.
// - Height = value / 255 * HEIGHT_SCALE, in the model's own units (the object's SCALE applies
//   after), along the grid's normal (+Y for the usual terrain lying in XZ).
// - HEIGHT_SCALE is the object's specific parameter (NUM_SPECIFIC_PARAMETER ... HEIGHT_SCALE s);
//   without one it is 10% of the larger side of the grid (its X and Z extents for a grid in XZ):
//   a 0..255 map then makes hills at most a tenth as high as the terrain is wide.
// - Normals from central differences of the sampled height, one grid cell either way (one-sided
//   at the border): tgt = d pos / du, binorm = d pos / dv (normalised, as the NFG files have
//   them), norm = their cross product, turned to the side the mesh's own normals face.
#pragma once

#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "formats/diagnostics.h"
#include "formats/nfg.h"
#include "scene/scene.h"

namespace phong {

// The default HEIGHT_SCALE as a share of the grid's larger side.
inline constexpr float kDefaultHeightScaleShare = 0.1f;

// The height map's value at uv (clamped to [0, 1]), bilinear, as 0..1 (value / 255).
float sampleHeight(const HeightMap& map, glm::vec2 uv);

// 10% of the larger side of the mesh's grid (its bounding rectangle in the grid's plane).
float defaultHeightScale(const NfgMesh& mesh);

struct Displacement {
  NfgMesh mesh;
  std::string warning;  // set when the mesh was displaced but is not the flat grid expected
};

// `flat` displaced by `map` times `heightScale`, or nothing (with `why`) when its uv coordinates
// do not span a grid (all on a line, or no vertices).
std::optional<Displacement> displaceGrid(const NfgMesh& flat, const HeightMap& map,
                                         float heightScale, std::string& why);

// A height map given as a model (RM.txt: `FILE h.raw`, then optional `SCALE s`, `OFFSET o`):
// an n x n grid of vertices one unit apart, centred on the origin in XZ, sample (col, row) at
// x = col - (n - 1) / 2, z = (n - 1) / 2 - row (row 0, v = 0, at +Z), uv (col, row) / (n - 1),
// y = byte * scale + offset; normals, tangents and binormals as displaceGrid makes them.
NfgMesh terrainFromHeights(const HeightMap& map, float scale, float offset);

// SCALE when a height map model gives none: the same 10% of the grid's side as HEIGHT_SCALE's
// default, per byte value (a 0..255 map then rises a tenth of the width).
float defaultHeightMapScale(const HeightMap& map);

// Gives every object with a height map (its own HEIGHTMAP id, or else its model's TERRAIN_FILE
// map) a displaced copy of its model as a model of its own, appended to scene.models; objects
// that share a model, a map and a HEIGHT_SCALE share the copy, and the undisplaced model stays
// for the objects without a height map. Problems go to `sm` at the object's ID line: a model
// whose uv coordinates span no grid is left flat with a warning.
void applyHeightMaps(Scene& scene, SourceReporter& sm);

}  // namespace phong
