#include "formats/model_file.h"

#include <cstdint>
#include <span>

#include "formats/gltf.h"
#include "formats/obj.h"
#include "formats/text.h"

namespace phong {

ModelFormat modelFormatOf(std::string_view path) {
  const size_t dot = path.find_last_of("./\\");
  if (dot == std::string_view::npos || path[dot] != '.') return ModelFormat::Nfg;
  const std::string ext = upper(path.substr(dot + 1));
  if (ext == "OBJ") return ModelFormat::Obj;
  if (ext == "GLTF" || ext == "GLB") return ModelFormat::Gltf;
  return ModelFormat::Nfg;
}

NfgMesh parseModel(ModelFormat format, std::string_view data, std::string_view file,
                   Diagnostics& out, const ModelNeighbours& neighbours) {
  switch (format) {
    case ModelFormat::Obj:
      return parseObj(data, file, out, {neighbours.exists});
    case ModelFormat::Gltf:
      return parseGltf({reinterpret_cast<const uint8_t*>(data.data()), data.size()}, file, out,
                       {neighbours.read});
    case ModelFormat::Nfg:
      break;
  }
  return parseNfg(data, file, out);
}

}  // namespace phong
