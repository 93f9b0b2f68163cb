// phong share: a scene as one HTML file, the page (phong.html, docs/WEB.md) with the scene's
// files in it, that opens at that scene from a double-click.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "scene/scene.h"

namespace phong {

struct ShareArgs {
  std::string output;  // -o NAME.html
  std::string page;    // --page: the phong.html to write the scene into; default: found
  std::string size = "960x720";
  double time = 0.0;
  bool paused = false;
};

void addShareOptions(CLI::App* cmd, ShareArgs& args);

// Exit status: 0 ok, 1 usage (no page, -o not .html or not writable, an unknown --effect), 2 bad
// scene, 3 when the files cannot be packed.
int runShare(const LoadOptions& scene, const ShareArgs& args);

// The page `phong share` writes into when --page is not given: beside the binary, in the
// source tree's build-web/, or installed under share/phong/; empty when there is none.
std::filesystem::path sharePage();

// `text` as HTML text or an attribute's value: & < > " ' escaped.
std::string escapeHtml(std::string_view text);
std::string base64(std::string_view bytes);

}  // namespace phong
