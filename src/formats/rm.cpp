#include "formats/rm.h"

#include <array>
#include <map>

#include "formats/keys.h"
#include "formats/sections.h"
#include "formats/text.h"
#include "formats/values.h"

namespace phong {

const char* purposeName(Purpose p) {
  switch (p) {
    case Purpose::General:
      return "general";
    case Purpose::Terrain:
      return "terrain";
    case Purpose::Skybox:
      return "sky box";
    case Purpose::Fire:
      return "fire";
  }
  return "?";
}

const char* wrapName(Wrap w) {
  switch (w) {
    case Wrap::Repeat:
      return "REPEAT";
    case Wrap::Clamp:
      return "CLAMP";
    case Wrap::Mirror:
      return "MIRROR";
  }
  return "?";
}

const char* filterName(Filter f) {
  switch (f) {
    case Filter::Nearest:
      return "NEAREST";
    case Filter::Linear:
      return "LINEAR";
    case Filter::NearestMipmapNearest:
      return "NEAREST_MIPMAP_NEAREST";
    case Filter::LinearMipmapNearest:
      return "LINEAR_MIPMAP_NEAREST";
    case Filter::NearestMipmapLinear:
      return "NEAREST_MIPMAP_LINEAR";
    case Filter::LinearMipmapLinear:
      return "LINEAR_MIPMAP_LINEAR";
  }
  return "?";
}

namespace {

enum class Kind { Model, Texture, Cube, Shader, HeightMap };

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Model:
      return "model";
    case Kind::Texture:
      return "2D texture";
    case Kind::Cube:
      return "cube texture";
    case Kind::Shader:
      return "shader";
    case Kind::HeightMap:
      return "height map";
  }
  return "?";
}

struct SectionInfo {
  const char* name;
  const char* spellings;  // keys.h's patterns
  Kind kind;
  Purpose purpose;
};

// clang-format off
constexpr SectionInfo kSections[] = {
    {"#Models", "MODEL*", Kind::Model, Purpose::General},
    {"#2D Textures", "2D? TEXTURE*", Kind::Texture, Purpose::General},
    {"#Cube Textures", "CUBE TEXTURE*|CUBE MAP*", Kind::Cube, Purpose::General},
    {"#Shaders", "SHADER*", Kind::Shader, Purpose::General},
    {"#Height Maps", "HEIGHT MAP*", Kind::HeightMap, Purpose::General},
    {"#Terrain", "TERRAIN*", Kind::Model, Purpose::Terrain},
    {"#Terrain2DTextures", "TERRAIN 2D? TEXTURE*", Kind::Texture, Purpose::Terrain},
    {"#TerrainShaders", "TERRAIN SHADER*", Kind::Shader, Purpose::Terrain},
    {"#Skybox", "SKYBOX*", Kind::Model, Purpose::Skybox},
    {"#CubeMapShaders", "CUBE MAP SHADER*|SKYBOX SHADER*", Kind::Shader, Purpose::Skybox},
    {"#Fire", "FIRE*", Kind::Model, Purpose::Fire},
    {"#FireTextures", "FIRE 2D? TEXTURE*", Kind::Texture, Purpose::Fire},
    {"#FireShaders", "FIRE SHADER*", Kind::Shader, Purpose::Fire},
};
// clang-format on

const KeyTable<SectionInfo>& sectionTable() { return tableOf<kSections>("RM.txt section"); }

enum class Key {
  Id,
  File,
  TerrainFile,
  HeightMap,
  Scale,
  Offset,
  Component,
  Face,
  Tiling,
  Wrap,
  GlWrap,  // GL_REPEAT ... standing as a statement of its own
  Filter,
  MinFilter,
  MagFilter,
  Vs,
  Fs,
  States,
  State,
  GlState,
  BlendFactors,
  Binding,
};

// One keyword of a record kind: what it is, its canonical spelling, its spellings, its value.
struct KeyRow {
  Key key;
  const char* name;
  const char* spellings;
  ValueSpec value;
  bool listed = true;  // named in the message about an unknown keyword
  int index = 0;       // a cube face (+X, -X, +Y, -Y, +Z, -Z) or a GL state
};

enum GlState { kCullFace, kDepthTest, kBlend };

const KeyTable<WordRow>& wraps();
const KeyTable<WordRow>& filters();
const KeyTable<WordRow>& magFilters();
const KeyTable<WordRow>& renderStates();
const KeyTable<WordRow>& blendFactors();

using namespace value;
constexpr ValueSpec kWrap = words(wraps, "a wrap mode");
constexpr ValueSpec kMinFilter = words(filters, "a minification filter");
constexpr ValueSpec kMagFilter = words(magFilters, "a magnification filter");
constexpr ValueSpec kFace = path("a face image path");
constexpr ValueSpec kStatesCount{ValueKind::Count, "the number of state lines", 1, 1,
                                 Range::from(0, 16)};

// clang-format off
constexpr KeyRow kModelKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::File, "FILE", "FILE", path("a file path")},
    {Key::TerrainFile, "TERRAIN_FILE", "TERRAIN FILE", path("a file path")},
    {Key::HeightMap, "HEIGHTMAP", "HEIGHT MAP", path("a height map path (or \"\" for none)")},
    {Key::Scale, "SCALE", "SCALE", number("a height per byte value")},
    {Key::Offset, "OFFSET", "OFFSET", number("a height")},
};

constexpr KeyRow kHeightMapKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::File, "FILE", "FILE", path("a file path")},
};

#define PHONG_SAMPLER_KEYS(faceFilters)                                                       \
  {Key::Tiling, "TILING", "TILING", kWrap},                                                   \
  {Key::Wrap, "WRAP", "WRAP", kWrap},                                                         \
  {Key::Filter, "FILTER", "FILTER", own("a minification and a magnification filter")},      \
  {Key::MinFilter, "MINFILTER", "MIN FILTER", kMinFilter, faceFilters},                       \
  {Key::MagFilter, "MAGFILTER", "MAG FILTER", kMagFilter, faceFilters},                       \
  {Key::GlWrap, "GL_REPEAT", "GL REPEAT", none(), false},                                     \
  {Key::GlWrap, "GL_CLAMP_TO_EDGE", "GL CLAMP|GL CLAMP TO EDGE", none(), false},              \
  {Key::GlWrap, "GL_MIRRORED_REPEAT", "GL MIRROR|GL MIRRORED REPEAT?", none(), false}

constexpr KeyRow kTextureKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::File, "FILE", "FILE", path("a file path")},
    PHONG_SAMPLER_KEYS(true),
};

constexpr KeyRow kCubeKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::File, "FILE", "FILE", path("a file path")},
    {Key::Component, "COMPONENT", "COMPONENT", kFace},
    {Key::Face, "RIGHT", "RIGHT", kFace, true, 0},
    {Key::Face, "LEFT", "LEFT", kFace, true, 1},
    {Key::Face, "TOP", "TOP", kFace, true, 2},
    {Key::Face, "BOTTOM", "BOTTOM", kFace, true, 3},
    {Key::Face, "FRONT", "FRONT", kFace, true, 4},
    {Key::Face, "BACK", "BACK", kFace, true, 5},
    PHONG_SAMPLER_KEYS(false),
};
#undef PHONG_SAMPLER_KEYS

constexpr KeyRow kShaderKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::Vs, "VS", "VS FILE?|VERTEX SHADER? FILE?", path("a vertex shader path")},
    {Key::Fs, "FS", "FS FILE?|FRAGMENT SHADER? FILE?", path("a fragment shader path")},
    {Key::States, "STATES", "STATES|#STATE", kStatesCount},
    {Key::State, "STATE", "STATE", words(renderStates, "a render state")},
    {Key::Binding, "UNIFORM", "UNIFORM", own("a uniform name and its meaning")},
    {Key::Binding, "ATTRIBUTE", "ATTRIBUTE", own("an attribute name and its meaning")},
    {Key::GlState, "GL_CULL_FACE", "GL CULL FACE", onOff(), false, kCullFace},
    {Key::GlState, "GL_DEPTH_TEST", "GL DEPTH TEST", onOff(), false, kDepthTest},
    {Key::GlState, "GL_BLEND", "GL BLEND", onOff(), false, kBlend},
    {Key::BlendFactors, "GL_SRC_ALPHA", "GL SRC ALPHA",
     words(blendFactors, "a destination blend factor (the only pair supported)"), false},
};

// The words of values.
constexpr WordRow kWraps[] = {
    {static_cast<int>(Wrap::Repeat), "REPEAT", "GL? REPEAT"},
    {static_cast<int>(Wrap::Clamp), "CLAMP", "GL? CLAMP|GL? CLAMP TO EDGE"},
    {static_cast<int>(Wrap::Mirror), "MIRROR", "GL? MIRROR|GL? MIRRORED|GL? MIRRORED REPEAT"},
};

constexpr WordRow kFilters[] = {
    {static_cast<int>(Filter::Nearest), "NEAREST", "GL? NEAREST"},
    {static_cast<int>(Filter::Linear), "LINEAR", "GL? LINEAR"},
    {static_cast<int>(Filter::NearestMipmapNearest), "NEAREST_MIPMAP_NEAREST", "GL? NEAREST MIPMAP NEAREST"},
    {static_cast<int>(Filter::LinearMipmapNearest), "LINEAR_MIPMAP_NEAREST", "GL? LINEAR MIPMAP NEAREST"},
    {static_cast<int>(Filter::NearestMipmapLinear), "NEAREST_MIPMAP_LINEAR", "GL? NEAREST MIPMAP LINEAR"},
    {static_cast<int>(Filter::LinearMipmapLinear), "LINEAR_MIPMAP_LINEAR", "GL? LINEAR MIPMAP LINEAR"},
};
constexpr WordRow kMagFilters[] = {kFilters[0], kFilters[1]};

// "LINEAR_LINEAR" and the like: two filter names joined without MIPMAP, read as A_MIPMAP_B
// (filtering within a level, then between levels), the only mipmap filter they name.
constexpr WordRow kJoinedFilters[] = {
    {static_cast<int>(Filter::LinearMipmapLinear), "LINEAR_LINEAR", "GL? LINEAR LINEAR"},
    {static_cast<int>(Filter::LinearMipmapNearest), "LINEAR_NEAREST", "GL? LINEAR NEAREST"},
    {static_cast<int>(Filter::NearestMipmapLinear), "NEAREST_LINEAR", "GL? NEAREST LINEAR"},
    {static_cast<int>(Filter::NearestMipmapNearest), "NEAREST_NEAREST", "GL? NEAREST NEAREST"},
};

enum RenderState { kCulling, kDepth, kBlending, kAlphaTest };
constexpr WordRow kStates[] = {
    {kCulling, "CULLING", "CULLING|CULL FACE?"},
    {kDepth, "DEPTH_TEST", "DEPTH TEST?"},
    {kBlending, "BLEND", "BLEND"},
    {kBlending, "ALPHA", "ALPHA"},
    {kAlphaTest, "ALPHA_TEST", "ALPHA TEST"},
};

constexpr WordRow kBlendFactors[] = {{0, "GL_ONE_MINUS_SRC_ALPHA", "GL ONE MINUS SRC ALPHA"}};
// clang-format on

const KeyTable<KeyRow>& keysOf(Kind kind) {
  switch (kind) {
    case Kind::Model:
      return tableOf<kModelKeys>("RM.txt model");
    case Kind::HeightMap:
      return tableOf<kHeightMapKeys>("RM.txt height map");
    case Kind::Texture:
      return tableOf<kTextureKeys>("RM.txt 2D texture");
    case Kind::Cube:
      return tableOf<kCubeKeys>("RM.txt cube texture");
    case Kind::Shader:
      break;
  }
  return tableOf<kShaderKeys>("RM.txt shader");
}

const KeyTable<WordRow>& wraps() { return tableOf<kWraps>("RM.txt wrap mode"); }
const KeyTable<WordRow>& filters() { return tableOf<kFilters>("RM.txt filter"); }
const KeyTable<WordRow>& magFilters() { return tableOf<kMagFilters>("RM.txt mag filter"); }
const KeyTable<WordRow>& renderStates() { return tableOf<kStates>("RM.txt render state"); }
const KeyTable<WordRow>& blendFactors() { return tableOf<kBlendFactors>("RM.txt blend factor"); }

std::optional<Wrap> wrapFromWord(const Token& t) {
  std::optional<int> w = wordValue(wraps(), t, false);
  return w ? std::optional<Wrap>(static_cast<Wrap>(*w)) : std::nullopt;
}

std::optional<Filter> filterFromWord(const Token& t) {
  std::optional<int> f = wordValue(filters(), t, false);
  return f ? std::optional<Filter>(static_cast<Filter>(*f)) : std::nullopt;
}

std::optional<Filter> joinedFilter(const Token& t) {
  std::optional<int> f = wordValue(tableOf<kJoinedFilters>("RM.txt joined filter"), t, false);
  return f ? std::optional<Filter>(static_cast<Filter>(*f)) : std::nullopt;
}

const char* faceName(size_t index) {
  for (const KeyRow& r : kCubeKeys)
    if (r.key == Key::Face && r.index == static_cast<int>(index)) return r.name;
  return "?";
}

std::string expectedKeywords(Kind kind) {
  return keyList(keysOf(kind).rows(), [](const KeyRow& r) { return r.listed; });
}

// Why a word no keyword of a `kind` record spells is not a key of the author's own program
// either: it is a keyword of another kind of record, or a value; else "".
std::string misplaced(Kind kind, const Token& t) {
  const std::string written = "'" + std::string(t.text) + "' is ";
  for (Kind other : {Kind::Model, Kind::Texture, Kind::Cube, Kind::Shader, Kind::HeightMap})
    if (other != kind && keysOf(other).find(t))
      return written + "a keyword of " + kindName(other) + " records";
  if (wrapFromWord(t) || filterFromWord(t) || joinedFilter(t))
    return written + "a wrap mode or a filter, which follows TILING, WRAP or FILTER";
  if (wordValue(renderStates(), t, false)) return written + "a render state, which follows STATE";
  return "";
}

// One record being read, of any kind.
struct Pending {
  RecordHead head;
  std::vector<PathRef> files;
  std::vector<PathRef> components;
  std::array<std::optional<PathRef>, 6> named;
  std::optional<PathRef> heightMap;
  std::optional<NumberRef> heightScale, heightOffset;
  bool expectBarePath = false;
  Sampler sampler;
  std::optional<PathRef> vs, fs;
  std::optional<long long> statesCount;
  Place statesPlace;
  bool depthTestLine = false;
  int stateLines = 0;
  long long orphanStates = 0;  // state lines of an ignored, repeated STATES block still to skip
  bool statesListed = false;
  int numberedStates = 0;  // state lines that are only a number
  bool blendLine = false;  // a GL_BLEND line was read: blend factors may follow
  RenderStates states{false, false, false, false};
  std::vector<BindingLine> bindings;
};

class RmParser : public SectionReader {
 public:
  RmParser(std::string_view text, std::string_view file, Diagnostics& out)
      : SectionReader(text, file, out, "#Models: 1") {}

  RmFile run() {
    read();
    return std::move(rm_);
  }

 private:
  void startSection(const Line& line) override {
    static const std::string expected =
        keyList(sectionTable().rows(),
                [](const SectionInfo& s) { return s.purpose == Purpose::General; }) +
        " (or a per-purpose list: " +
        keyList(sectionTable().rows(),
                [](const SectionInfo& s) { return s.purpose != Purpose::General; }) +
        ")";
    section_ = open(line, sectionTable(), "RM.txt", expected);
  }

  const KeyTable<KeyRow>& keys() const { return keysOf(section_->kind); }

  // Whether a statement starts at token `k`: a key, in as many words as it is written in, or a
  // texture's wrap mode (a path stops at either).
  bool keyStartsAt(const Line& line, size_t k) const {
    size_t last = k;
    const Kind kind = section_->kind;
    return keys().match(line, k, last) ||
           ((kind == Kind::Texture || kind == Kind::Cube) && wrapFromWord(line.tokens[k]));
  }

  static bool allIntegers(const Line& line) {
    long long n = 0;
    for (const Token& t : line.tokens)
      if (t.quoted || !parseInteger(t.text, n)) return false;
    return true;
  }

  void sectionLine(const Line& line) override {
    const Kind kind = section_->kind;
    size_t first = 0, last = 0;
    const KeyRow* row = keys().match(line, 0, last);
    if (row && row->key == Key::Id) {
      endRecord();
      Args args(line, 0, last, report_);
      std::optional<RecordHead> head = startRecord(line, args, section_->purpose);
      if (!head) return;
      current_.emplace();
      current_->head = std::move(*head);
      first = args.position();
      if (first >= line.tokens.size() || !keyStartsAt(line, first)) {
        current_->head.label = labelOf(line, first);
        return;
      }
    } else if (!current_) {
      needRecord(line, "a " + std::string(kindName(kind)) + " record");
      return;
    }
    Pending& r = *current_;
    if (first == 0 && kind == Kind::Shader && allIntegers(line) &&
        (r.orphanStates > 0 || (r.statesCount && r.stateLines < *r.statesCount))) {
      numberedState();
      return;
    }
    if (first == 0 && !r.expectBarePath && !keyStartsAt(line, 0) &&
        notes({line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col}))
      return;
    if (r.expectBarePath) {
      r.expectBarePath = false;
      if (!keyStartsAt(line, 0)) {
        std::string path = line.tokens[0].quoted
                               ? std::string(line.tokens[0].text)
                               : std::string(line.span(0, line.tokens.size() - 1));
        r.heightMap =
            PathRef{path, {line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col}};
        return;
      }
    }
    statements(line, first);
  }

  // A state line that is only a number, after STATES n: a code of the program the file was
  // written for, which phong cannot know (endRecord says how the block is read).
  void numberedState() {
    Pending& r = *current_;
    if (r.orphanStates > 0) {
      --r.orphanStates;
      return;
    }
    ++r.stateLines;
    ++r.numberedStates;
  }

  void statements(const Line& line, size_t k) {
    Pending& r = *current_;
    while (k < line.tokens.size()) {
      size_t last = k;
      const KeyRow* row = keys().match(line, k, last);
      Args args(line, k, last, report_);
      if (r.orphanStates > 0 && section_->kind == Kind::Shader &&
          (row ? row->key == Key::State || row->key == Key::GlState || row->key == Key::BlendFactors
               : upper(line.tokens[k].text).starts_with("GL_"))) {
        --r.orphanStates;
        return;
      }
      if (!row) {
        const Kind kind = section_->kind;
        std::string hint = didYouMean(keys().near(args.keyword().text));
        if (hint.empty()) hint = misplaced(kind, args.keyword());
        if (!unknownKey(args, "keyword", std::string("a ") + kindName(kind) + " record",
                        expectedKeywords(kind), hint))
          return;
        for (++k; k < line.tokens.size() && !keyStartsAt(line, k);) ++k;
        continue;
      }
      if (!statement(args, *row)) return;
      k = args.position();
    }
  }

  // The value of `row`'s statement, read as the row says (values.h); nothing when it is
  // malformed, which is reported. A path ends where another statement starts.
  std::optional<Value> valueOf(Args& args, const ValueSpec& spec, std::string_view keyword,
                               bool toEnd = true) {
    ReadOptions options;
    options.toEnd = toEnd;
    options.stopsAt = [&](size_t k) { return keyStartsAt(args.line(), k); };
    return readValue(args, spec, keyword, options);
  }

  static PathRef pathOf(const Value& v) { return PathRef{v.text, v.at}; }

  bool misplacedKey(const Args& args) {
    const Place at = args.keywordPlace();
    report_.error(at.line, at.col, at.length,
                  "unknown keyword '" + std::string(args.keyword().text) + "' in a " +
                      kindName(section_->kind) + " record: expected " +
                      expectedKeywords(section_->kind));
    return false;
  }

  // Reads one statement; false stops the line (after an error).
  bool statement(Args& args, const KeyRow& row) {
    Pending& r = *current_;
    // An ID past a record's start (an ID starts a line); blend factors with no GL_BLEND line.
    if (row.key == Key::Id || (row.key == Key::BlendFactors && !r.blendLine))
      return misplacedKey(args);
    const Token* next = args.peek();
    // STATE n is STATES n.
    const bool stateCount = row.key == Key::States ||
                            (row.key == Key::State && next && !next->text.empty() &&
                             std::isdigit(static_cast<unsigned char>(next->text[0])));
    if (stateCount) return statesCount(args);
    if (row.key == Key::State || row.key == Key::GlState)
      ++r.stateLines;  // counted even when malformed, so STATES n is not also reported
    if (row.key == Key::Binding) return readBinding(args, r.bindings);
    if (row.key == Key::Filter) return filterPair(args);
    if ((row.key == Key::Tiling || row.key == Key::Wrap) && filterAsWrap(args)) return true;
    if (row.key == Key::MinFilter && joinedFilter(args, r.sampler.minFilter)) return args.end();
    const Place at = args.keywordPlace();
    std::optional<Value> v =
        valueOf(args, row.value, row.name,
                row.value.kind != ValueKind::Path && row.key != Key::GlState);
    if (!v) return false;
    switch (row.key) {
      case Key::File:
      case Key::TerrainFile:
        r.files.push_back(pathOf(*v));
        r.expectBarePath = row.key == Key::TerrainFile;
        return true;
      case Key::HeightMap:
        return heightMap(pathOf(*v), at);
      case Key::Scale:
      case Key::Offset: {
        std::optional<NumberRef>& into = row.key == Key::Scale ? r.heightScale : r.heightOffset;
        if (into) {
          report_.error(at.line, at.col, at.length,
                        "a second " + std::string(row.name) + " line in model " +
                            std::to_string(r.head.id) + ": expected one");
          return false;
        }
        into = NumberRef{v->number(), at};
        return true;
      }
      case Key::Component:
        r.components.push_back(pathOf(*v));
        return true;
      case Key::Face: {
        std::optional<PathRef>& face = r.named[static_cast<size_t>(row.index)];
        if (face)
          report_.error(at.line, at.col, at.length,
                        "face " + std::string(row.name) + " given twice in cube texture " +
                            std::to_string(r.head.id));
        face = pathOf(*v);
        return true;
      }
      case Key::Tiling:
      case Key::Wrap:
        r.sampler.wrap = static_cast<Wrap>(v->integer);
        return true;
      case Key::GlWrap:
        r.sampler.wrap = *wrapFromWord(args.keyword());
        return true;
      case Key::MinFilter:
        r.sampler.minFilter = static_cast<Filter>(v->integer);
        return true;
      case Key::MagFilter:
        r.sampler.magFilter = static_cast<Filter>(v->integer);
        return true;
      case Key::Vs:
        r.vs = pathOf(*v);
        return true;
      case Key::Fs:
        r.fs = pathOf(*v);
        return true;
      case Key::State:
        return renderState(static_cast<RenderState>(v->integer), at);
      case Key::GlState:
        return glState(args, row, v->integer == 1, at);
      default:  // BlendFactors after GL_BLEND: the usual pair, the only one supported
        return true;
    }
  }

  bool heightMap(const PathRef& p, const Place& at) {
    Pending& r = *current_;
    if (p.path.empty()) return true;  // HEIGHTMAP "": none
    if (r.heightMap) {
      report_.error(at.line, at.col, at.length,
                    "model " + std::to_string(r.head.id) +
                        " has a second height map: expected one per model");
      report_.note(r.heightMap->place.line, r.heightMap->place.col, r.heightMap->place.length,
                   "the first is here");
      return false;
    }
    r.heightMap = p;
    return true;
  }

  bool statesCount(Args& args) {
    Pending& r = *current_;
    Place at = args.keywordPlace();
    std::optional<Value> v = valueOf(args, kStatesCount, "STATES");
    if (!v) return false;
    const long long n = v->integer;
    if (r.statesCount) {
      report_.warning(at.line, at.col, at.length,
                      "a second STATES block in shader " + std::to_string(r.head.id) +
                          " (after its own states): ignored, with its " + std::to_string(n) +
                          " state line(s)");
      r.orphanStates = n;
      return true;
    }
    r.statesCount = n;
    r.statesPlace = at;
    r.statesListed = true;
    return true;
  }

  bool renderState(RenderState s, const Place& at) {
    Pending& r = *current_;
    switch (s) {
      case kCulling:
        r.states.culling = true;
        break;
      case kDepth:
        r.states.depthTest = true;
        break;
      case kBlending:
        r.states.blend = true;
        break;
      default:
        r.states.alphaTest = true;
        break;
    }
    if (r.statesPlace.line == 0) r.statesPlace = at;
    r.statesListed = true;
    return true;
  }

  bool glState(Args& args, const KeyRow& row, bool on, const Place& at) {
    Pending& r = *current_;
    if (r.statesPlace.line == 0) r.statesPlace = at;
    switch (row.index) {
      case kCullFace:
        r.states.culling = on;
        break;
      case kDepthTest:
        r.states.depthTest = on;
        r.depthTestLine = true;
        break;
      default:
        r.states.blend = on;
        r.blendLine = true;
        break;
    }
    r.statesListed = true;
    // The blend factors may follow on the same line.
    size_t last = 0;
    if (const KeyRow* next =
            args.atEnd() ? nullptr : keys().match(args.line(), args.position(), last);
        next && next->key == Key::BlendFactors)
      return true;
    return args.end();
  }

  // WRAP LINEAR and the like: a filter where a wrap mode belongs, read as REPEAT with a warning.
  bool filterAsWrap(Args& args) {
    const Token* t = args.peek();
    std::optional<Filter> f = t ? filterFromWord(*t) : std::nullopt;
    if (!f || (*f != Filter::Linear && *f != Filter::Nearest)) return false;
    const Place at = args.placeOf(*t);
    report_.warning(at.line, at.col, at.length,
                    upper(args.keyword().text) + " " + upper(t->text) +
                        " is a filter, not a wrap mode (expected REPEAT, CLAMP or MIRROR): "
                        "using REPEAT");
    current_->sampler.wrap = Wrap::Repeat;
    args.word("");
    return args.end();
  }

  // A minification filter written as two joined names (LINEAR_LINEAR): read, with a warning.
  bool joinedFilter(Args& args, Filter& into) {
    const Token* t = args.peek();
    std::optional<Filter> f = t ? phong::joinedFilter(*t) : std::nullopt;
    if (!f) return false;
    const Place at = args.placeOf(*t);
    report_.warning(at.line, at.col, at.length,
                    "'" + std::string(t->text) + "' is not a GL filter name: read as " +
                        filterName(*f) + " (write that)");
    into = *f;
    args.word("");
    return true;
  }

  // FILTER min mag.
  bool filterPair(Args& args) {
    Filter mn{};
    if (!joinedFilter(args, mn)) {
      std::optional<Value> v = valueOf(args, kMinFilter, "FILTER", false);
      if (!v) return false;
      mn = static_cast<Filter>(v->integer);
    }
    std::optional<Value> mg = valueOf(args, kMagFilter, "FILTER");
    if (!mg) return false;
    current_->sampler.minFilter = mn;
    current_->sampler.magFilter = static_cast<Filter>(mg->integer);
    return true;
  }

  template <class Desc>
  bool checkUnique(std::vector<Desc>& list, const RecordHead& head) {
    return newId(list, head,
                 "duplicate " + std::string(kindName(section_->kind)) + " ID " +
                     std::to_string(head.id) + " in " + header().spelled);
  }

  void needFile(const Pending& r, const char* what) {
    report_.error(r.head.place.line, r.head.place.col, 2,
                  std::string(kindName(section_->kind)) + " " + std::to_string(r.head.id) +
                      " has no " + what);
  }

  void endRecord() {
    if (!current_) return;
    Pending r = std::move(*current_);
    current_.reset();
    const std::string idText = std::to_string(r.head.id);
    switch (section_->kind) {
      case Kind::Model:
      case Kind::HeightMap:
      case Kind::Texture: {
        if (r.files.empty()) {
          needFile(r, "FILE line: expected FILE path");
          return;
        }
        if (r.files.size() > 1) {
          const Place& p = r.files[1].place;
          report_.error(p.line, p.col, p.length,
                        std::string(kindName(section_->kind)) + " " + idText +
                            " has a second FILE line: expected one file per record");
          return;
        }
        if (section_->kind == Kind::Model) {
          ModelDesc d{r.head, r.files[0], r.heightMap, r.heightScale, r.heightOffset};
          if (checkUnique(rm_.models, d.head)) rm_.models.push_back(std::move(d));
        } else if (section_->kind == Kind::HeightMap) {
          HeightMapDesc d{r.head, r.files[0]};
          if (checkUnique(rm_.heightMaps, d.head)) rm_.heightMaps.push_back(std::move(d));
        } else {
          TextureDesc d{r.head, r.files[0], r.sampler};
          if (checkUnique(rm_.textures, d.head)) rm_.textures.push_back(std::move(d));
        }
        return;
      }
      case Kind::Cube: {
        CubeTextureDesc d;
        d.head = r.head;
        d.sampler = r.sampler;
        int named = 0;
        for (const auto& n : r.named) named += n ? 1 : 0;
        if (!r.components.empty()) {
          if (r.components.size() != 6) {
            needFile(r, ("six COMPONENT lines: found " + std::to_string(r.components.size()) +
                         "; expected one per face (+X, -X, +Y, -Y, +Z, -Z)")
                            .c_str());
            return;
          }
          d.layout = CubeLayout::SixFiles;
          d.files = r.components;
        } else if (named > 0) {
          if (named != 6 || !r.files.empty()) {
            std::string missingFaces;
            for (size_t i = 0; i < 6; ++i)
              if (!r.named[i])
                missingFaces += std::string(missingFaces.empty() ? "" : ", ") + faceName(i);
            needFile(r,
                     (r.files.empty() ? "line for the faces " + missingFaces +
                                            ": named faces need all six of RIGHT, LEFT, TOP, "
                                            "BOTTOM, FRONT and BACK"
                                      : std::string("consistent layout: it mixes FILE lines with "
                                                    "named faces; expected one or the other"))
                         .c_str());
            return;
          }
          d.layout = CubeLayout::NamedFaces;
          for (const auto& n : r.named) d.files.push_back(*n);
        } else if (r.files.size() == 1) {
          d.layout = CubeLayout::Single;
          d.files = r.files;
        } else if (r.files.size() == 6) {
          d.layout = CubeLayout::SixFiles;
          d.files = r.files;
        } else {
          needFile(r, (std::string("usable FILE lines: found ") + std::to_string(r.files.size()) +
                       "; expected 1 (a cross image or a folder of faces) or 6 (one per face)")
                          .c_str());
          return;
        }
        if (checkUnique(rm_.cubeTextures, d.head)) rm_.cubeTextures.push_back(std::move(d));
        return;
      }
      case Kind::Shader: {
        if (!r.vs || !r.fs) {
          needFile(r, !r.vs ? "VS line: expected VS path" : "FS line: expected FS path");
          return;
        }
        if (r.statesCount && *r.statesCount != r.stateLines) {
          report_.error(r.statesPlace.line, r.statesPlace.col, r.statesPlace.length,
                        "STATES " + std::to_string(*r.statesCount) + " but " +
                            std::to_string(r.stateLines) + " state line(s) follow in shader " +
                            idText);
          return;
        }
        if (r.numberedStates > 0) {
          const bool none = r.numberedStates == r.stateLines;
          report_.warning(r.statesPlace.line, r.statesPlace.col, r.statesPlace.length,
                          "STATES " + std::to_string(*r.statesCount) + " in shader " + idText +
                              " is followed by " + std::to_string(r.numberedStates) +
                              " bare number(s), render-state codes of the program the file "
                              "was written for: " +
                              (none ? "read as no states (phong's defaults: depth test on, "
                                      "culling and blending off)"
                                    : "they are skipped"));
          if (none) r.statesListed = false;
        }
        ShaderDesc d{r.head,
                     *r.vs,
                     *r.fs,
                     r.statesListed,
                     r.statesListed ? r.states : RenderStates{},
                     r.statesPlace,
                     r.depthTestLine,
                     std::move(r.bindings)};
        if (checkUnique(rm_.shaders, d.head)) rm_.shaders.push_back(std::move(d));
        return;
      }
    }
  }

  void endSection() override {
    endRecord();
    checkCount(records(), ": ");
  }

  RmFile rm_;
  const SectionInfo* section_ = nullptr;
  std::optional<Pending> current_;
};

}  // namespace

bool readBinding(Args& args, std::vector<BindingLine>& into) {
  const bool attribute = keywordOf(args.keyword()) == "ATTRIBUTE";
  const Token* name = args.peek();
  if (!args.word(attribute ? "an attribute name" : "a uniform name")) return false;
  const Token* first = args.peek();
  if (!first) {
    args.missing("a meaning (see docs/SHADERS.md)");
    return false;
  }
  const Line& line = args.line();
  const Token& last = line.tokens.back();
  into.push_back({attribute,
                  std::string(name->text),
                  std::string(line.span(args.position(), line.tokens.size() - 1)),
                  args.placeOf(*name),
                  {line.number, first->col, last.col + last.width() - first->col}});
  args.skipToEnd();
  return true;
}

RmFile parseRm(std::string_view text, std::string_view file, Diagnostics& out) {
  return RmParser(text, file, out).run();
}

std::vector<KeyPattern> rmKeyPatterns() {
  std::vector<KeyPattern> out;
  addPatterns(out, "RM.txt section", sectionTable().rows());
  for (Kind k : {Kind::Model, Kind::Texture, Kind::Cube, Kind::Shader, Kind::HeightMap})
    addPatterns(out, std::string("RM.txt ") + kindName(k), keysOf(k).rows());
  addPatterns(out, "RM.txt wrap mode", wraps().rows(), true);
  addPatterns(out, "RM.txt filter", filters().rows(), true);
  addPatterns(out, "RM.txt render state", renderStates().rows(), true);
  return out;
}

}  // namespace phong
