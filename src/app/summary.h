// The human summary `phong check` prints.
#pragma once

#include <string>

#include "scene/scene.h"

namespace phong {

std::string summarize(const Scene& scene);

}  // namespace phong
