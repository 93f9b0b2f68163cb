// The scene a folder holds, found as a person opening a course folder would (and as the page
// does): its SM files, the RM file named like each, and the folder its paths were written from.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace phong {

struct FoundScene {
  std::filesystem::path sm;
  std::filesystem::path rm;                  // empty: RM.txt beside the SM (the loader's default)
  std::vector<std::filesystem::path> bases;  // --base: where its RM's paths resolve, if needed

  // The arguments it amounts to: "Resources/SM.txt --base TrainingFramework".
  std::string arguments() const;
};

// Whether `name` is a file of `kind` ("SM", "RM", "EM"): a .txt file with that word in its name,
// in any case (SM.txt, SM1.txt, _SM.txt, scene_sm.txt).
bool isSceneFile(const std::filesystem::path& name, std::string_view kind);

// The scenes under `folder` (paths below it, as `folder / ...`), the likeliest first: SM.txt
// before other SM files, shallower before deeper. Each takes the RM file named as its SM file
// beside it (SM1.txt and RM1.txt), and as --base the folder under `folder` where most of its RM
// file's paths are found, when that finds more than none does.
std::vector<FoundScene> findScenes(const std::filesystem::path& folder);

}  // namespace phong
