// SM.txt's keywords: every spelling of every record's keywords, in one table that the reader
// (sm.cpp) looks lines up in and the writer (sm_edit.h: `phong set`, `--set`, the panel's Save)
// edits fields by.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "formats/keys.h"
#include "formats/rm.h"
#include "formats/text.h"
#include "formats/values.h"

namespace phong {

enum class SmSection { None, Objects, Lights, Camera, Fog };

// The sections a header may name, spelt by keys.h's rules, and for an object section what its
// objects are for (#Skybox).
struct SmSectionInfo {
  const char* name;
  const char* spellings;
  SmSection section;
  Purpose purpose;
};
const KeyTable<SmSectionInfo>& smSections();
// The section `headerName` names, or None.
SmSection smSectionOf(std::string_view headerName, Purpose* purpose = nullptr);

// What a line is about: an object or light record (by ID), the camera, the scene's ambient light
// (AMBIENTCOLOR / AMBIENTWEIGHT lines of #LIGHTS, outside its lights) or the scene's fog.
enum class SmRecord { Object, Light, Camera, Ambient, Fog };
// As keys name it: "object", "light", "camera", "ambient", "fog".
const char* smRecordName(SmRecord record);
// What a section's lines are about (objects in an object list, and outside any section).
SmRecord smRecordIn(SmSection section);

// What a keyword's line gives: the reader stores each in its own place. In groups:
// clang-format off
enum class SmKey {
  // Objects
  Model, Shader, HeightMap, Position, Rotation, Scale, Tiling, Visible, AmbientWeight, Label,
  SpecularPower, Reflectivity, RefractionIndex, FireDmax, HeightScale, TextureCount, Texture,
  CubeCount, Cube, LightCount, Light, ParameterCount, CastShadow, ReceiveShadow,
  // Objects and the scene's fog
  FogColor, FogStart, FogRange,
  // Lights (and Position, Speed for the camera, AmbientWeight for the ambient light)
  PosDir, LightType, Color, SpecularColor, Motion, Radius, Speed, SpotDirection, SpotAngle, Range,
  Shadow, ShadowSize, ShadowSoftness, Object, LightsCount,
  // The camera
  Target, Up, Near, Far, Fov, Aspect, TurnSpeed,
  // The ambient light
  AmbientColor,
};
// clang-format on

// How the reader takes a keyword's lines, and whether the writer edits them.
enum class SmUse {
  Field,      // a value the writer edits; a later line replaces an earlier one
  FieldOnce,  // a value the writer edits, given once: a second line in a record is an error
  CountOnce,  // how many lines of a list follow (NUM_TEXTURES 2), given once
  Count,      // how many records the section holds (LIGHTSCOUNT 2), in place of the header's
  List,       // one line of a list (TEXTURE 0)
};

// One keyword of a record.
struct SmField {
  SmKey key;
  // As keys name a field (light.1.COLOR) and as messages name the keyword: upper case.
  const char* name;
  // Its spellings in a file: keys.h's patterns, of which the first is plain words, the spelling
  // written when a record lacks the field. Keys may use these too.
  const char* spellings;
  SmUse use = SmUse::Field;
  // What its line gives, as the reader reads it and the writer checks an edit.
  ValueSpec value = value::number("a number");
  bool parameter = false;           // an object's specific parameter (NUM_SPECIFIC_PARAMETER)
  const char* mixedCase = nullptr;  // written in a file whose keywords are such: AmbientColor

  constexpr bool edited() const { return use == SmUse::Field || use == SmUse::FieldOnce; }
  constexpr bool once() const { return use == SmUse::FieldOnce || use == SmUse::CountOnce; }
  // The first spelling, its words joined by '_': NUM TEXTURES is written NUM_TEXTURES.
  std::string writtenKeyword() const {
    std::string s(std::string_view(spellings).substr(0, std::string_view(spellings).find('|')));
    for (char& c : s)
      if (c == ' ') c = '_';
    return s;
  }
};

// Every keyword of `record`: its fields (what the writer edits) first, then its counts and lists.
std::span<const SmField> smKeywords(SmRecord record);
// The fields of `record`.
std::span<const SmField> smFields(SmRecord record);
// The keyword of `record` that `keyword` (as written in a file) spells, or nullptr.
const SmField* findSmKeyword(SmRecord record, std::string_view keyword);
// The field of `record` that `keyword` names in a file, or with `asKey` in a key (light.1.COLOR),
// which may also use the field's name.
const SmField* findSmField(SmRecord record, std::string_view keyword, bool asKey);
// The fog field a line outside #FOG gives (FOG_START 10 in #CAMERA or #LIGHTS), or nullptr.
const SmField* findHeaderlessFog(std::string_view keyword);

// The keyword a line in a section of `record`s starts with: its first word as keywordOf reads it,
// or, for a keyword written in several words ("MOVING SPEED 10", "NUM TEXTURES 2"), the way
// the table writes it (SPEED, NUM_TEXTURES). `last` is set to the index of its last token.
// #LIGHTS lines may hold the ambient light's keywords and fog's; #CAMERA lines fog's.
std::string smKeywordOf(SmRecord record, const Line& line, size_t& last);

// The keywords an unknown keyword's message suggests for an object, light, camera or fog line:
// "POS/DIR, TYPE, ... or OBJECT".
std::string smKeywordHint(SmRecord record);
// For an unknown keyword of `record`: "did you mean 'X'?" when it is close to one, or the record
// that reads it when it is another record's; else "".
std::string smNearKeyword(SmRecord record, const Token& keyword);

// The rows of the tables, for the spelling test: sections, each record's keywords, the words.
std::vector<KeyPattern> smKeyPatterns();

}  // namespace phong
