// The exit statuses of every phong command (docs/DESIGN.md, "Exit statuses").
#pragma once

namespace phong {

enum ExitStatus : int { kOk = 0, kUsage = 1, kBadInput = 2, kGraphics = 3 };

}  // namespace phong
