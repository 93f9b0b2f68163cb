#include "formats/writers.h"

#include <cstdio>

namespace phong {
namespace {

void appendf(std::string& out, const char* fmt, auto... args) {
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, fmt, args...);
  out.append(buf, static_cast<size_t>(n));
}

}  // namespace

std::string writeNfg(const NfgMesh& mesh) {
  std::string out;
  out.reserve(mesh.vertices.size() * 200 + mesh.indices.size() * 8 + 64);
  appendf(out, "NrVertices: %zu\n", mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const NfgVertex& v = mesh.vertices[i];
    appendf(out, "   %zu. pos:[%f, %f, %f]; norm:[%f, %f, %f]; ", i, double(v.pos.x), double(v.pos.y),
            double(v.pos.z), double(v.norm.x), double(v.norm.y), double(v.norm.z));
    appendf(out, "binorm:[%f, %f, %f]; tgt:[%f, %f, %f]; uv:[%f, %f];\n", double(v.binorm.x),
            double(v.binorm.y), double(v.binorm.z), double(v.tgt.x), double(v.tgt.y), double(v.tgt.z),
            double(v.uv.x), double(v.uv.y));
  }
  appendf(out, "NrIndices: %zu\n", mesh.indices.size());
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
    appendf(out, "   %zu.    %u,    %u,    %u\n", i / 3, mesh.indices[i], mesh.indices[i + 1],
            mesh.indices[i + 2]);
  return out;
}

std::string writeObj(const NfgMesh& mesh) {
  std::string out;
  out.reserve(mesh.vertices.size() * 100 + mesh.indices.size() * 12);
  for (const NfgVertex& v : mesh.vertices)
    appendf(out, "v %f %f %f\n", double(v.pos.x), double(v.pos.y), double(v.pos.z));
  for (const NfgVertex& v : mesh.vertices) appendf(out, "vt %f %f\n", double(v.uv.x), double(v.uv.y));
  for (const NfgVertex& v : mesh.vertices)
    appendf(out, "vn %f %f %f\n", double(v.norm.x), double(v.norm.y), double(v.norm.z));
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    uint32_t a = mesh.indices[i] + 1, b = mesh.indices[i + 1] + 1, c = mesh.indices[i + 2] + 1;
    appendf(out, "f %u/%u/%u %u/%u/%u %u/%u/%u\n", a, a, a, b, b, b, c, c, c);
  }
  return out;
}

std::vector<uint8_t> writeTga(const Image& image, bool rle) {
  const int bpp = image.channels * 8;
  std::vector<uint8_t> out(18, 0);
  out[2] = rle ? 10 : 2;
  out[12] = static_cast<uint8_t>(image.width & 0xff);
  out[13] = static_cast<uint8_t>(image.width >> 8);
  out[14] = static_cast<uint8_t>(image.height & 0xff);
  out[15] = static_cast<uint8_t>(image.height >> 8);
  out[16] = static_cast<uint8_t>(bpp);
  out[17] = image.channels == 4 ? 8 : 0;  // alpha bits; bottom-left origin
  const size_t n = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  const size_t ch = static_cast<size_t>(image.channels);
  auto pushPixel = [&](size_t i) {
    const uint8_t* p = image.pixels.data() + i * ch;
    out.push_back(p[2]);
    out.push_back(p[1]);
    out.push_back(p[0]);
    if (ch == 4) out.push_back(p[3]);
  };
  auto same = [&](size_t a, size_t b) {
    for (size_t c = 0; c < ch; ++c)
      if (image.pixels[a * ch + c] != image.pixels[b * ch + c]) return false;
    return true;
  };
  if (!rle) {
    for (size_t i = 0; i < n; ++i) pushPixel(i);
    return out;
  }
  // Packets never cross a row, as the TGA spec recommends.
  const size_t w = static_cast<size_t>(image.width);
  for (size_t row = 0; row < n; row += w) {
    size_t i = row;
    const size_t end = row + w;
    while (i < end) {
      size_t run = 1;
      while (i + run < end && run < 128 && same(i, i + run)) ++run;
      if (run > 1) {
        out.push_back(static_cast<uint8_t>(0x80 | (run - 1)));
        pushPixel(i);
        i += run;
        continue;
      }
      size_t lit = 1;
      while (i + lit < end && lit < 128 && !(i + lit + 1 < end && same(i + lit, i + lit + 1))) ++lit;
      out.push_back(static_cast<uint8_t>(lit - 1));
      for (size_t k = 0; k < lit; ++k) pushPixel(i + k);
      i += lit;
    }
  }
  return out;
}

}  // namespace phong
