// RM.txt, SM.txt and EM.txt parsed from a string, in the shape the parser checks of support.h take.
#pragma once

#include <string_view>

#include "formats/em.h"
#include "formats/rm.h"
#include "formats/sm.h"

namespace phong::test {

struct ParsedRm {
  static constexpr const char* kFile = "RM.txt";
  RmFile rm;
  Diagnostics diags;
};

struct ParsedSm {
  static constexpr const char* kFile = "SM.txt";
  SmFile sm;
  Diagnostics diags;
};

struct ParsedEm {
  static constexpr const char* kFile = "EM.txt";
  EmFile em;
  Diagnostics diags;
};

inline ParsedRm parseRmText(std::string_view text) {
  ParsedRm p;
  p.rm = parseRm(text, ParsedRm::kFile, p.diags);
  return p;
}

inline ParsedSm parseSmText(std::string_view text) {
  ParsedSm p;
  p.sm = parseSm(text, ParsedSm::kFile, p.diags);
  return p;
}

inline ParsedEm parseEmText(std::string_view text) {
  ParsedEm p;
  p.em = parseEm(text, ParsedEm::kFile, p.diags);
  return p;
}

}  // namespace phong::test
