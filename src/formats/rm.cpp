#include "formats/rm.h"

#include <array>
#include <map>

#include "formats/sections.h"
#include "formats/text.h"

namespace phong {

const char* purposeName(Purpose p) {
  switch (p) {
    case Purpose::General: return "general";
    case Purpose::Terrain: return "terrain";
    case Purpose::Skybox: return "sky box";
    case Purpose::Fire: return "fire";
  }
  return "?";
}

const char* wrapName(Wrap w) {
  switch (w) {
    case Wrap::Repeat: return "REPEAT";
    case Wrap::Clamp: return "CLAMP";
    case Wrap::Mirror: return "MIRROR";
  }
  return "?";
}

const char* filterName(Filter f) {
  switch (f) {
    case Filter::Nearest: return "NEAREST";
    case Filter::Linear: return "LINEAR";
    case Filter::NearestMipmapNearest: return "NEAREST_MIPMAP_NEAREST";
    case Filter::LinearMipmapNearest: return "LINEAR_MIPMAP_NEAREST";
    case Filter::NearestMipmapLinear: return "NEAREST_MIPMAP_LINEAR";
    case Filter::LinearMipmapLinear: return "LINEAR_MIPMAP_LINEAR";
  }
  return "?";
}

namespace {

enum class Kind { Model, Texture, Cube, Shader, HeightMap };

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Model: return "model";
    case Kind::Texture: return "2D texture";
    case Kind::Cube: return "cube texture";
    case Kind::Shader: return "shader";
    case Kind::HeightMap: return "height map";
  }
  return "?";
}

struct SectionInfo {
  const char* name;  // upper case, no blanks
  Kind kind;
  Purpose purpose;
};

constexpr SectionInfo kSections[] = {
    {"MODELS", Kind::Model, Purpose::General},
    {"MODEL", Kind::Model, Purpose::General},
    {"2DTEXTURES", Kind::Texture, Purpose::General},
    {"2DTEXTURE", Kind::Texture, Purpose::General},
    {"CUBETEXTURES", Kind::Cube, Purpose::General},
    {"CUBETEXTURE", Kind::Cube, Purpose::General},
    {"CUBEMAP", Kind::Cube, Purpose::General},
    {"CUBEMAPS", Kind::Cube, Purpose::General},
    {"SHADERS", Kind::Shader, Purpose::General},
    {"SHADER", Kind::Shader, Purpose::General},
    {"HEIGHTMAP", Kind::HeightMap, Purpose::General},
    {"HEIGHTMAPS", Kind::HeightMap, Purpose::General},
    {"TERRAIN", Kind::Model, Purpose::Terrain},
    {"TERRAIN2DTEXTURES", Kind::Texture, Purpose::Terrain},
    {"TERRAINTEXTURES", Kind::Texture, Purpose::Terrain},
    {"TERRAINSHADERS", Kind::Shader, Purpose::Terrain},
    {"SKYBOX", Kind::Model, Purpose::Skybox},
    {"CUBEMAPSHADERS", Kind::Shader, Purpose::Skybox},
    {"SKYBOXSHADERS", Kind::Shader, Purpose::Skybox},
    {"FIRE", Kind::Model, Purpose::Fire},
    {"FIRETEXTURES", Kind::Texture, Purpose::Fire},
    {"FIRE2DTEXTURES", Kind::Texture, Purpose::Fire},
    {"FIRESHADERS", Kind::Shader, Purpose::Fire},
};

constexpr std::array<const char*, 6> kFaceNames = {"RIGHT", "LEFT", "TOP", "BOTTOM", "FRONT", "BACK"};

int faceIndex(std::string_view w) {
  for (size_t i = 0; i < kFaceNames.size(); ++i)
    if (iequals(w, kFaceNames[i])) return static_cast<int>(i);
  return -1;
}

std::optional<Wrap> wrapFromWord(std::string_view w) {
  std::string u = upper(w);
  if (u.starts_with("GL_")) u = u.substr(3);
  if (u == "REPEAT") return Wrap::Repeat;
  if (u == "CLAMP" || u == "CLAMP_TO_EDGE") return Wrap::Clamp;
  if (u == "MIRROR" || u == "MIRRORED" || u == "MIRRORED_REPEAT") return Wrap::Mirror;
  return std::nullopt;
}

// "LINEAR_LINEAR" and the like: two filter names joined without MIPMAP, read as
// A_MIPMAP_B (filtering within a level, then between levels), the only mipmap filter they name.
std::optional<Filter> joinedFilter(std::string_view w) {
  std::string u = upper(w);
  if (u.starts_with("GL_")) u = u.substr(3);
  if (u == "LINEAR_LINEAR") return Filter::LinearMipmapLinear;
  if (u == "LINEAR_NEAREST") return Filter::LinearMipmapNearest;
  if (u == "NEAREST_LINEAR") return Filter::NearestMipmapLinear;
  if (u == "NEAREST_NEAREST") return Filter::NearestMipmapNearest;
  return std::nullopt;
}

std::optional<Filter> filterFromWord(std::string_view w) {
  std::string u = upper(w);
  if (u.starts_with("GL_")) u = u.substr(3);
  for (Filter f : {Filter::Nearest, Filter::Linear, Filter::NearestMipmapNearest,
                   Filter::LinearMipmapNearest, Filter::NearestMipmapLinear,
                   Filter::LinearMipmapLinear})
    if (u == filterName(f)) return f;
  return std::nullopt;
}

// Keywords of each record kind; a path stops at any of them.
bool isKeyword(Kind kind, std::string_view w) {
  auto any = [&](std::initializer_list<const char*> ks) {
    for (const char* k : ks)
      if (iequals(w, k)) return true;
    return false;
  };
  if (any({"ID"})) return true;
  switch (kind) {
    case Kind::Model:
      return any({"FILE", "TERRAIN_FILE", "HEIGHTMAP", "SCALE", "OFFSET"});
    case Kind::HeightMap: return any({"FILE"});
    case Kind::Texture:
    case Kind::Cube:
      return any({"FILE", "TILING", "WRAP", "FILTER", "MINFILTER", "MAGFILTER", "COMPONENT"}) ||
             faceIndex(w) >= 0 || wrapFromWord(w).has_value();
    case Kind::Shader:
      return any({"VS", "FS", "STATES", "STATE", "GL_CULL_FACE", "GL_DEPTH_TEST", "GL_BLEND",
                  "GL_SRC_ALPHA", "UNIFORM", "ATTRIBUTE"});
  }
  return false;
}

const char* expectedKeywords(Kind kind) {
  switch (kind) {
    case Kind::Model:
      return "FILE, TERRAIN_FILE, HEIGHTMAP, SCALE or OFFSET";
    case Kind::HeightMap: return "FILE";
    case Kind::Texture: return "FILE, TILING, WRAP, FILTER, MINFILTER or MAGFILTER";
    case Kind::Cube:
      return "FILE, COMPONENT, RIGHT, LEFT, TOP, BOTTOM, FRONT, BACK, TILING, WRAP or FILTER";
    case Kind::Shader: return "VS, FS, STATES, STATE, UNIFORM or ATTRIBUTE";
  }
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
    section_ = open(line, std::span<const SectionInfo>(kSections), "RM.txt",
                    "#Models, #2D Textures, #Cube Textures, #Shaders or #Height Map "
                    "(or a per-purpose list: #Terrain, #Terrain2DTextures, "
                    "#TerrainShaders, #Skybox, #CubeMap, #CubeMapShaders, #Fire, "
                    "#FireTextures, #FireShaders)");
  }

  void sectionLine(const Line& line) override {
    const Kind kind = section_->kind;
    size_t first = 0;
    if (iequals(line.tokens[0].text, "ID")) {
      endRecord();
      Args args(line, 0, report_);
      std::optional<RecordHead> head = startRecord(line, args, section_->purpose);
      if (!head) return;
      current_.emplace();
      current_->head = std::move(*head);
      first = args.position();
      if (first >= line.tokens.size() || !isKeyword(kind, line.tokens[first].text)) {
        current_->head.label = labelOf(line, first);
        return;
      }
    } else if (!current_) {
      needRecord(line, "a " + std::string(kindName(kind)) + " record");
      return;
    }
    if (first == 0 && !current_->expectBarePath && !isKeyword(kind, line.tokens[0].text) &&
        notes({line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col}))
      return;
    if (current_->expectBarePath) {
      current_->expectBarePath = false;
      if (!isKeyword(kind, line.tokens[0].text)) {
        std::string path = line.tokens[0].quoted ? std::string(line.tokens[0].text)
                                                 : std::string(line.span(0, line.tokens.size() - 1));
        current_->heightMap = PathRef{path, {line.number, line.tokens[0].col,
                                             line.endCol() - line.tokens[0].col}};
        return;
      }
    }
    statements(line, first);
  }

  void statements(const Line& line, size_t k) {
    while (k < line.tokens.size()) {
      Args args(line, k, report_);
      if (!statement(args)) return;
      k = args.position();
    }
  }

  std::optional<PathRef> readPath(Args& args, const char* what) {
    Kind kind = section_->kind;
    const Token* t = args.peek();
    std::optional<std::string> p =
        args.path(what, [kind](std::string_view w) { return isKeyword(kind, w); });
    if (!p) return std::nullopt;
    return PathRef{*p, args.placeOf(*t)};
  }

  // Reads one statement; false stops the line (after an error).
  bool statement(Args& args) {
    Pending& r = *current_;
    const std::string kw = upper(args.keyword().text);
    const Kind kind = section_->kind;
    if (r.orphanStates > 0 && kind == Kind::Shader && (kw == "STATE" || kw.starts_with("GL_"))) {
      --r.orphanStates;
      args.skipToEnd();
      return true;
    }
    if (kw == "FILE" && kind != Kind::Shader) {
      std::optional<PathRef> p = readPath(args, "a file path");
      if (!p) return false;
      r.files.push_back(*p);
      return true;
    }
    if (kind == Kind::Model && kw == "HEIGHTMAP") {
      Place at = args.keywordPlace();
      std::optional<PathRef> p = readPath(args, "a height map path (or \"\" for none)");
      if (!p) return false;
      if (p->path.empty()) return true;  // HEIGHTMAP "": none
      if (r.heightMap) {
        report_.error(at.line, at.col, at.length,
                      "model " + std::to_string(r.head.id) +
                          " has a second height map: expected one per model");
        report_.note(r.heightMap->place.line, r.heightMap->place.col, r.heightMap->place.length,
                     "the first is here");
        return false;
      }
      r.heightMap = *p;
      return true;
    }
    if (kind == Kind::Model && (kw == "SCALE" || kw == "OFFSET")) {
      Place at = args.keywordPlace();
      std::optional<float> v = args.number(kw == "SCALE" ? "a height per byte value" : "a height");
      if (!v) return false;
      std::optional<NumberRef>& into = kw == "SCALE" ? r.heightScale : r.heightOffset;
      if (into) {
        report_.error(
            at.line, at.col, at.length,
            "a second " + kw + " line in model " + std::to_string(r.head.id) + ": expected one");
        return false;
      }
      into = NumberRef{*v, at};
      return args.end();
    }
    if (kind == Kind::Model && kw == "TERRAIN_FILE") {
      std::optional<PathRef> p = readPath(args, "a file path");
      if (!p) return false;
      r.files.push_back(*p);
      r.expectBarePath = true;
      return true;
    }
    if (kind == Kind::Texture || kind == Kind::Cube) {
      if (kw == "COMPONENT" && kind == Kind::Cube) {
        std::optional<PathRef> p = readPath(args, "a face image path");
        if (!p) return false;
        r.components.push_back(*p);
        return true;
      }
      if (int face = faceIndex(kw); face >= 0 && kind == Kind::Cube) {
        Place at = args.keywordPlace();
        std::optional<PathRef> p = readPath(args, "a face image path");
        if (!p) return false;
        if (r.named[static_cast<size_t>(face)])
          report_.error(at.line, at.col, at.length,
                        "face " + kw + " given twice in cube texture " + std::to_string(r.head.id));
        r.named[static_cast<size_t>(face)] = *p;
        return true;
      }
      if (kw == "TILING" || kw == "WRAP") return wrap(args, true);
      if (std::optional<Wrap> w = wrapFromWord(kw); w && kw.starts_with("GL_")) return wrap(args, false);
      if (kw == "FILTER") {
        std::optional<Filter> mn = filter(args, "a minification filter");
        if (!mn) return false;
        std::optional<Filter> mg = filter(args, "a magnification filter", true);
        if (!mg) return false;
        r.sampler.minFilter = *mn;
        r.sampler.magFilter = *mg;
        return args.end();
      }
      if (kw == "MINFILTER" || kw == "MAGFILTER") {
        bool mag = kw == "MAGFILTER";
        std::optional<Filter> f = filter(args, mag ? "a magnification filter" : "a minification filter", mag);
        if (!f) return false;
        (mag ? r.sampler.magFilter : r.sampler.minFilter) = *f;
        return args.end();
      }
    }
    if (kind == Kind::Shader) {
      if (kw == "VS" || kw == "FS") {
        std::optional<PathRef> p = readPath(args, kw == "VS" ? "a vertex shader path" : "a fragment shader path");
        if (!p) return false;
        (kw == "VS" ? r.vs : r.fs) = *p;
        return true;
      }
      if (kw == "UNIFORM" || kw == "ATTRIBUTE") return readBinding(args, r.bindings);
      const Token* next = args.peek();
      const bool countFollows = next && !next->text.empty() &&
                                std::isdigit(static_cast<unsigned char>(next->text[0]));
      if (kw == "STATES" || (kw == "STATE" && countFollows)) {
        Place at = args.keywordPlace();
        std::optional<long long> n = args.integer("the number of state lines");
        if (!n) return false;
        if (*n < 0 || *n > 16) {
          report_.error(at.line, at.col, at.length,
                        "STATES " + std::to_string(*n) + " is out of range: expected 0 to 16 state lines");
          return false;
        }
        if (r.statesCount) {
          report_.warning(at.line, at.col, at.length,
                          "a second STATES block in shader " + std::to_string(r.head.id) +
                              " (after its own states): ignored, with its " + std::to_string(*n) +
                              " state line(s)");
          r.orphanStates = *n;
          return args.end();
        }
        r.statesCount = *n;
        r.statesPlace = at;
        r.statesListed = true;
        return args.end();
      }
      if (kw == "STATE") {
        const Token* t = args.peek();
        ++r.stateLines;  // counted even when malformed, so STATES n is not also reported
        std::optional<std::string_view> w = args.word("a render state (CULLING, DEPTH_TEST, BLEND, ALPHA or ALPHA_TEST)");
        if (!w) return false;
        std::string s = upper(*w);
        if (s == "CULLING" || s == "CULL_FACE" || s == "CULL") r.states.culling = true;
        else if (s == "DEPTH_TEST" || s == "DEPTH") r.states.depthTest = true;
        else if (s == "BLEND" || s == "ALPHA") r.states.blend = true;
        else if (s == "ALPHA_TEST") r.states.alphaTest = true;
        else {
          Place at = args.placeOf(*t);
          report_.error(at.line, at.col, at.length,
                        "unknown render state '" + std::string(*w) +
                            "': expected CULLING, DEPTH_TEST, BLEND, ALPHA or ALPHA_TEST");
          return false;
        }
        if (r.statesPlace.line == 0) r.statesPlace = args.keywordPlace();
        r.statesListed = true;
        return args.end();
      }
      if (kw == "GL_CULL_FACE" || kw == "GL_DEPTH_TEST" || kw == "GL_BLEND") {
        const Token* t = args.peek();
        ++r.stateLines;  // counted even when malformed, so STATES n is not also reported
        std::optional<long long> on = args.integer("0 or 1");
        if (!on) return false;
        if (*on != 0 && *on != 1) {
          Place at = args.placeOf(*t);
          report_.error(at.line, at.col, at.length,
                        "expected 0 or 1 after " + kw + ", found " + std::to_string(*on));
          return false;
        }
        bool v = *on == 1;
        if (kw == "GL_CULL_FACE") r.states.culling = v;
        if (kw == "GL_DEPTH_TEST") {
          r.states.depthTest = v;
          r.depthTestLine = true;
        }
        if (r.statesPlace.line == 0) r.statesPlace = args.keywordPlace();
        if (kw == "GL_BLEND") {
          r.states.blend = v;
          r.blendLine = true;
        }
        r.statesListed = true;
        // The blend factors may follow on the same line.
        if (args.peek() && iequals(args.peek()->text, "GL_SRC_ALPHA")) return true;
        return args.end();
      }
      if (kw == "GL_SRC_ALPHA" && r.blendLine) {
        // Blend factors after a GL_BLEND line: only the usual pair is supported.
        const Token* dst = args.peek();
        if (!dst || !iequals(dst->text, "GL_ONE_MINUS_SRC_ALPHA")) {
          args.missing("GL_ONE_MINUS_SRC_ALPHA (the only blend factors supported)");
          return false;
        }
        args.word("");
        return args.end();
      }
    }
    Place at = args.keywordPlace();
    report_.error(at.line, at.col, at.length,
                  "unknown keyword '" + std::string(args.keyword().text) + "' in a " +
                      kindName(kind) + " record: expected " + expectedKeywords(kind));
    return false;
  }

  bool wrap(Args& args, bool keyword) {
    std::optional<std::string_view> w;
    const Token* t = keyword ? args.peek() : &args.keyword();
    if (keyword) {
      w = args.word("a wrap mode (REPEAT, CLAMP or MIRROR)");
      if (!w) return false;
    } else {
      w = args.keyword().text;
    }
    std::optional<Wrap> mode = wrapFromWord(*w);
    if (!mode) {
      Place at = args.placeOf(*t);
      if (iequals(*w, "LINEAR") || iequals(*w, "NEAREST")) {
        report_.warning(at.line, at.col, at.length,
                        upper(args.keyword().text) + " " + upper(*w) +
                            " is a filter, not a wrap mode (expected REPEAT, CLAMP or MIRROR): "
                            "using REPEAT");
        current_->sampler.wrap = Wrap::Repeat;
        return args.end();
      }
      report_.error(at.line, at.col, at.length,
                    "unknown wrap mode '" + std::string(*w) + "': expected REPEAT, CLAMP or MIRROR");
      return false;
    }
    current_->sampler.wrap = *mode;
    return args.end();
  }

  std::optional<Filter> filter(Args& args, const char* what, bool mag = false) {
    const Token* t = args.peek();
    std::optional<std::string_view> w = args.word(what);
    if (!w) return std::nullopt;
    std::optional<Filter> f = filterFromWord(*w);
    if (!f && !mag) {
      if ((f = joinedFilter(*w))) {
        Place at = args.placeOf(*t);
        report_.warning(at.line, at.col, at.length,
                        "'" + std::string(*w) + "' is not a GL filter name: read as " +
                            filterName(*f) + " (write that)");
      }
    }
    if (!f || (mag && *f != Filter::Nearest && *f != Filter::Linear)) {
      Place at = args.placeOf(*t);
      report_.error(at.line, at.col, at.length,
                    "unknown " + std::string(what).substr(2) + " '" + std::string(*w) + "': expected " +
                        (mag ? "NEAREST or LINEAR"
                             : "NEAREST, LINEAR, NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, "
                               "NEAREST_MIPMAP_LINEAR or LINEAR_MIPMAP_LINEAR"));
      return std::nullopt;
    }
    return f;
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
                         "; expected one per face (+X, -X, +Y, -Y, +Z, -Z)").c_str());
            return;
          }
          d.layout = CubeLayout::SixFiles;
          d.files = r.components;
        } else if (named > 0) {
          if (named != 6 || !r.files.empty()) {
            std::string missingFaces;
            for (size_t i = 0; i < 6; ++i)
              if (!r.named[i]) missingFaces += std::string(missingFaces.empty() ? "" : ", ") + kFaceNames[i];
            needFile(r, (r.files.empty() ? "line for the faces " + missingFaces +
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
                            std::to_string(r.stateLines) + " state line(s) follow in shader " + idText);
          return;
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
  into.push_back({attribute, std::string(name->text),
                  std::string(line.span(args.position(), line.tokens.size() - 1)),
                  args.placeOf(*name),
                  {line.number, first->col, last.col + last.width() - first->col}});
  args.skipToEnd();
  return true;
}

RmFile parseRm(std::string_view text, std::string_view file, Diagnostics& out) {
  return RmParser(text, file, out).run();
}

}  // namespace phong
