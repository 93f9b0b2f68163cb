#include "app/set_cmd.h"

#include <iostream>

#include "app/exit_status.h"
#include "formats/sm_edit.h"
#include "scene/scene_edits.h"

namespace phong {

std::string checkEditArgument(const std::string& text) {
  std::string error;
  return parseSmEdit(text, error) ? std::string() : error;
}

void addSetOptions(CLI::App* cmd, SetArgs& args) {
  cmd->add_option("scene", args.sm, "the SM.txt to write")->required();
  cmd->add_option("edits", args.edits,
                  "KEY=VALUE: object.ID.FIELD, light.ID.FIELD, camera.FIELD, ambient.COLOR, "
                  "ambient.WEIGHT, fog.COLOR|START|RANGE (FIELD: a keyword of the record)")
      ->required()
      ->check(checkEditArgument);
}

int runSet(const SetArgs& args) {
  std::vector<SmEdit> edits;
  for (const std::string& a : args.edits) {
    std::string error;
    edits.push_back(*parseSmEdit(a, error));  // checked by the option's validator
  }
  Diagnostics diags;
  const SmWrite written = writeSmEdits(args.sm, edits, diags);
  std::cerr << format(diags);
  switch (written) {
    case SmWrite::Failed:
      std::cerr << "phong set: " << args.sm << " is unchanged\n";
      return kBadInput;
    case SmWrite::Unchanged:
      std::cout << "phong set: " << args.sm << " already holds these values: unchanged\n";
      break;
    case SmWrite::Written:
      std::cout << "phong set: wrote " << args.sm << "\n";
      break;
  }
  return kOk;
}

}  // namespace phong
