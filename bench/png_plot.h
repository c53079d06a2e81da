// A dependency-free log–log line plot written as PNG (4-bit palette of at most 16 colours,
// zlib "stored" blocks: no compression library needed). Used by adaptive_compare --plot for
// docs/adaptive-measurements.md.
//
// Layout: one panel per integrand (4 columns), x = evaluations N, y = median relative error,
// both log10; one colour per method, in the order the methods first appear:
//   ruleta vegas = red, ruleta miser = orange, gsl vegas = blue, gsl miser = cyan,
//   gsl plain = grey. Gridlines at every power of ten.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ruleta::bench {

class PngImage {
 public:
  PngImage(int w, int h) : w_(w), h_(h), rgb_(static_cast<std::size_t>(w) * h * 3, 255) {}
  void set(int x, int y, std::array<std::uint8_t, 3> c) {
    if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
    auto* p = &rgb_[(static_cast<std::size_t>(y) * w_ + x) * 3];
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
  }
  void line(double x0, double y0, double x1, double y1, std::array<std::uint8_t, 3> c,
            int thick = 1) {
    const int steps = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      for (int dx = -thick / 2; dx <= thick / 2; ++dx)
        for (int dy = -thick / 2; dy <= thick / 2; ++dy) set(x + dx, y + dy, c);
    }
  }
  void rect(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) set(x, y, c);
  }

  bool write(const std::string& path) const {
    // Palette of the distinct colours (at most 16), 4 bits per pixel.
    std::vector<std::array<std::uint8_t, 3>> palette;
    std::vector<std::uint8_t> index(static_cast<std::size_t>(w_) * h_);
    for (std::size_t p = 0; p < index.size(); ++p) {
      const std::array<std::uint8_t, 3> c = {rgb_[3 * p], rgb_[3 * p + 1], rgb_[3 * p + 2]};
      auto it = std::find(palette.begin(), palette.end(), c);
      if (it == palette.end()) {
        if (palette.size() == 16) return false;
        palette.push_back(c);
        it = palette.end() - 1;
      }
      index[p] = static_cast<std::uint8_t>(it - palette.begin());
    }
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    static const std::uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    std::fwrite(sig, 1, 8, f);
    std::vector<std::uint8_t> ihdr;
    put32(ihdr, static_cast<std::uint32_t>(w_));
    put32(ihdr, static_cast<std::uint32_t>(h_));
    ihdr.insert(ihdr.end(), {4, 3, 0, 0, 0});  // 4-bit palette, no interlace
    chunk(f, "IHDR", ihdr);
    std::vector<std::uint8_t> plte;
    for (const auto& c : palette) plte.insert(plte.end(), c.begin(), c.end());
    chunk(f, "PLTE", plte);
    // Raw scanlines (filter byte 0, two pixels per byte) in zlib stored deflate blocks.
    std::vector<std::uint8_t> raw;
    for (int y = 0; y < h_; ++y) {
      raw.push_back(0);
      for (int x = 0; x < w_; x += 2) {
        const std::size_t p = static_cast<std::size_t>(y) * w_ + x;
        raw.push_back(static_cast<std::uint8_t>(index[p] << 4 | (x + 1 < w_ ? index[p + 1] : 0)));
      }
    }
    std::vector<std::uint8_t> z = {0x78, 0x01};
    for (std::size_t pos = 0;;) {
      const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
      const bool last = pos + n == raw.size();
      z.push_back(last ? 1 : 0);
      z.push_back(n & 0xff), z.push_back(n >> 8);
      z.push_back(~n & 0xff), z.push_back((~n >> 8) & 0xff);
      z.insert(z.end(), raw.begin() + static_cast<std::ptrdiff_t>(pos),
               raw.begin() + static_cast<std::ptrdiff_t>(pos + n));
      pos += n;
      if (last) break;
    }
    std::uint32_t a = 1, b = 0;  // Adler-32
    for (std::uint8_t v : raw) a = (a + v) % 65521, b = (b + a) % 65521;
    put32(z, (b << 16) | a);
    chunk(f, "IDAT", z);
    chunk(f, "IEND", {});
    return std::fclose(f) == 0;
  }

 private:
  static void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
    v.insert(v.end(), {static_cast<std::uint8_t>(x >> 24), static_cast<std::uint8_t>(x >> 16),
                       static_cast<std::uint8_t>(x >> 8), static_cast<std::uint8_t>(x)});
  }
  static std::uint32_t crc(const std::vector<std::uint8_t>& data) {
    std::uint32_t c = 0xffffffffu;
    for (std::uint8_t v : data) {
      c ^= v;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  }
  static void chunk(std::FILE* f, const char* type, const std::vector<std::uint8_t>& data) {
    std::vector<std::uint8_t> len, body(type, type + 4), tail;
    put32(len, static_cast<std::uint32_t>(data.size()));
    body.insert(body.end(), data.begin(), data.end());
    put32(tail, crc(body));
    std::fwrite(len.data(), 1, 4, f);
    std::fwrite(body.data(), 1, body.size(), f);
    std::fwrite(tail.data(), 1, 4, f);
  }
  int w_, h_;
  std::vector<std::uint8_t> rgb_;
};

// curves["method|integrand|d"] = [(N, median relative error)]; plots dimension `dim`.
inline bool plot_error_curves(
    const std::string& path,
    const std::map<std::string, std::vector<std::pair<double, double>>>& curves,
    const std::string& dim = "4") {
  const std::array<std::pair<const char*, std::array<std::uint8_t, 3>>, 5> palette = {{
      {"ruleta vegas", {220, 30, 30}},
      {"ruleta miser", {240, 150, 0}},
      {"gsl vegas", {30, 60, 220}},
      {"gsl miser", {0, 180, 200}},
      {"gsl plain", {130, 130, 130}},
  }};
  std::vector<std::string> panels;
  double ymin = 1e300, ymax = 0, xmin = 1e300, xmax = 0;
  for (const auto& [key, pts] : curves) {
    const auto a = key.find('|'), b = key.rfind('|');
    if (key.substr(b + 1) != dim) continue;
    const std::string fam = key.substr(a + 1, b - a - 1);
    if (std::find(panels.begin(), panels.end(), fam) == panels.end()) panels.push_back(fam);
    for (auto [x, y] : pts)
      if (y > 0 && std::isfinite(y))
        ymin = std::min(ymin, y), ymax = std::max(ymax, y), xmin = std::min(xmin, x),
        xmax = std::max(xmax, x);
  }
  if (panels.empty() || !(ymax > 0)) return false;
  const double ly0 = std::floor(std::log10(ymin)), ly1 = std::ceil(std::log10(ymax));
  const double lx0 = std::floor(std::log10(xmin)), lx1 = std::ceil(std::log10(xmax));
  const int cols = 4, rows = static_cast<int>((panels.size() + cols - 1) / cols);
  const int pw = 260, ph = 220, margin = 20;
  PngImage img(cols * pw + margin, rows * ph + margin + 24);
  // Legend strip at the bottom: one swatch per method, left to right in palette order.
  for (std::size_t m = 0; m < palette.size(); ++m)
    img.rect(margin + static_cast<int>(m) * 60, rows * ph + margin + 4,
             margin + static_cast<int>(m) * 60 + 40, rows * ph + margin + 14, palette[m].second);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const int ox = margin + static_cast<int>(p % cols) * pw,
              oy = margin + static_cast<int>(p / cols) * ph;
    const int w = pw - margin, h = ph - margin;
    auto X = [&](double x) { return ox + (std::log10(x) - lx0) / (lx1 - lx0) * w; };
    auto Y = [&](double y) { return oy + h - (std::log10(y) - ly0) / (ly1 - ly0) * h; };
    for (double e = lx0; e <= lx1; e += 1)
      img.line(X(std::pow(10, e)), oy, X(std::pow(10, e)), oy + h, {225, 225, 225});
    for (double e = ly0; e <= ly1; e += 1)
      img.line(ox, Y(std::pow(10, e)), ox + w, Y(std::pow(10, e)), {225, 225, 225});
    img.line(ox, oy, ox, oy + h, {0, 0, 0});
    img.line(ox, oy + h, ox + w, oy + h, {0, 0, 0});
    img.line(ox, oy, ox + w, oy, {0, 0, 0});
    img.line(ox + w, oy, ox + w, oy + h, {0, 0, 0});
    for (const auto& [name, colour] : palette) {
      const auto it = curves.find(std::string(name) + "|" + panels[p] + "|" + dim);
      if (it == curves.end()) continue;
      const auto& pts = it->second;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        if (!(pts[i].second > 0)) continue;
        img.rect(static_cast<int>(X(pts[i].first)) - 2, static_cast<int>(Y(pts[i].second)) - 2,
                 static_cast<int>(X(pts[i].first)) + 2, static_cast<int>(Y(pts[i].second)) + 2,
                 colour);
        if (i + 1 < pts.size() && pts[i + 1].second > 0)
          img.line(X(pts[i].first), Y(pts[i].second), X(pts[i + 1].first), Y(pts[i + 1].second),
                   colour, 2);
      }
    }
  }
  return img.write(path);
}

}  // namespace ruleta::bench
