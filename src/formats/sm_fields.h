// The fields of SM.txt's records that hold one value each, with every spelling the reader takes:
// what `phong set`, `--set` and the panel's Save write (sm_edit.h).
#pragma once

#include <span>
#include <string_view>

#include "formats/rm.h"

namespace phong {

enum class SmSection { None, Objects, Lights, Camera, Fog };

// The sections a header may name (its upper-case name without blanks, "LIGHTS"), and for an
// object section what its objects are for (#Skybox).
struct SmSectionInfo {
  const char* name;
  SmSection section;
  Purpose purpose;
};
std::span<const SmSectionInfo> smSections();
// The section `headerName` names, or None.
SmSection smSectionOf(std::string_view headerName, Purpose* purpose = nullptr);

// What an edit is about: an object or light record (by ID), the active camera, the scene's
// ambient light (AMBIENTCOLOR / AMBIENTWEIGHT lines of #LIGHTS) or the scene's fog.
enum class SmRecord { Object, Light, Camera, Ambient, Fog };
// As keys name it: "object", "light", "camera", "ambient", "fog".
const char* smRecordName(SmRecord record);

enum class SmValue {
  Numbers,    // minCount..maxCount numbers
  Integer,    // an ID, or 0 / 1 for VISIBLE
  LightType,  // DIRECTIONAL, DIRECTION, POINT, SPOT or 0, 1, 2
  Motion,     // NONE, CIRCLE or 0, 1
  Text,       // the rest of the line (an object's TYPE label)
};

struct SmField {
  const char* name;  // as keys name it (light.1.COLOR): upper case
  // The keywords that give it in the file, upper case; the first is the one written when a
  // record lacks the field. Keys may use these too.
  std::span<const char* const> keywords;
  SmValue value = SmValue::Numbers;
  int minCount = 1, maxCount = 1;
  const char* what = "a number";    // for messages
  bool parameter = false;           // an object's specific parameter (NUM_SPECIFIC_PARAMETER)
  const char* mixedCase = nullptr;  // written in a file whose keywords are such: AmbientColor
};

std::span<const SmField> smFields(SmRecord record);
// The field of `record` that `keyword` (any case) names in a file, or with `asKey` in a key
// (light.1.COLOR), which may also use the field's name.
const SmField* findSmField(SmRecord record, std::string_view keyword, bool asKey);

}  // namespace phong
