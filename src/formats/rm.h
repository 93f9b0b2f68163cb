// RM.txt: the resource list (models, 2D textures, cube textures, shaders, height maps).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formats/diagnostics.h"
#include "formats/keys.h"
#include "formats/record.h"

namespace phong {

// Some dialects keep per-purpose lists (#Terrain, #Skybox, #Fire...) with their own ID spaces.
enum class Purpose { General, Terrain, Skybox, Fire };
const char* purposeName(Purpose p);

enum class Wrap { Repeat, Clamp, Mirror };
enum class Filter {
  Nearest,
  Linear,
  NearestMipmapNearest,
  LinearMipmapNearest,
  NearestMipmapLinear,
  LinearMipmapLinear
};
const char* wrapName(Wrap w);
const char* filterName(Filter f);

struct PathRef {
  std::string path;  // as written
  Place place;
};

struct Sampler {
  Wrap wrap = Wrap::Repeat;
  Filter minFilter = Filter::LinearMipmapLinear;
  Filter magFilter = Filter::Linear;
};

// What every record has: its ID, the label after it, where it starts, which list it is in.
struct RecordHead {
  int id = 0;
  std::string label;
  Place place;
  Purpose purpose = Purpose::General;
};

// A number given on a record line, with where it was written.
struct NumberRef {
  float value = 0.0f;
  Place place;
};

struct ModelDesc {
  RecordHead head;
  PathRef file;
  // TERRAIN_FILE mesh followed by a bare height map path, or a HEIGHTMAP "path" line.
  std::optional<PathRef> heightMap;
  // A FILE that is a .raw height map is a terrain built from it: height = byte * SCALE + OFFSET.
  std::optional<NumberRef> heightScale, heightOffset;
};

struct TextureDesc {
  RecordHead head;
  PathRef file;
  Sampler sampler;
};

enum class CubeLayout {
  Single,      // one FILE: a 4x3 cross image, or a folder holding 0.tga..5.tga
  SixFiles,    // six FILE (or COMPONENT) lines: +X, -X, +Y, -Y, +Z, -Z in the order listed
  NamedFaces,  // RIGHT LEFT TOP BOTTOM FRONT BACK lines
};

struct CubeTextureDesc {
  RecordHead head;
  CubeLayout layout = CubeLayout::Single;
  std::vector<PathRef> files;  // one, or six in +X, -X, +Y, -Y, +Z, -Z order
  Sampler sampler;
};

struct RenderStates {
  bool culling = false;
  bool depthTest = true;
  bool blend = false;
  bool alphaTest = false;
};

// "UNIFORM name MEANING" / "ATTRIBUTE name MEANING": a shader input's meaning, set by hand.
struct BindingLine {
  bool attribute = false;
  std::string name;
  std::string meaning;  // the rest of the line: "WORLD", "TEXTURE 2"
  Place namePlace, meaningPlace;
};

// Reads "UNIFORM name MEANING" or "ATTRIBUTE name MEANING", `args` at its keyword, into `into`;
// false after an error.
bool readBinding(Args& args, std::vector<BindingLine>& into);

struct ShaderDesc {
  RecordHead head;
  PathRef vs;
  PathRef fs;
  bool statesListed = false;
  RenderStates states;
  Place statesPlace;           // the STATES line, or the first state line (line 0: none)
  bool depthTestLine = false;  // a GL_DEPTH_TEST 0|1 line said it either way
  std::vector<BindingLine> bindings;
};

struct HeightMapDesc {
  RecordHead head;
  PathRef file;  // square 8-bit RAW
};

struct RmFile {
  std::vector<ModelDesc> models;
  std::vector<TextureDesc> textures;
  std::vector<CubeTextureDesc> cubeTextures;
  std::vector<ShaderDesc> shaders;
  std::vector<HeightMapDesc> heightMaps;
};

RmFile parseRm(std::string_view text, std::string_view file, Diagnostics& out);

// The rows of the reader's tables: sections, each record kind's keywords and the words of values.
std::vector<KeyPattern> rmKeyPatterns();

}  // namespace phong
