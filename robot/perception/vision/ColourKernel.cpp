#include "perception/vision/ColourKernel.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "utils/ReadFile.hpp"

namespace vision {

namespace {

constexpr int CELLS_PER_AXIS = 1 << ColourTable::BITS;

std::string colourNameLine() {
  std::string s = "colours";
  for (auto n : colourNames) (s += ' ') += n;
  return s;
}

bool trainable(Colour c) { return c >= Green && c <= Black; }

}  // namespace

ColourKernel::ColourKernel(float radiusCells, float falloff)
    : radius_(radiusCells), falloff_(falloff),
      w_(static_cast<std::size_t>(ColourTable::SIZE) * NUM_TRAINABLE, 0.0f) {
  if (!(radiusCells >= 0 && radiusCells <= 8))
    throw std::invalid_argument("colour kernel radius " + std::to_string(radiusCells) +
                                " cells: must be in [0, 8]");
  if (!(falloff > 0 && falloff <= 1))
    throw std::invalid_argument("colour kernel falloff " + std::to_string(falloff) +
                                ": must be in (0, 1]");
}

void ColourKernel::addSample(int y, int u, int v, Colour c, float count) {
  if (!trainable(c))
    throw std::invalid_argument("colour kernel: class \"" +
                                std::string(colourNames[static_cast<std::size_t>(c)]) +
                                "\" cannot be trained");
  if (y < 0 || y > 255 || u < 0 || u > 255 || v < 0 || v > 255)
    throw std::invalid_argument("colour kernel: YUV sample out of 0..255");
  ++samples_;
  // §4.8: the sample's own cell and its neighbours within the radius, weight falloff^distance.
  const int cy = y >> 2, cu = u >> 2, cv = v >> 2;
  const int r = static_cast<int>(std::floor(radius_));
  for (int dy = -r; dy <= r; ++dy)
    for (int du = -r; du <= r; ++du)
      for (int dv = -r; dv <= r; ++dv) {
        const float d = std::sqrt(static_cast<float>(dy * dy + du * du + dv * dv));
        if (d > radius_) continue;
        const int ny = cy + dy, nu = cu + du, nv = cv + dv;
        if (ny < 0 || nu < 0 || nv < 0 || ny >= CELLS_PER_AXIS || nu >= CELLS_PER_AXIS ||
            nv >= CELLS_PER_AXIS)
          continue;
        const int cell = ColourTable::index(ny << 2, nu << 2, nv << 2);  // the table's cell order
        w_[slot(cell, c)] += count * std::pow(falloff_, d);
      }
}

ColourTable ColourKernel::compile(float minWeight) const {
  ColourTable t;
  for (int cell = 0; cell < ColourTable::SIZE; ++cell) {
    float best = 0;
    int bestClass = Unclassified;
    for (int k = 0; k < NUM_TRAINABLE; ++k) {
      const float w = w_[static_cast<std::size_t>(cell) * NUM_TRAINABLE + static_cast<std::size_t>(k)];
      if (w > best) best = w, bestClass = Green + k;
    }
    t.cells()[cell] = static_cast<std::uint8_t>(best >= minWeight ? bestClass : Unclassified);
  }
  return t;
}

std::string ColourKernel::serialise() const {
  std::ostringstream o;
  o << "RSKERNEL " << FORMAT_VERSION << "\nbits 6 6 6\n";
  char buf[96];
  std::snprintf(buf, sizeof buf, "radius %.6g falloff %.6g\n", radius_, falloff_);
  o << buf << colourNameLine() << "\n";
  std::size_t n = 0;
  for (float w : w_) n += w > 0;
  o << "cells " << n << "\n";
  // The file numbers cells as the colour table's file does: (Y, U, V) order.
  for (int fileCell = 0; fileCell < ColourTable::SIZE; ++fileCell)
    for (int k = 0; k < NUM_TRAINABLE; ++k) {
      const int cell = ColourTable::fileIndexToCell(fileCell);
      const float w = w_[static_cast<std::size_t>(cell) * NUM_TRAINABLE + static_cast<std::size_t>(k)];
      if (w <= 0) continue;
      std::snprintf(buf, sizeof buf, "%d %s %.7g\n", fileCell,
                    std::string(colourNames[static_cast<std::size_t>(Green + k)]).c_str(), w);
      o << buf;
    }
  return o.str();
}

void ColourKernel::save(const std::string& path) const {
  std::ofstream f(path);
  f << serialise();
  if (!f) throw std::runtime_error("colour kernel " + path + ": cannot write");
}

ColourKernel ColourKernel::parse(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error("colour kernel " + where + ":" + std::to_string(lineNo) + ": " + what);
  };
  auto next = [&]() {
    ++lineNo;
    if (!std::getline(in, line)) fail("unexpected end of file");
  };
  next();
  if (line.rfind("RSKERNEL ", 0) != 0) fail("not a colour kernel (must start with \"RSKERNEL \")");
  if (line != "RSKERNEL " + std::to_string(FORMAT_VERSION))
    fail("format version \"" + line.substr(9) + "\" is not the supported " +
         std::to_string(FORMAT_VERSION));
  next();
  if (line != "bits 6 6 6") fail("only \"bits 6 6 6\" kernels are supported");
  next();
  float radius = 0, falloff = 0;
  char tail = 0;
  if (std::sscanf(line.c_str(), "radius %f falloff %f %c", &radius, &falloff, &tail) != 2)
    fail("expected \"radius <cells> falloff <factor>\"");
  ColourKernel k(1, 0.5f);
  try {
    k = ColourKernel(radius, falloff);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  next();
  if (line != colourNameLine())
    fail("colour classes \"" + line + "\" differ from this build's \"" + colourNameLine() + "\"");
  next();
  long n = -1;
  if (std::sscanf(line.c_str(), "cells %ld %c", &n, &tail) != 1 || n < 0 ||
      n > static_cast<long>(ColourTable::SIZE) * NUM_TRAINABLE)
    fail("expected \"cells <count>\"");
  for (long i = 0; i < n; ++i) {
    next();
    int cell = -1;
    char name[32] = {0};
    float w = 0;
    if (std::sscanf(line.c_str(), "%d %31s %f %c", &cell, name, &w, &tail) != 3)
      fail("expected \"<cell> <colour> <weight>\"");
    if (cell < 0 || cell >= ColourTable::SIZE)
      fail("cell " + std::to_string(cell) + " out of 0.." + std::to_string(ColourTable::SIZE - 1));
    const auto c = colourFromName(name);
    if (!c || !trainable(*c)) fail(std::string("\"") + name + "\" is not a trainable colour");
    if (!(w > 0) || !std::isfinite(w)) fail("weight must be a positive number");
    k.w_[slot(ColourTable::fileIndexToCell(cell), *c)] = w;
  }
  return k;
}

ColourKernel ColourKernel::load(const std::string& path) {
  return parse(rsfile::readFile(path, rsfile::kTextDataMaxBytes, "colour kernel"), path);
}

}  // namespace vision
