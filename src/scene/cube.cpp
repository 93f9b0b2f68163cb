#include "scene/cube.h"

#include <algorithm>
#include <cstring>

namespace phong {

std::optional<std::array<Image, 6>> splitCross(const Image& cross, std::string& why) {
  if (cross.width % 4 != 0 || cross.height % 3 != 0 || cross.width / 4 != cross.height / 3) {
    why = "a cross image is 4 x 3 square faces; this one is " + std::to_string(cross.width) + "x" +
          std::to_string(cross.height);
    return std::nullopt;
  }
  const int s = cross.width / 4;
  // (column, row) of each face, rows counted bottom-up.
  constexpr int kCells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
  std::array<Image, 6> faces;
  const size_t ch = static_cast<size_t>(cross.channels);
  const size_t rowBytes = static_cast<size_t>(s) * ch;
  for (int f = 0; f < 6; ++f) {
    Image& face = faces[static_cast<size_t>(f)];
    face.width = face.height = s;
    face.channels = cross.channels;
    face.pixels.resize(rowBytes * static_cast<size_t>(s));
    for (int y = 0; y < s; ++y)
      std::memcpy(face.pixels.data() + static_cast<size_t>(y) * rowBytes,
                  cross.at(kCells[f][0] * s, kCells[f][1] * s + y), rowBytes);
  }
  return faces;
}

double meanLuminance(const Image& image) {
  if (image.empty()) return 0;
  double sum = 0;
  const size_t ch = static_cast<size_t>(image.channels);
  for (size_t i = 0; i + 2 < image.pixels.size(); i += ch)
    sum += 0.2126 * image.pixels[i] + 0.7152 * image.pixels[i + 1] + 0.0722 * image.pixels[i + 2];
  return sum / double(image.pixels.size() / ch);
}

double meanLuminanceOfRows(const Image& image, int from, int to) {
  from = std::max(from, 0);
  to = std::min(to, image.height);
  if (image.empty() || from >= to) return 0;
  const size_t ch = static_cast<size_t>(image.channels);
  const size_t rowBytes = static_cast<size_t>(image.width) * ch;
  double sum = 0;
  for (int y = from; y < to; ++y) {
    const uint8_t* row = image.pixels.data() + static_cast<size_t>(y) * rowBytes;
    for (size_t i = 0; i + 2 < rowBytes; i += ch)
      sum += 0.2126 * row[i] + 0.7152 * row[i + 1] + 0.0722 * row[i + 2];
  }
  return sum / (double(to - from) * double(image.width));
}

bool sideFacesLookUpsideDown(const std::array<Image, 6>& faces) {
  double first = 0, last = 0;
  for (size_t f : {0, 1, 4, 5}) {
    const Image& face = faces[f];
    first += meanLuminanceOfRows(face, 0, face.height / 2);
    last += meanLuminanceOfRows(face, face.height - face.height / 2, face.height);
  }
  return first < last;
}

}  // namespace phong
