// Wavefront OBJ meshes, read with tinyobjloader into the same NfgMesh the NFG parser makes.
// Every polygon of every object and group becomes triangles of one mesh (materials are not
// used: textures come from SM.txt). OBJ and NFG share their conventions (uv v up, from the
// bottom row of the image; counter-clockwise front faces), so nothing is flipped. Missing
// normals are computed (area-weighted); tangents and binormals always are (OBJ has none).
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "formats/diagnostics.h"
#include "formats/nfg.h"

namespace phong {

struct ObjOptions {
  // Whether a material library named by `mtllib` exists; a missing one is a warning. Not set:
  // material libraries are not looked for.
  std::function<bool(const std::string& name)> materialExists;
};

// Parses an OBJ text. On any error the mesh returned is empty and `out` names the line.
NfgMesh parseObj(std::string_view text, std::string_view file, Diagnostics& out,
                 const ObjOptions& options = {});

}  // namespace phong
