#include "app/engine_paths.h"

#include <system_error>

namespace phong {
namespace fs = std::filesystem;

namespace {

fs::path firstExisting(std::initializer_list<fs::path> candidates) {
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::exists(c, ec)) return c.lexically_normal();
  }
  return {};
}

}  // namespace

fs::path executableDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

fs::path engineShaderDir() {
  const fs::path dir = executableDir();
  return firstExisting({dir / "shaders", dir / ".." / "share" / "phong" / "shaders"});
}

fs::path defaultScene() {
  const fs::path dir = executableDir();
  fs::path found = firstExisting({dir / "scenes" / "tarea10" / "SM.txt",
                                  dir / ".." / "share" / "phong" / "scenes" / "tarea10" / "SM.txt"});
  return found.empty() ? dir / "scenes" / "tarea10" / "SM.txt" : found;
}

}  // namespace phong
