#include "formats/em.h"

#include <cfloat>
#include <cmath>
#include <optional>
#include <set>

#include "formats/keys.h"
#include "formats/sections.h"
#include "formats/text.h"
#include "formats/values.h"

namespace phong {
namespace {

enum class Section { Shaders, Fbo, Effects };

struct SectionInfo {
  const char* name;
  const char* spellings;  // keys.h's patterns
  Section kind;
};

constexpr SectionInfo kSections[] = {
    {"#Shaders", "SHADER*", Section::Shaders},
    {"#FBO", "FBO*", Section::Fbo},
    {"#Effects", "EFFECT*", Section::Effects},
};

const KeyTable<SectionInfo>& sectionTable() { return tableOf<kSections>("EM.txt section"); }

enum class Key {
  None,
  Id,
  Vs,
  Fs,
  Binding,
  NoFbo,
  Name,
  NoPasses,
  PassId,
  PassName,
  ShaderId,
  Colours,
  Depths,
  Target,
  OtherData,
  DataCount
};

// One key of a section: what it is, its canonical spelling, its spellings (keys.h's patterns),
// its value.
struct KeyRow {
  Key key;
  const char* name;
  const char* spellings;
  ValueSpec value;
  bool listed = true;  // named in the message about an unknown key
};

using namespace value;

// clang-format off
constexpr KeyRow kShaderKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::Vs, "VSFile", "VS FILE?|VERTEX SHADER? FILE?", path("a vertex shader path")},
    {Key::Fs, "FSFile", "FS FILE?|FRAGMENT SHADER? FILE?", path("a fragment shader path")},
    {Key::Binding, "UNIFORM", "UNIFORM", own("a uniform name and its meaning")},
    {Key::Binding, "ATTRIBUTE", "ATTRIBUTE", own("an attribute name and its meaning")},
};

constexpr KeyRow kFboKeys[] = {
    {Key::NoFbo, "NoFBO", "#FBO", count("the number of FBOs")},
};

constexpr KeyRow kEffectKeys[] = {
    {Key::Id, "ID", "ID", id(), false},
    {Key::Name, "Name", "EFFECT? NAME", path("an effect name")},
    {Key::NoPasses, "NoPasses", "#PASS", count("the number of passes")},
    {Key::PassId, "PassID", "PASS ID", id("a pass ID")},
    {Key::PassName, "PassName", "PASS NAME", path("a pass name")},
    {Key::ShaderId, "ShaderID", "SHADER ID", id("a shader ID")},
    {Key::Colours, "Textures", "TEXTURE*|COLOR ~ TEXTURE*", own("input textures")},
    {Key::Depths, "DepthTextures", "DEPTH ~ TEXTURE*|DEPTH*", own("input depth textures")},
    {Key::Target, "Target", "TARGET",
     integer("a target (0 is the screen, 1 and up an FBO)", Range::from(0, kMaxFbos))},
    {Key::OtherData, "OtherData", "OTHER DATA", own("one or more numbers")},
    {Key::DataCount, "NoOtherData", "#OTHER DATA", count("the number of OtherData values"), false},
};
// clang-format on

const KeyTable<KeyRow>& keysOf(Section section) {
  switch (section) {
    case Section::Shaders:
      return tableOf<kShaderKeys>("EM.txt #Shaders");
    case Section::Fbo:
      return tableOf<kFboKeys>("EM.txt #FBO");
    case Section::Effects:
      break;
  }
  return tableOf<kEffectKeys>("EM.txt #Effects");
}

std::string expectedKeys(Section section) {
  return keyList(keysOf(section).rows(), [](const KeyRow& r) { return r.listed; }) +
         (section == Section::Fbo ? " n" : "");
}

// "----", "====", "*****": lines that only separate.
bool isSeparator(const Line& line) {
  const Token& t = line.tokens[0];
  return !t.quoted && t.text.size() >= 2 &&
         t.text.find_first_not_of("-=*~_") == std::string_view::npos;
}

bool allNumbers(const Line& line) {
  for (const Token& t : line.tokens) {
    double v = 0;
    if (t.quoted || parseDouble(t.text, v) == NumberStatus::NotANumber) return false;
  }
  return true;
}

// A key as written, without its colon ("Textures:" -> Textures).
std::string keyAsWritten(const Token& t) {
  std::string_view k = t.text;
  if (k.size() > 1 && k.back() == ':') k.remove_suffix(1);
  return std::string(k);
}

std::string inputText(const PassInput& in) {
  if (in.kind == InputKind::None) return "0";
  return std::to_string(in.fbo) + (in.kind == InputKind::Colour ? "c" : "d");
}

// An "OtherData: n" line that may be the count of the number lines that follow.
struct DataCount {
  long long count = 0;
  Place at;               // the count
  bool counting = false;  // number lines followed
  long long numbers = 0;
};

struct PendingShader {
  RecordHead head;
  std::optional<PathRef> vs, fs;
  std::vector<BindingLine> bindings;
};

struct PendingPass {
  EmPass pass;
  std::array<PassInput, kPassInputs> colours{}, depths{};
  std::optional<Place> coloursLine, depthsLine, nameLine, shaderLine, targetLine, dataLine;
  std::string coloursKey, depthsKey;  // as spelt, for messages
  std::optional<DataCount> dataCount;
  std::optional<DataCount> dataDeclared;  // a count of the OtherData values under its own key
  std::optional<Place> dataCountLine;
  std::string dataCountKey;  // as spelt, for messages
};

struct PendingEffect {
  EmEffect effect;
  std::optional<Place> nameLine;
  std::optional<long long> noPasses;
  Place noPassesAt;
  long long passLines = 0;  // PassID lines, malformed ones too
  std::optional<PendingPass> pass;
  bool skipPass = false;        // the lines of a pass whose ID was malformed
  bool reportedNoPass = false;  // a pass line before any PassID was reported
};

class EmParser : public SectionReader {
 public:
  EmParser(std::string_view text, std::string_view file, Diagnostics& out)
      : SectionReader(text, file, out, "#Shaders: 1") {}

  EmFile run() {
    read();
    checkReferences();
    return std::move(em_);
  }

 private:
  bool ignored(const Line& line) const override { return isSeparator(line); }

  void startSection(const Line& line) override {
    section_ = open(line, sectionTable(), "EM.txt",
                    keyList(sectionTable().rows(), [](const SectionInfo&) { return true; }));
    if (!section_ || section_->kind != Section::Fbo) return;
    fboHeader_ = Place{line.number, line.tokens[0].col, line.endCol() - line.tokens[0].col};
    if (header().count) {
      const Place at{line.number, header().countCol,
                     static_cast<int>(std::to_string(*header().count).size())};
      setFboCount(*header().count, at, header().spelled + ": ");
    }
  }

  void sectionLine(const Line& line) override {
    switch (section_->kind) {
      case Section::Shaders:
        return shaderLine(line);
      case Section::Fbo:
        return fboLine(line);
      case Section::Effects:
        return effectLine(line);
    }
  }

  void endSection() override {
    switch (section_->kind) {
      case Section::Shaders:
        endShader();
        checkCount(records(), ": ");
        return;
      case Section::Fbo:
        if (!fboGiven_ && fboHeader_.line > 0)
          report_.error(fboHeader_.line, fboHeader_.col, fboHeader_.length,
                        header().spelled + " gives no FBO count: expected a 'NoFBO n' line (or '" +
                            header().spelled + ": n')");
        fboHeader_ = {};
        return;
      case Section::Effects:
        endEffect();
        checkCount(records(), ": ");
        return;
    }
  }

  Place placeFrom(const Line& line, size_t first) const {
    return {line.number, line.tokens[first].col, line.endCol() - line.tokens[first].col};
  }

  // A record's ID line: the record's head, and `first`, the token its statements start at (past
  // the line's end when the rest is a label).
  std::optional<RecordHead> recordLine(const Line& line, size_t& first) {
    Args args(line, 0, report_);
    std::optional<RecordHead> head = startRecord(line, args, Purpose::General);
    if (!head) return std::nullopt;
    first = args.position();
    if (first >= line.tokens.size() || !keyAt(line, first)) {
      head->label = labelOf(line, first);
      first = line.tokens.size();
    }
    return head;
  }

  // The key at token `k` of `line`, in words as many as it is written in (`last`), or nullptr.
  const KeyRow* keyAt(const Line& line, size_t k, size_t& last) const {
    return keysOf(section_->kind).match(line, k, last);
  }
  bool keyAt(const Line& line, size_t k) const {
    size_t last = 0;
    return keyAt(line, k, last) != nullptr;
  }
  bool keyNext(const Args& args) const { return keyAt(args.line(), args.position()); }

  // Runs `statement` over the line's statements from token `k`, until one fails.
  template <class Statement>
  void statements(const Line& line, size_t k, Statement statement) {
    while (k < line.tokens.size()) {
      size_t last = k;
      const KeyRow* row = keyAt(line, k, last);
      Args args(line, k, last, report_);
      if (!row) {
        // A key of the author's own program: skipped up to the next key.
        if (!unknownKey(args)) return;
        for (++k; k < line.tokens.size() && !keyAt(line, k);) ++k;
        continue;
      }
      // "Target : 2": a colon written apart.
      if (args.peek() && !args.peek()->quoted && args.peek()->text == ":") args.word("");
      if (!(this->*statement)(args, *row)) return;
      k = args.position();
    }
  }

  // The end of the line, or the next statement's key on it; else reported.
  bool endOrKey(Args& args) const { return keyNext(args) || args.end(); }

  const char* recordName() const {
    switch (section_->kind) {
      case Section::Shaders:
        return "an EM shader record";
      case Section::Effects:
        return "an effect record";
      case Section::Fbo:
        break;
    }
    return "#FBO";
  }

  bool unknownKey(const Args& args) {
    const std::string where =
        section_->kind == Section::Fbo ? header().spelled : std::string(recordName());
    std::string hint = didYouMean(keysOf(section_->kind).near(args.keyword().text));
    for (const SectionInfo& other : kSections)
      if (hint.empty() && other.kind != section_->kind && keysOf(other.kind).find(args.keyword()))
        hint = "'" + std::string(args.keyword().text) + "' is a key of " + other.name;
    return SectionReader::unknownKey(args, "key", where, expectedKeys(section_->kind), hint);
  }

  // The value of `row`'s statement, read as the row says (values.h); nothing when it is
  // malformed, which is reported. A file path ends at the next key; a name is the rest of the
  // line as written, as it may hold key words ("Depth Texture View"). The line goes on to its
  // end or to the next key (endOrKey).
  std::optional<Value> valueOf(Args& args, const KeyRow& row) {
    ReadOptions options;
    options.toEnd = false;
    if (row.key == Key::Vs || row.key == Key::Fs)
      options.stopsAt = [&](size_t k) { return keyAt(args.line(), k); };
    return readValue(args, row.value, keywordOf(args.keyword()), options);
  }

  static PathRef pathOf(const Value& v) { return PathRef{v.text, v.at}; }

  // A key the record takes once: false (reported, with a note at the first) when it is a second.
  bool once(std::optional<Place>& seen, const Args& args, const std::string& record) {
    const Place at = args.keywordPlace();
    if (seen) {
      report_.error(
          at.line, at.col, at.length,
          "a second " + keywordOf(args.keyword()) + " line in " + record + ": expected one");
      report_.note(seen->line, seen->col, seen->length, "the first is here");
      return false;
    }
    seen = at;
    return true;
  }

  // ---- #Shaders ----

  void shaderLine(const Line& line) {
    size_t last = 0;
    const KeyRow* row = keyAt(line, 0, last);
    const Key k0 = row ? row->key : Key::None;
    size_t first = 0;
    if (k0 == Key::Id) {
      endShader();
      std::optional<RecordHead> head = recordLine(line, first);
      if (!head) return;
      shader_.emplace();
      shader_->head = std::move(*head);
      definedShaders_.insert(shader_->head.id);
    } else if (!shader_) {
      needRecord(line, "an EM shader record");
      return;
    }
    if (first == 0 && k0 == Key::None && notes(placeFrom(line, 0))) return;
    statements(line, first, &EmParser::shaderStatement);
  }

  bool shaderStatement(Args& args, const KeyRow& row) {
    PendingShader& s = *shader_;
    const std::string record = "shader " + std::to_string(s.head.id);
    switch (row.key) {
      case Key::Vs:
      case Key::Fs: {
        const bool vs = row.key == Key::Vs;
        std::optional<PathRef>& into = vs ? s.vs : s.fs;
        if (into) {
          const Place at = args.keywordPlace();
          report_.error(at.line, at.col, at.length,
                        record + " has a second " + (vs ? "vertex" : "fragment") +
                            " shader line: expected one");
          report_.note(into->place.line, into->place.col, into->place.length, "the first is here");
          return false;
        }
        std::optional<Value> v = valueOf(args, row);
        if (v) into = pathOf(*v);
        return v.has_value();
      }
      case Key::Binding:
        return readBinding(args, s.bindings);
      default:  // ID past a record's start
        return unexpected(args);
    }
  }

  // A key of this section where it does not belong ("VS a.vs ID 1": an ID starts a line).
  bool unexpected(const Args& args) {
    const Place at = args.keywordPlace();
    report_.error(at.line, at.col, at.length,
                  "unknown key '" + std::string(args.keyword().text) + "' in " + recordName() +
                      ": expected " + expectedKeys(section_->kind));
    return false;
  }

  void endShader() {
    if (!shader_) return;
    PendingShader s = std::move(*shader_);
    shader_.reset();
    if (!s.vs || !s.fs) {
      report_.error(
          s.head.place.line, s.head.place.col, 2,
          "shader " + std::to_string(s.head.id) + " has no " +
              (!s.vs ? "VSFile line: expected VSFile path" : "FSFile line: expected FSFile path"));
      return;
    }
    EmShaderDesc d{s.head, *s.vs, *s.fs, std::move(s.bindings)};
    if (newId(em_.shaders, d.head,
              "duplicate shader ID " + std::to_string(d.head.id) + " in " + header().spelled))
      em_.shaders.push_back(std::move(d));
  }

  // ---- #FBO ----

  void setFboCount(long long n, const Place& at, const std::string& spelled) {
    if (fboGiven_) {
      if (n == em_.fboCount && em_.fboPlace.line == fboHeader_.line) return;  // #FBO: 3, NoFBO 3
      report_.error(
          at.line, at.col, at.length,
          spelled + std::to_string(n) + ": a second FBO count, expected one" +
              (n != em_.fboCount ? " (the first says " + std::to_string(em_.fboCount) + ")"
                                 : std::string()));
      report_.note(em_.fboPlace.line, em_.fboPlace.col, em_.fboPlace.length, "the first is here");
      return;
    }
    fboGiven_ = true;
    if (n > kMaxFbos) {
      report_.error(at.line, at.col, at.length,
                    spelled + std::to_string(n) + " is out of range: expected 0 to " +
                        std::to_string(kMaxFbos) + " FBOs");
      n = kMaxFbos;
    }
    em_.fboCount = static_cast<int>(n);
    em_.fboPlace = at;
  }

  void fboLine(const Line& line) {
    size_t last = 0;
    const KeyRow* row = keyAt(line, 0, last);
    Args args(line, 0, last, report_);
    if (!row) {
      unknownKey(args);
      return;
    }
    if (args.peek() && !args.peek()->quoted && args.peek()->text == ":") args.word("");
    std::optional<Value> n = valueOf(args, *row);
    if (!n) return;
    setFboCount(n->integer, n->at, std::string(args.keyword().text) + " ");
    args.end();
  }

  // ---- #Effects ----

  std::string effectName(const EmEffect& e) const {
    return "effect " + std::to_string(e.head.id) + (e.name.empty() ? "" : " (" + e.name + ")");
  }

  std::string passName(const EmPass& p, const EmEffect& e) const {
    return "pass " + std::to_string(p.id) + (p.name.empty() ? "" : " (" + p.name + ")") + " of " +
           effectName(e);
  }
  std::string passName(const EmPass& p) const { return passName(p, effect_->effect); }

  void effectLine(const Line& line) {
    if (effect_ && effect_->pass && (effect_->pass->dataCount || effect_->pass->dataDeclared) &&
        allNumbers(line)) {
      dataLine(line);
      return;
    }
    endData();
    size_t last = 0;
    const KeyRow* row = keyAt(line, 0, last);
    const Key k0 = row ? row->key : Key::None;
    size_t first = 0;
    if (k0 == Key::Id) {
      endEffect();
      std::optional<RecordHead> head = recordLine(line, first);
      if (!head) return;
      effect_.emplace();
      effect_->effect.head = std::move(*head);
    } else if (!effect_) {
      needRecord(line, "an effect record");
      return;
    }
    if (first == 0 && k0 == Key::None && notes(placeFrom(line, 0))) return;
    statements(line, first, &EmParser::effectStatement);
  }

  bool effectStatement(Args& args, const KeyRow& row) {
    PendingEffect& e = *effect_;
    switch (row.key) {
      case Key::Name: {
        if (!once(e.nameLine, args, effectName(e.effect))) return false;
        std::optional<Value> name = valueOf(args, row);
        if (!name) return false;
        e.effect.name = name->text;
        e.effect.namePlace = name->at;
        return true;
      }
      case Key::NoPasses: {
        std::optional<Value> v = valueOf(args, row);
        if (!v) return false;
        const Place at = v->at;
        if (e.noPasses) {
          report_.error(at.line, at.col, at.length,
                        "a second NoPasses line in " + effectName(e.effect) + ": expected one");
          report_.note(e.noPassesAt.line, e.noPassesAt.col, e.noPassesAt.length,
                       "the first is here");
          return false;
        }
        e.noPasses = v->integer;
        e.noPassesAt = at;
        return endOrKey(args);
      }
      case Key::PassId:
        return startPass(args, row);
      case Key::PassName:
      case Key::ShaderId:
      case Key::Colours:
      case Key::Depths:
      case Key::Target:
      case Key::OtherData:
      case Key::DataCount:
        if (!e.pass) {
          if (!e.skipPass && !e.reportedNoPass) {
            const Place at = args.keywordPlace();
            report_.error(at.line, at.col, at.length,
                          "expected 'PassID n' to start a pass of " + effectName(e.effect) +
                              ", found '" + std::string(args.keyword().text) + "'");
          }
          e.reportedNoPass = true;
          return false;
        }
        return passStatement(args, row);
      default:
        return unexpected(args);
    }
  }

  bool startPass(Args& args, const KeyRow& row) {
    PendingEffect& e = *effect_;
    endPass();
    ++e.passLines;  // a pass, even when its ID is malformed: NoPasses stays quiet
    std::optional<Value> v = valueOf(args, row);
    e.skipPass = !v;
    e.reportedNoPass = false;
    if (!v) return false;
    const IdRef& id = v->id;
    e.pass.emplace();
    EmPass& p = e.pass->pass;
    p.id = id.id;
    const Place kw = args.keywordPlace();
    p.place = {kw.line, kw.col, args.line().endCol() - kw.col};
    if (args.atEnd() || !keyNext(args)) {
      p.label = labelOf(args.line(), args.position());
      args.skipToEnd();
    }
    for (const EmPass& before : e.effect.passes)
      if (before.id == p.id) {
        report_.warning(id.place.line, id.place.col, id.place.length,
                        "pass ID " + std::to_string(p.id) + " repeats in " + effectName(e.effect) +
                            " (first at line " + std::to_string(before.place.line) +
                            "): read as another pass; passes run in the order written");
        break;
      }
    return true;
  }

  bool passStatement(Args& args, const KeyRow& row) {
    PendingPass& pp = *effect_->pass;
    EmPass& p = pp.pass;
    switch (row.key) {
      case Key::PassName: {
        if (!once(pp.nameLine, args, passName(p))) return false;
        std::optional<Value> name = valueOf(args, row);
        if (!name) return false;
        p.name = name->text;
        return true;
      }
      case Key::ShaderId: {
        if (!once(pp.shaderLine, args, passName(p))) return false;
        std::optional<Value> v = valueOf(args, row);
        if (!v) return false;
        p.shader = v->id.id;
        p.shaderPlace = v->at;
        return endOrKey(args);
      }
      case Key::Colours:
      case Key::Depths:
        return readInputs(args, row.key == Key::Depths);
      case Key::Target: {
        if (!once(pp.targetLine, args, passName(p))) return false;
        std::optional<Value> v = valueOf(args, row);
        if (!v) return false;
        p.target = static_cast<int>(v->integer);
        p.targetPlace = v->at;
        return endOrKey(args);
      }
      case Key::DataCount: {
        if (!once(pp.dataCountLine, args, passName(p))) return false;
        std::optional<Value> v = valueOf(args, row);
        if (!v) return false;
        pp.dataDeclared = DataCount{v->integer, v->at};
        pp.dataCountKey = keyAsWritten(args.keyword());
        return endOrKey(args);
      }
      case Key::OtherData: {
        // Under a count of their own, the values may take several lines.
        if (!pp.dataDeclared && !once(pp.dataLine, args, passName(p))) return false;
        const Token* first = args.peek();
        const size_t before = p.data.size();
        while (!args.atEnd() && !keyNext(args)) {
          const Token* t = args.peek();
          std::optional<float> v = args.number("an effect parameter");
          if (!v) return false;
          p.data.push_back({*v, args.placeOf(*t)});
        }
        if (p.data.size() == before) {
          args.missing("one or more numbers");
          return false;
        }
        long long count = 0;
        if (!pp.dataDeclared && p.data.size() == 1 && args.atEnd() &&
            parseInteger(first->text, count) && count >= 0)
          pp.dataCount = DataCount{count, args.placeOf(*first)};
        return true;
      }
      default:
        return false;
    }
  }

  // One of the number lines after "OtherData: n", or after a count of the values of its own.
  void dataLine(const Line& line) {
    PendingPass& pp = *effect_->pass;
    if (!pp.dataCount) {
      for (const Token& t : line.tokens) {
        double v = 0;
        if (parseDouble(t.text, v) != NumberStatus::Ok || std::fabs(v) > double(FLT_MAX)) {
          report_.error(line.number, t.col, t.width(),
                        "expected an effect parameter (a finite number) after " +
                            upper(pp.dataCountKey) + ", found '" + std::string(t.text) + "'");
          continue;
        }
        pp.pass.data.push_back({static_cast<float>(v), {line.number, t.col, t.width()}});
      }
      return;
    }
    DataCount& c = *pp.dataCount;
    if (!c.counting) pp.pass.data.clear();  // n was the count, not a value
    c.counting = true;
    for (const Token& t : line.tokens) {
      ++c.numbers;
      double v = 0;
      if (parseDouble(t.text, v) != NumberStatus::Ok || std::fabs(v) > double(FLT_MAX)) {
        report_.error(line.number, t.col, t.width(),
                      "expected an effect parameter (a finite number) after OTHERDATA, found '" +
                          std::string(t.text) + "'");
        continue;
      }
      pp.pass.data.push_back({static_cast<float>(v), {line.number, t.col, t.width()}});
    }
  }

  void endData() {
    if (!effect_ || !effect_->pass || !effect_->pass->dataCount) return;
    const DataCount c = *effect_->pass->dataCount;
    effect_->pass->dataCount.reset();
    if (c.counting && c.numbers != c.count)
      report_.error(c.at.line, c.at.col, c.at.length,
                    "OtherData: " + std::to_string(c.count) + " but " + std::to_string(c.numbers) +
                        " number(s) follow in " + passName(effect_->pass->pass));
  }

  // "Nc", "Nd", a bare FBO number (colour on a colour line, depth on a depth line), "0" or "00".
  std::optional<PassInput> readInput(const Token& t, const Args& args, bool depthLine) {
    const Line& line = args.line();
    const Place at{line.number, t.col, t.width()};
    std::string_view s = t.text;
    if (!t.quoted && !s.empty() && s.find_first_not_of('0') == std::string_view::npos)
      return PassInput{InputKind::None, 0, at};
    InputKind kind = depthLine ? InputKind::Depth : InputKind::Colour;
    if (!s.empty() && (s.back() == 'c' || s.back() == 'C' || s.back() == 'd' || s.back() == 'D')) {
      kind = s.back() == 'c' || s.back() == 'C' ? InputKind::Colour : InputKind::Depth;
      s.remove_suffix(1);
    }
    const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
    long long n = 0;
    if (t.quoted || !digits || (s.size() < 10 && parseInteger(s, n) && n == 0)) {
      report_.error(at.line, at.col, at.length,
                    "expected Nc, Nd or 0 (FBO N's colour, its depth, or none) after " +
                        keywordOf(args.keyword()) + ", found '" + std::string(t.text) + "'" +
                        (digits ? ": FBO 0 is the screen, which no pass reads" : ""));
      return std::nullopt;
    }
    if (s.size() >= 10 || !parseInteger(s, n) || n > kMaxFbos) {
      report_.error(at.line, at.col, at.length,
                    "FBO " + std::string(s) + " is out of range: a file has at most " +
                        std::to_string(kMaxFbos) + " FBOs");
      return std::nullopt;
    }
    return PassInput{kind, static_cast<int>(n), at};
  }

  bool readInputs(Args& args, bool depthLine) {
    PendingPass& pp = *effect_->pass;
    if (!once(depthLine ? pp.depthsLine : pp.coloursLine, args, passName(pp.pass))) return false;
    (depthLine ? pp.depthsKey : pp.coloursKey) = keyAsWritten(args.keyword());
    std::array<PassInput, kPassInputs>& into = depthLine ? pp.depths : pp.colours;
    size_t n = 0;
    const Line& line = args.line();
    while (!args.atEnd() && !keyNext(args)) {
      const Token& t = *args.peek();
      if (n == kPassInputs) {
        size_t more = n;
        while (!args.atEnd() && !keyNext(args)) {
          ++more;
          args.word("");
        }
        report_.error(line.number, t.col, t.width(),
                      "expected 3 inputs after " + keywordOf(args.keyword()) +
                          " (Nc, Nd or 0, one per texture unit), found " + std::to_string(more));
        return false;
      }
      std::optional<PassInput> in = readInput(t, args, depthLine);
      if (!in) return false;
      into[n++] = *in;
      args.word("");
    }
    if (n < kPassInputs) {
      report_.error(line.number, args.atEnd() ? line.endCol() : args.peek()->col, 1,
                    "expected 3 inputs after " + keywordOf(args.keyword()) +
                        " (Nc, Nd or 0, one per texture unit), found " + std::to_string(n));
      return false;
    }
    return true;
  }

  // The colour and depth lines as one list of inputs; a depth input at a unit the colour line
  // also fills moves to the first free unit, or is dropped when none is.
  void mergeInputs(PendingPass& pp) {
    std::array<PassInput, kPassInputs>& in = pp.pass.inputs;
    in = pp.colours;
    std::vector<size_t> clashes;
    for (size_t i = 0; i < kPassInputs; ++i) {
      const PassInput& d = pp.depths[i];
      if (d.kind == InputKind::None) continue;
      if (in[i].kind == InputKind::None)
        in[i] = d;
      else if (in[i].kind != d.kind || in[i].fbo != d.fbo)
        clashes.push_back(i);
    }
    for (size_t i : clashes) {
      const PassInput& d = pp.depths[i];
      size_t free = 0;
      while (free < kPassInputs && in[free].kind != InputKind::None) ++free;
      std::string how = free < kPassInputs
                            ? "read at unit " + std::to_string(free) + ", the first free one"
                            : "dropped: all three units are taken";
      report_.warning(d.place.line, d.place.col, d.place.length,
                      "unit " + std::to_string(i) + " of " + passName(pp.pass) +
                          " has two inputs, " + inputText(in[i]) + " on the " + pp.coloursKey +
                          " line (line " + std::to_string(in[i].place.line) + ") and " +
                          inputText(d) + " on the " + pp.depthsKey +
                          " line: one per texture unit, so " + inputText(d) + " is " + how);
      if (free < kPassInputs) in[free] = d;
    }
  }

  void endPass() {
    endData();
    PendingEffect& e = *effect_;
    if (!e.pass) return;
    PendingPass pp = std::move(*e.pass);
    e.pass.reset();
    const Place& at = pp.pass.place;
    if (!pp.shaderLine)
      report_.error(at.line, at.col, at.length,
                    passName(pp.pass) + " has no ShaderID line: expected ShaderID n");
    if (!pp.targetLine)
      report_.error(
          at.line, at.col, at.length,
          passName(pp.pass) + " has no Target line: expected Target: 0 (the screen) or N (FBO N)");
    if (const std::optional<DataCount>& c = pp.dataDeclared;
        c && static_cast<size_t>(c->count) != pp.pass.data.size())
      report_.error(c->at.line, c->at.col, c->at.length,
                    pp.dataCountKey + " " + std::to_string(c->count) + " but " +
                        std::to_string(pp.pass.data.size()) + " OtherData number(s) follow in " +
                        passName(pp.pass));
    mergeInputs(pp);
    e.effect.passes.push_back(std::move(pp.pass));
  }

  void endEffect() {
    if (!effect_) return;
    endPass();
    PendingEffect e = std::move(*effect_);
    const RecordHead head = e.effect.head;
    if (e.noPasses && *e.noPasses != e.passLines)
      report_.error(e.noPassesAt.line, e.noPassesAt.col, e.noPassesAt.length,
                    "NoPasses: " + std::to_string(*e.noPasses) + " but " +
                        std::to_string(e.passLines) + " pass(es) follow in " +
                        effectName(e.effect));
    else if (e.passLines == 0)
      report_.error(head.place.line, head.place.col, 2,
                    effectName(e.effect) +
                        " has no passes: expected 'NoPasses: n' and n passes, each 'PassID k', "
                        "'ShaderID s', 'Textures: a, b, c' and 'Target: t'");
    if (newId(em_.effects, head,
              "duplicate effect ID " + std::to_string(head.id) + " in " + header().spelled))
      em_.effects.push_back(std::move(e.effect));
    effect_.reset();
  }

  // ---- What the sections say of each other ----

  std::string pastCount(int fbo) const {
    if (!fboGiven_)
      return "FBO " + std::to_string(fbo) +
             " does not exist: the file has no FBO count (expected '#FBO' and 'NoFBO n')";
    return "FBO " + std::to_string(fbo) + " is past NoFBO " + std::to_string(em_.fboCount) +
           ": expected " +
           (em_.fboCount == 0 ? std::string("no FBO") : "1 to " + std::to_string(em_.fboCount));
  }

  void checkReferences() {
    std::vector<int> ids;
    for (const EmShaderDesc& s : em_.shaders) ids.push_back(s.head.id);
    for (EmEffect& e : em_.effects)
      for (EmPass& p : e.passes) {
        const std::string pass = passName(p, e);
        if (p.shaderPlace.line > 0 && !findEmShader(em_, p.shader) &&
            !definedShaders_.count(p.shader))
          report_.error(p.shaderPlace.line, p.shaderPlace.col, p.shaderPlace.length,
                        "ShaderID " + std::to_string(p.shader) + " in " + pass +
                            " names no shader of #Shaders (shader IDs defined: " + joinIds(ids) +
                            ")");
        if (p.target > em_.fboCount) {
          report_.error(p.targetPlace.line, p.targetPlace.col, p.targetPlace.length,
                        "Target: " + pastCount(p.target) + " (or 0 for the screen)");
          p.target = 0;
        }
        for (PassInput& in : p.inputs) {
          if (in.kind == InputKind::None) continue;
          if (in.fbo > em_.fboCount) {
            report_.error(in.place.line, in.place.col, in.place.length, pastCount(in.fbo));
            in = PassInput{InputKind::None, 0, in.place};
          } else if (in.fbo == p.target) {
            report_.error(in.place.line, in.place.col, in.place.length,
                          pass + " reads FBO " + std::to_string(in.fbo) + " (" + inputText(in) +
                              "), which it writes (Target: " + std::to_string(p.target) +
                              "): expected an input from another FBO");
            report_.note(p.targetPlace.line, p.targetPlace.col, p.targetPlace.length,
                         "the pass writes FBO " + std::to_string(p.target) + " here");
          }
        }
      }
  }

  EmFile em_;
  const SectionInfo* section_ = nullptr;
  std::optional<PendingShader> shader_;
  std::optional<PendingEffect> effect_;
  std::set<int> definedShaders_;  // every shader record's ID, those with errors too
  bool fboGiven_ = false;
  Place fboHeader_;  // the open #FBO section's header
};

}  // namespace

EmFile parseEm(std::string_view text, std::string_view file, Diagnostics& out) {
  return EmParser(text, file, out).run();
}

std::vector<KeyPattern> emKeyPatterns() {
  std::vector<KeyPattern> out;
  addPatterns(out, "EM.txt section", sectionTable().rows());
  for (const SectionInfo& section : kSections)
    addPatterns(out, std::string("EM.txt ") + section.name, keysOf(section.kind).rows());
  return out;
}

const EmShaderDesc* findEmShader(const EmFile& em, int id) {
  for (const EmShaderDesc& s : em.shaders)
    if (s.head.id == id) return &s;
  return nullptr;
}

}  // namespace phong
