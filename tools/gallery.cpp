// The gallery scenes' meshes and textures (scenes/spot, fog, sky, glass, fire, normalmap, lights,
// shadows, and the materials of scenes/tarea10; for lights its SM.txt too): a sky cube map drawn
// from each texel's direction, a brick wall's colour and tangent-space normal map, the fire's
// colour, displacement and mask, a vase for car paint, a sign's boards, quads and a floor.
// Deterministic, like the rest of the tool.

#include "gallery.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "asset_kit.h"
#include "shading/shading.h"

namespace phong::assets {

namespace {

// ---------------------------------------------------------------------------------------------
// Noise that does not tile: value noise on an unbounded lattice, for the sky's clouds.

double valueNoise(double x, double y, uint32_t seed) {
  const double fx0 = std::floor(x), fy0 = std::floor(y);
  const int x0 = static_cast<int>(fx0), y0 = static_cast<int>(fy0);
  const double fx = smooth(x - fx0), fy = smooth(y - fy0);
  auto at = [&](int i, int j) {
    return hash01(static_cast<uint32_t>(i) + seed * 7919u,
                  static_cast<uint32_t>(j) + seed * 104729u);
  };
  return mix(mix(at(x0, y0), at(x0 + 1, y0), fx), mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), fx), fy);
}

// Octaves of valueNoise, each twice as fine, half as strong and turned (so that the lattices do
// not line up); about 0..1.
double fbm(double x, double y, int octaves, uint32_t seed) {
  double sum = 0.0, amplitude = 0.5, total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * valueNoise(x, y, seed + static_cast<uint32_t>(o));
    total += amplitude;
    amplitude *= 0.5;
    const double nx = 1.6 * x + 1.2 * y, ny = -1.2 * x + 1.6 * y;
    x = nx;
    y = ny;
  }
  return sum / total;
}

// ---------------------------------------------------------------------------------------------
// The sky cube map

constexpr int kSkyFace = 256;

// Where the sun stands: the opposite of the direction the scenes' sun light travels (tarea10's
// POS/DIR 0.3, -1.0, -0.4), so that lit sides and the sun in reflections agree.
const dvec3 kSunDir = glm::normalize(dvec3(-0.3, 1.0, 0.4));

// The sky along unit direction d (world space, Y up): a blue gradient to a pale horizon, soft
// clouds thinning towards the horizon, a sun with its glow, and below the horizon darker fields
// that fade into a haze at the horizon.
dvec3 skyColour(dvec3 d) {
  const double e = d.y;  // sine of the elevation
  const double sun = glm::dot(d, kSunDir);
  if (e < 0.0) {
    // Fields on the ground plane (the direction projected onto it), in two greens and a brown,
    // darker straight down, fading into the haze at the horizon.
    const double k = 2.0 / (-e + 0.05);
    const double fields = fbm(d.x * k, d.z * k, 3, 131u);
    dvec3 ground = mix(rgb(92, 112, 64), rgb(128, 118, 80), smoothstep(0.35, 0.65, fields));
    ground = mix(ground, rgb(66, 84, 52), smoothstep(0.55, 0.75, fbm(d.x * k, d.z * k, 2, 137u)));
    ground *= mix(1.0, 0.7, -e);
    return mix(rgb(172, 180, 178), ground, smoothstep(0.0, 0.12, -e));
  }
  const dvec3 horizon = rgb(206, 220, 234), zenith = rgb(52, 104, 188);
  dvec3 c = mix(horizon, zenith, std::pow(e, 0.55));
  const double glow =
      0.28 * std::pow(std::max(sun, 0.0), 10.0) + 0.45 * std::pow(std::max(sun, 0.0), 300.0);
  c += glow * rgb(255, 232, 190);
  // Clouds on a layer above: the direction projected onto a plane, so they shrink with distance.
  const double k = 1.4 / (e + 0.1);
  const double qx = d.x * k, qz = d.z * k;
  const double density = fbm(qx, qz, 5, 101u);
  const double cover = smoothstep(0.5, 0.74, density) * smoothstep(0.02, 0.22, e);
  // Brighter where the cloud thins towards the sun, greyer in its thick parts.
  const double sx = kSunDir.x * 0.25, sz = kSunDir.z * 0.25;
  const double lit = clamp01(0.62 + 2.2 * (density - fbm(qx + sx, qz + sz, 5, 101u)));
  const dvec3 cloud =
      mix(rgb(150, 160, 178), rgb(252, 250, 246), lit) + 0.6 * glow * rgb(255, 232, 190);
  c = mix(c, cloud, 0.92 * cover);
  // The sun's disc, about 1.5 degrees across, over the clouds.
  const double disc = smoothstep(std::cos(0.016), std::cos(0.011), sun);
  return mix(c, rgb(255, 252, 240), disc);
}

// Each texel painted from its centre's direction by OpenGL's cube map rules (cubeDirection, in
// src/shading); y counts from a face's first row in memory, the one OpenGL puts at t = 0. The
// engine uploads each face's rows as they are and samples with the world direction.
std::array<Image, 6> skyFaces() {
  auto centre = [](int i) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(kSkyFace); };
  std::array<Image, 6> faces;
  for (int f = 0; f < 6; ++f)
    faces[static_cast<size_t>(f)] = paint(kSkyFace, kSkyFace, [&centre, f](int x, int y) {
      return skyColour(glm::normalize(dvec3(phong::cubeDirection(f, {centre(x), centre(y)}))));
    });
  return faces;
}

// The six faces in one 4 x 3 cross, cells as in docs/FORMATS.md ((column, row), rows counted
// from the bottom as loaded): +X (2,1), -X (0,1), +Y (1,0), -Y (1,2), +Z (1,1), -Z (3,1); the six
// unused cells black.
Image skyCross(const std::array<Image, 6>& faces) {
  constexpr int kCells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  constexpr int s = kSkyFace;
  Image cross;
  cross.width = 4 * s;
  cross.height = 3 * s;
  cross.channels = 3;
  cross.pixels.assign(static_cast<size_t>(cross.width) * static_cast<size_t>(cross.height) * 3, 0);
  const size_t rowBytes = static_cast<size_t>(s) * 3;
  for (int f = 0; f < 6; ++f)
    for (int y = 0; y < s; ++y) {
      const size_t at =
          (static_cast<size_t>(kCells[f][1] * s + y) * static_cast<size_t>(cross.width) +
           static_cast<size_t>(kCells[f][0] * s)) *
          3;
      std::memcpy(cross.pixels.data() + at,
                  faces[static_cast<size_t>(f)].pixels.data() + static_cast<size_t>(y) * rowBytes,
                  rowBytes);
    }
  return cross;
}

constexpr const char* kFaceNames[6] = {"sky_px.tga", "sky_nx.tga", "sky_py.tga",
                                       "sky_ny.tga", "sky_pz.tga", "sky_nz.tga"};

void writeSkyFaces(const fs::path& dir) {
  const std::array<Image, 6> faces = skyFaces();
  for (size_t f = 0; f < 6; ++f) writeImage(dir, kFaceNames[f], faces[f], true);
}

// ---------------------------------------------------------------------------------------------
// Bricks with bevelled edges: a colour texture and the tangent-space normal map of the same
// height field (256 x 256, 4 x 8 bricks of 64 x 32 px, every other course shifted half a brick).

constexpr int kBrickW = 64, kBrickH = 32;
constexpr double kJoint = 2.5;  // half the mortar joint, px
constexpr double kBevel = 5.0;  // px from a brick's edge to its flat face

struct BrickSample {
  double edge;  // px inside the brick (< 0: in the mortar)
  int column, course;
};

BrickSample brickAt(int x, int y) {
  const int course = wrap(y, kSize) / kBrickH;
  const int xs = wrap(x + (course % 2) * (kBrickW / 2), kSize);
  const double lx = (xs % kBrickW) + 0.5, ly = (wrap(y, kSize) % kBrickH) + 0.5;
  const double ex = std::min(lx, kBrickW - lx) - kJoint, ey = std::min(ly, kBrickH - ly) - kJoint;
  return {std::min(ex, ey), xs / kBrickW, course};
}

// Height 0..1: the mortar low and gritty, each brick's face high with a rounded bevel and a
// pitted grain.
double brickHeight(int x, int y) {
  const BrickSample b = brickAt(x, y);
  const double s = double(wrap(x, kSize)) / kSize, t = double(wrap(y, kSize)) / kSize;
  const double grit = tiledNoise(s, t, 64, 211u);
  if (b.edge < 0.0) return 0.12 + 0.08 * grit;
  const double bevel = std::sin(0.5 * kPi * clamp01(b.edge / kBevel));
  const double grain = tiledFbm(s, t, 16, 3, 223u);
  return 0.35 + 0.55 * bevel + 0.1 * grain * bevel;
}

Image bricksColour() {
  return paint(kSize, kSize, [](int x, int y) {
    const BrickSample b = brickAt(x, y);
    const double s = double(x) / kSize, t = double(y) / kSize;
    if (b.edge < 0.0) return rgb(178, 172, 160) * (0.9 + 0.15 * tiledNoise(s, t, 64, 211u));
    const uint32_t c = static_cast<uint32_t>(b.column), r = static_cast<uint32_t>(b.course);
    const dvec3 tone = mix(rgb(156, 70, 46), rgb(122, 70, 54), hash01(r + 31u, c + 7u));
    const double grain = tiledFbm(s, t, 16, 3, 223u);
    // Darker in the grain's pits and towards the bevel's foot.
    const double shade = mix(0.82, 1.0, clamp01(b.edge / kBevel)) * (0.82 + 0.3 * grain);
    return tone * mix(0.88, 1.1, hash01(c, r)) * shade;
  });
}

// Tangent space: x along u (the texture's columns), y along v (its rows, bottom-up), z out of the
// surface; rgb = n * 0.5 + 0.5. Normals from central differences of the height, wrapped.
Image bricksNormalMap() {
  constexpr double kStrength = 3.0;  // height units per px of slope
  std::vector<double> h(static_cast<size_t>(kSize * kSize));
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) h[static_cast<size_t>(y * kSize + x)] = brickHeight(x, y);
  auto at = [&h](int x, int y) {
    return h[static_cast<size_t>(wrap(y, kSize) * kSize + wrap(x, kSize))];
  };
  return paint(kSize, kSize, [&at](int x, int y) {
    const double dx = 0.5 * (at(x + 1, y) - at(x - 1, y)), dy = 0.5 * (at(x, y + 1) - at(x, y - 1));
    const dvec3 n = glm::normalize(dvec3(-kStrength * dx, -kStrength * dy, 1.0));
    return n * 0.5 + 0.5;
  });
}

// ---------------------------------------------------------------------------------------------
// Fire (the fire shader: u_texture0 colour, u_texture1 displacement, u_texture2 mask)

constexpr int kFireSize = 128;

// The flame's colour: white-yellow at the base through orange to a dark red, its alpha fading
// out towards the top. v = 0 is the base. Clamped (CLAMP), so it need not tile.
Image fireColour() {
  return paintRgba(kFireSize, kFireSize, [](int x, int y) {
    const double u = (x + 0.5) / kFireSize, v = (y + 0.5) / kFireSize;
    const double across = 2.0 * std::fabs(u - 0.5);
    const double streaks = tiledFbm(u, 0.5 * v, 8, 3, 307u);
    const double heat =
        std::pow(1.0 - v, 1.1) * (1.0 - 0.45 * across * across) * (0.75 + 0.45 * streaks);
    struct Stop {
      double at;
      dvec3 c;
    };
    static const Stop kRamp[] = {{0.0, rgb(110, 12, 0)},
                                 {0.3, rgb(214, 58, 6)},
                                 {0.55, rgb(255, 132, 20)},
                                 {0.8, rgb(255, 210, 90)},
                                 {1.0, rgb(255, 246, 210)}};
    dvec3 c = kRamp[0].c;
    for (size_t i = 1; i < std::size(kRamp); ++i)
      if (heat > kRamp[i - 1].at)
        c = mix(kRamp[i - 1].c, kRamp[i].c,
                clamp01((heat - kRamp[i - 1].at) / (kRamp[i].at - kRamp[i - 1].at)));
    return glm::dvec4(c, smoothstep(0.02, 0.35, heat));
  });
}

// The displacement: two independent tiling noises in r and g (b unused, mid grey), scrolled
// along v by the shader (REPEAT).
Image fireDisplacement() {
  return paint(kFireSize, kFireSize, [](int x, int y) {
    const double s = double(x) / kFireSize, t = double(y) / kFireSize;
    return dvec3(tiledFbm(s, t, 4, 4, 401u), tiledFbm(s, t, 4, 4, 409u), 0.5);
  });
}

// The mask: a flame's outline, round at the base and pointed at the tip, with a soft edge; the
// same value in r, g, b and a (the shader reads r).
Image fireMask() {
  return paintRgba(kFireSize, kFireSize, [](int x, int y) {
    const double u = (x + 0.5) / kFireSize, v = (y + 0.5) / kFireSize;
    const double t = (v - 0.03) / 0.95;
    if (t <= 0.0 || t >= 1.0) return glm::dvec4(0.0);
    // Half-width: t^0.35 (1 - t)^0.9 peaks near t = 0.28; scaled so that it peaks at 0.4.
    const double w = 0.4 * std::pow(t, 0.35) * std::pow(1.0 - t, 0.9) / 0.4765;
    const double m = smoothstep(w, 0.5 * w, std::fabs(u - 0.5)) * smoothstep(0.0, 0.06, t);
    return glm::dvec4(m, m, m, m);
  });
}

// ---------------------------------------------------------------------------------------------
// Other textures

// An 8 x 8 texture of one colour: a plastic or painted object's base colour.
Image solid(int r, int g, int b) {
  return paint(8, 8, [=](int, int) { return rgb(r, g, b); });
}

// Grey stone floor tiles: 2 x 2 tiles of 128 px, two tones, dark joints, a soft bevel.
Image floorTiles(dvec3 light, dvec3 dark, dvec3 joint) {
  constexpr int kTile = 128, kJointPx = 3, kBevelPx = 10;
  return paint(kSize, kSize, [=](int x, int y) {
    const int tx = x % kTile, ty = y % kTile;
    const int edge = std::min(std::min(tx, kTile - 1 - tx), std::min(ty, kTile - 1 - ty));
    if (edge < kJointPx) return joint;
    const dvec3 stone = ((x / kTile) + (y / kTile)) % 2 == 1 ? dark : light;
    return stone * mix(0.86, 1.0, clamp01(double(edge - kJointPx) / kBevelPx));
  });
}

// Bark for the fire's logs: dark brown ridges along v, 128 x 128, tiling.
Image barkTexture() {
  return paint(kFireSize, kFireSize, [](int x, int y) {
    const double s = double(x) / kFireSize, t = double(y) / kFireSize;
    const double ridges = tiledNoise(s, t, 16, 2, 503u);
    const double fine = tiledNoise(s, t, 64, 8, 509u);
    return mix(rgb(40, 26, 16), rgb(104, 72, 44), smoothstep(0.25, 0.8, ridges)) *
           (0.85 + 0.3 * fine);
  });
}

// ---------------------------------------------------------------------------------------------
// Meshes

// The square [-1, 1]^2 in XY facing +Z, uv 0..1 (u along +X, v along +Y): a wall, a fire.
NfgMesh quadMesh() {
  NfgMesh mesh;
  addGrid(mesh, 1, 1, [](double u, double v) {
    return vertex(dvec3(2.0 * u - 1.0, 2.0 * v - 1.0, 0.0), dvec3(0, 0, 1), dvec3(1, 0, 0),
                  dvec3(0, 1, 0), dvec2(u, v));
  });
  return mesh;
}

// The square [-1, 1]^2 in XZ facing up, uv 0..1, v growing towards -Z: a floor (SCALE sizes it,
// TILING_FACTOR repeats its texture). Lighting is per fragment: two triangles are enough.
NfgMesh floorMesh() {
  NfgMesh mesh;
  addGrid(mesh, 1, 1, [](double u, double v) {
    return vertex(dvec3(2.0 * u - 1.0, 0.0, 1.0 - 2.0 * v), dvec3(0, 1, 0), dvec3(1, 0, 0),
                  dvec3(0, 0, -1), dvec2(u, v));
  });
  return mesh;
}

// A point of the vase's profile: radius r at height y, and their derivatives along the profile.
struct ProfilePoint {
  double r, y, dr, dy;
};

// Catmull-Rom through the vase's outline, t in [0, 1] from the centre of its foot to the top of
// its knob: a foot, a round belly, a narrow neck, a flared lip closed by a rounded lid.
ProfilePoint vaseProfile(double t) {
  static constexpr double kPoints[][2] = {
      {0.0, 0.0},  {0.3, 0.0},   {0.36, 0.04}, {0.34, 0.12}, {0.55, 0.35},
      {0.74, 0.7}, {0.68, 1.05}, {0.42, 1.38}, {0.26, 1.62}, {0.28, 1.8},
      {0.4, 1.92}, {0.34, 1.98}, {0.16, 2.03}, {0.08, 2.1},  {0.0, 2.12},
  };
  constexpr int n = static_cast<int>(std::size(kPoints));
  const double x = clamp01(t) * (n - 1);
  const int i = std::min(static_cast<int>(x), n - 2);
  const double f = x - i;
  auto p = [&](int k, int c) { return kPoints[std::clamp(k, 0, n - 1)][c]; };
  ProfilePoint out{};
  for (int c = 0; c < 2; ++c) {
    const double p0 = p(i - 1, c), p1 = p(i, c), p2 = p(i + 1, c), p3 = p(i + 2, c);
    const double a = -0.5 * p0 + 1.5 * p1 - 1.5 * p2 + 0.5 * p3;
    const double b = p0 - 2.5 * p1 + 2.0 * p2 - 0.5 * p3;
    const double cc = -0.5 * p0 + 0.5 * p2;
    const double value = ((a * f + b) * f + cc) * f + p1;
    const double slope = (3.0 * a * f + 2.0 * b) * f + cc;
    (c == 0 ? out.r : out.y) = value;
    (c == 0 ? out.dr : out.dy) = slope;
  }
  return out;
}

// The vase: its profile turned about Y, 40 segments around, 44 along the outline; 2.12 high,
// standing on y = 0. Smooth normals from the profile's slope: reflections flow over it.
NfgMesh vaseMesh() {
  NfgMesh mesh;
  addGrid(mesh, 40, 44, [](double u, double v) {
    const double a = kTwoPi * u;
    const ProfilePoint p = vaseProfile(v);
    const dvec3 around(-std::sin(a), 0.0, -std::cos(a));               // d pos / du
    const dvec3 along(p.dr * std::cos(a), p.dy, -p.dr * std::sin(a));  // d pos / dv
    const dvec3 pos(p.r * std::cos(a), p.y, -p.r * std::sin(a));
    return vertex(pos, glm::cross(around, along), around, along, dvec2(2.0 * u, v));
  });
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// The scenes

struct Dirs {
  fs::path models, textures;
};

Dirs makeDirs(const fs::path& out) {
  Dirs d{out / "models", out / "textures"};
  fs::create_directories(d.models);
  fs::create_directories(d.textures);
  return d;
}

const dvec3 kStoneLight = rgb(196, 194, 188), kStoneDark = rgb(168, 164, 156),
            kStoneJoint = rgb(110, 106, 100);

// A floor and the plastic objects' shapes, the sphere and torus of these tessellations.
void writeFloorAndShapes(const fs::path& models, int sphereAround, int sphereRings,
                         int torusAround, int torusTube) {
  writeMesh(models, "floor.nfg", floorMesh());
  writeMesh(models, "sphere.nfg", sphereMesh(sphereAround, sphereRings));
  writeMesh(models, "cube.nfg", cubeMesh());
  writeMesh(models, "torus.nfg", torusMesh(torusAround, torusTube));
  writeMesh(models, "cylinder.nfg", cylinderMesh());
}

// A spot light's soft cone over a floor and four objects.
void writeSpot(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeFloorAndShapes(d.models, 40, 24, 48, 18);
  writeImage(d.textures, "floor.tga", floorTiles(kStoneLight, kStoneDark, kStoneJoint), true);
  writeImage(d.textures, "red.tga", solid(200, 40, 36), true);
  writeImage(d.textures, "blue.tga", solid(44, 92, 200), true);
  writeImage(d.textures, "yellow.tga", solid(230, 184, 40), true);
  writeImage(d.textures, "white.tga", solid(236, 234, 228), true);
}

// A row of objects along a path, fading into the fog; the backdrop is the fog's colour.
void writeFog(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeMesh(d.models, "floor.nfg", floorMesh());
  writeMesh(d.models, "sphere.nfg", sphereMesh(40, 24));
  writeMesh(d.models, "cylinder.nfg", cylinderMesh());
  writeMesh(d.models, "backdrop.nfg", skyboxMesh());
  writeImage(d.textures, "floor.tga",
             floorTiles(rgb(150, 156, 142), rgb(128, 136, 120), rgb(92, 96, 86)), true);
  writeImage(d.textures, "pillar.tga", solid(214, 208, 196), true);
  writeImage(d.textures, "orange.tga", solid(226, 110, 40), true);
  writeImage(d.textures, "fog.tga", solid(184, 192, 200), true);  // the SM.txt's FOG_COLOR
}

// A sky box (six face files), a mirror ball and a car-paint vase on a stone floor.
void writeSky(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeMesh(d.models, "skybox.nfg", skyboxMesh());
  writeMesh(d.models, "floor.nfg", floorMesh());
  writeMesh(d.models, "sphere.nfg", sphereMesh());
  writeMesh(d.models, "vase.nfg", vaseMesh());
  writeSkyFaces(d.textures);
  writeImage(d.textures, "floor.tga", floorTiles(kStoneLight, kStoneDark, kStoneJoint), true);
  writeImage(d.textures, "paint.tga", solid(196, 16, 26), true);
}

// Glass and water under the sky (one cross image): a glass ball over a lake, stones in it.
void writeGlass(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeMesh(d.models, "skybox.nfg", skyboxMesh());
  writeMesh(d.models, "water.nfg", floorMesh());
  writeMesh(d.models, "sphere.nfg", sphereMesh());
  writeMesh(d.models, "cube.nfg", cubeMesh());
  writeMesh(d.models, "cylinder.nfg", cylinderMesh());
  writeImage(d.textures, "sky_cross.tga", skyCross(skyFaces()), true);
  writeImage(d.textures, "stone.tga", floorTiles(kStoneLight, kStoneDark, kStoneJoint), true);
  writeImage(d.textures, "yellow.tga", solid(230, 184, 40), true);
}

// A fire on logs before a dark brick wall, lit by its own warm light.
void writeFire(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeMesh(d.models, "quad.nfg", quadMesh());
  writeMesh(d.models, "floor.nfg", floorMesh());
  writeMesh(d.models, "log.nfg", cylinderMesh());
  writeImage(d.textures, "fire.tga", fireColour(), false);
  writeImage(d.textures, "fire_displacement.tga", fireDisplacement(), false);
  writeImage(d.textures, "fire_mask.tga", fireMask(), true);
  writeImage(d.textures, "bricks.tga", bricksColour(), false);
  writeImage(d.textures, "bricks_normal.tga", bricksNormalMap(), false);
  writeImage(d.textures, "floor.tga", floorTiles(rgb(96, 92, 88), rgb(84, 80, 76), rgb(50, 48, 46)),
             true);
  writeImage(d.textures, "bark.tga", barkTexture(), false);
}

// A normal-mapped brick wall and block under a moving point light.
void writeNormalMap(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeMesh(d.models, "wall.nfg", quadMesh());
  writeMesh(d.models, "cube.nfg", cubeMesh());
  writeMesh(d.models, "floor.nfg", floorMesh());
  writeImage(d.textures, "bricks.tga", bricksColour(), false);
  writeImage(d.textures, "bricks_normal.tga", bricksNormalMap(), false);
  writeImage(d.textures, "floor.tga", floorTiles(kStoneLight, kStoneDark, kStoneJoint), true);
}

// A sign's boards: four horizontal planks of painted wood, dark gaps between them, a grain along
// u; 128 x 128, clamped (one sign, no tiling needed).
Image signBoards() {
  return paint(kFireSize, kFireSize, [](int x, int y) {
    constexpr int kBoard = kFireSize / 4;
    const int board = y / kBoard, in = y % kBoard;
    if (in < 2 || in > kBoard - 3) return rgb(58, 40, 26);
    const double s = double(x) / kFireSize, t = double(y) / kFireSize;
    const double grain = tiledNoise(s, t, 4, 32, 601u + static_cast<uint32_t>(board));
    const double shade = hash01(static_cast<uint32_t>(board), 5u);
    const dvec3 tone = mix(rgb(74, 132, 96), rgb(64, 118, 88), shade);
    return tone * (0.86 + 0.22 * grain);
  });
}

// Shadows from three lights (a sun, a spot and a moving point light) over boxes, a column, a ball,
// a ring, a one-sided sign and a brick block on a floor.
void writeShadows(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeFloorAndShapes(d.models, 40, 24, 48, 18);
  writeMesh(d.models, "sign.nfg", quadMesh());
  writeImage(d.textures, "floor.tga", floorTiles(kStoneLight, kStoneDark, kStoneJoint), true);
  writeImage(d.textures, "red.tga", solid(200, 40, 36), true);
  writeImage(d.textures, "blue.tga", solid(44, 92, 200), true);
  writeImage(d.textures, "yellow.tga", solid(230, 184, 40), true);
  writeImage(d.textures, "white.tga", solid(236, 234, 228), true);
  writeImage(d.textures, "sign.tga", signBoards(), false);
  writeImage(d.textures, "bricks.tga", bricksColour(), false);
  writeImage(d.textures, "bricks_normal.tga", bricksNormalMap(), false);
}

// A festival of lanterns: kLanterns small moving lights of many colours over a dark floor and
// nine pale objects, under a faint blue moon. Its SM.txt is written here too: every object lists
// every light, which no one would type.
constexpr int kLanterns = 1200;

// A saturated colour of hue h in [0, 1).
dvec3 hue(double h) {
  const dvec3 k(0.0, 2.0 / 3.0, 1.0 / 3.0);
  dvec3 c;
  for (int i = 0; i < 3; ++i) c[i] = clamp01(std::abs(std::fmod(h + k[i], 1.0) * 6.0 - 3.0) - 1.0);
  return c;
}

std::string lanternsSm() {
  std::string sm =
      "// The many lights gallery scene: " + std::to_string(kLanterns) +
      " small moving lights (RANGE 0.6 to 1.3) of many colours\n"
      "// over a dark floor and nine objects, a faint blue moon above. Written by\n"
      "// tools/gallery.cpp (phong_make_assets lights scenes/lights), as its models and "
      "textures.\n\n";
  auto add = [&sm](const char* format, auto... values) {
    char line[160];
    std::snprintf(line, sizeof line, format, values...);
    sm += line;
  };
  struct Thing {
    int model, texture;
    double x, y, z, scale, yScale, power;
  };
  const Thing things[] = {
      {0, 0, 0.0, 0.0, 0.0, 12.0, 1.0, 24.0},   {1, 1, -4.0, 0.8, -3.0, 0.8, 0.8, 40.0},
      {2, 2, 0.0, 0.6, -4.5, 0.6, 0.6, 24.0},   {3, 3, 4.0, 0.35, -3.0, 0.7, 1.0, 32.0},
      {4, 1, -5.0, 1.05, 1.5, 0.35, 3.0, 16.0},  {1, 2, 0.0, 1.0, 0.0, 1.0, 1.0, 48.0},
      {4, 3, 5.0, 1.05, 1.5, 0.35, 3.0, 16.0},   {2, 1, -2.5, 0.45, 4.0, 0.45, 0.45, 24.0},
      {3, 2, 2.5, 0.3, 4.0, 0.6, 0.85, 32.0},   {1, 3, -7.5, 0.5, -6.5, 0.5, 0.5, 40.0},
  };
  const int lights = kLanterns + 1;
  add("#Objects: %d\n", static_cast<int>(std::size(things)));
  for (size_t i = 0; i < std::size(things); ++i) {
    const Thing& t = things[i];
    add("\nID %d\nMODEL %d\nNUM_TEXTURES 1\nTEXTURE %d\nNUM_CUBE_TEXTURES 0\nSHADER 0\n",
        static_cast<int>(i), t.model, t.texture);
    add("NUM_LIGHTS %d\n", lights);
    for (int l = 0; l < lights; ++l) add("LIGHT %d\n", l);
    add("NUM_SPECIFIC_PARAMETER 1\nSPECULAR_POWER %.1f\n", t.power);
    add("POSITION %.2f, %.2f, %.2f\nROTATION 0.0, %.2f, 0.0\n", t.x, t.y, t.z, 0.4 * double(i));
    add("SCALE %.2f, %.2f, %.2f\nTILING_FACTOR %.1f\n", t.scale, t.scale * t.yScale, t.scale,
        i == 0 ? 12.0 : 1.0);
  }
  add("\n#LIGHTS: %d\nAMBIENTCOLOR 0.55, 0.6, 0.9\nAMBIENTWEIGHT 0.05\n", lights);
  sm += "\n// The moon\nID 0\nPOS/DIR -0.3, -1.0, -0.5\nTYPE DIRECTIONAL\nCOLOR 0.12, 0.14, "
      "0.22\n";
  for (int l = 1; l < lights; ++l) {
    auto at = [l](uint32_t k) { return hash01(static_cast<uint32_t>(l), k); };
    const dvec3 c = hue(at(1)) * mix(0.7, 1.0, at(2));
    const double speed = mix(15.0, 60.0, at(3)) * (at(4) < 0.5 ? -1.0 : 1.0);
    add("\nID %d\nPOS/DIR %.3f, %.3f, %.3f\nTYPE POINT\nCOLOR %.3f, %.3f, %.3f\nRANGE %.3f\n", l,
        mix(-11.5, 11.5, at(5)), mix(0.15, 1.4, at(6)), mix(-11.5, 11.5, at(7)), c.x, c.y, c.z,
        mix(0.6, 1.3, at(8)));
    add("MOVING CIRCLE\nRADIUS %.2f\nSPEED %.1f\n", mix(0.3, 2.0, at(9)), speed);
  }
  sm += "\n#CAMERA\nNEAR 0.1\nFAR 60.0\nFOV 0.9\nSPEED 5.0\nSPEED_ROT 1.0\n"
      "POSITION 0.0, 8.5, 11.0\nTARGET 0.0, 0.0, -2.0\nUP 0.0, 1.0, 0.0\n";
  return sm;
}

void writeLanterns(const fs::path& out) {
  const Dirs d = makeDirs(out);
  writeFloorAndShapes(d.models, 32, 20, 36, 14);
  writeImage(d.textures, "floor.tga", floorTiles(rgb(92, 90, 88), rgb(78, 76, 74), rgb(40, 38, 36)),
             true);
  writeImage(d.textures, "white.tga", solid(236, 234, 228), true);
  writeImage(d.textures, "stone.tga", solid(200, 196, 186), true);
  writeImage(d.textures, "ivory.tga", solid(240, 226, 196), true);
  const std::string sm = lanternsSm();
  writeFile(out / "SM.txt", sm.data(), sm.size());
}

// The materials the default scene adds to the default scene's assets: the sky's six
// faces and the car paint's colour. In a folder of their own (textures/materials/), beside the
// files tests/assets_test.cpp counts.
void writeTarea10Next(const fs::path& out) {
  const fs::path dir = out / "textures" / "materials";
  fs::create_directories(dir);
  writeSkyFaces(dir);
  writeImage(dir, "paint.tga", solid(196, 16, 26), true);
}

}  // namespace

bool writeGalleryScene(std::string_view name, const std::filesystem::path& out) {
  static const std::pair<std::string_view, void (*)(const fs::path&)> kWriters[] = {
      {"spot", writeSpot},
      {"fog", writeFog},
      {"sky", writeSky},
      {"glass", writeGlass},
      {"fire", writeFire},
      {"normalmap", writeNormalMap},
      {"lights", writeLanterns},
      {"shadows", writeShadows},
      {"tarea10-materials", writeTarea10Next},
  };
  for (const auto& [scene, write] : kWriters)
    if (scene == name) {
      write(out);
      return true;
    }
  return false;
}

}  // namespace phong::assets
