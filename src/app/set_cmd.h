// phong set: values written into an SM.txt where they stand (formats/sm_edit.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace phong {

struct SetArgs {
  std::string sm;
  std::vector<std::string> edits;  // KEY=VALUE
};

// The validator of a KEY=VALUE argument (here and for --set): a usage error when malformed.
std::string checkEditArgument(const std::string& text);

void addSetOptions(CLI::App* cmd, SetArgs& args);

// Exit status: 0 written (or nothing to change), 2 an edit the file cannot take (the file
// untouched), 2 the file cannot be read or replaced.
int runSet(const SetArgs& args);

}  // namespace phong
