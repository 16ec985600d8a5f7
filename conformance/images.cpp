#include "images.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>

namespace {

using Rgb = std::vector<std::uint8_t>;  // 3 bytes per pixel, top row first
constexpr int kAmplify = 32;

struct Rgba {
  int r, g, b, a;
};

// The pixel at (x, y), y counted from the bottom as OSMesa stores it.
Rgba pixel_at(const Frame& f, GLenum format, int x, int y) {
  const std::uint8_t* p =
      &f.color[(static_cast<std::size_t>(y) * f.width + x) * f.bytes_per_pixel];
  switch (format) {
    case OSMESA_BGRA: return {p[2], p[1], p[0], p[3]};
    case OSMESA_ARGB: return {p[1], p[2], p[3], p[0]};
    case OSMESA_RGB: return {p[0], p[1], p[2], 255};
    default: return {p[0], p[1], p[2], p[3]};
  }
}

// Builds an upright RGB image from a function of OSMesa's (x, y).
template <typename PixelFn>
Rgb make_image(int width, int height, PixelFn pixel) {
  Rgb image(static_cast<std::size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row) {
    int y = height - 1 - row;  // OSMesa's row 0 is the bottom one
    for (int x = 0; x < width; ++x) {
      Rgba c = pixel(x, y);
      std::uint8_t* out = &image[(static_cast<std::size_t>(row) * width + x) * 3];
      out[0] = static_cast<std::uint8_t>(c.r);
      out[1] = static_cast<std::uint8_t>(c.g);
      out[2] = static_cast<std::uint8_t>(c.b);
    }
  }
  return image;
}

int amplified(int difference) { return std::min(255, kAmplify * std::abs(difference)); }

Rgba color_difference(const Frame& a, const Frame& b, GLenum format, int x, int y) {
  Rgba pa = pixel_at(a, format, x, y), pb = pixel_at(b, format, x, y);
  Rgba d{amplified(pa.r - pb.r), amplified(pa.g - pb.g), amplified(pa.b - pb.b), 255};
  if (d.r == 0 && d.g == 0 && d.b == 0 && pa.a != pb.a) {
    int grey = amplified(pa.a - pb.a);
    d = {grey, grey, grey, 255};
  }
  return d;
}

Rgba depth_difference(const Scene& scene, const Frame& a, const Frame& b, int x, int y) {
  std::size_t i = static_cast<std::size_t>(y) * a.width + x;
  std::uint32_t da = depth_value(a.depth[i], a.depth_bytes);
  std::uint32_t db = depth_value(b.depth[i], b.depth_bytes);
  Rgba out{0, 0, 0, 255};
  if (da != db) {
    // Log scale: an error of one unit is dim but visible, 2^24 is full.
    double error = da > db ? da - db : db - da;
    int v = 64 + static_cast<int>(191.0 * std::min(1.0, std::log2(1.0 + error) / 24.0));
    out.r = out.g = v;
  }
  if (a.depth_bytes == 4 && scene.stencil_bits > 0 &&
      stencil_value(a.depth[i]) != stencil_value(b.depth[i]))
    out.b = 255;
  return out;
}

bool write_png(const std::string& path, int width, int height, const Rgb& pixels,
              std::string* err) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) {
    *err = "cannot create " + path + ": " + OIIO::geterror();
    return false;
  }
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
      !out->close()) {
    *err = "cannot write " + path + ": " + out->geterror();
    return false;
  }
  return true;
}

bool has_color(const Frame& f) { return f.failure.empty() && !f.color.empty(); }

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

bool write_scene_images(const std::string& dir, const Scene& scene, const Frame& fixedgl,
                      const Frame& osmesa, std::string* err) {
  const std::string base = dir + "/" + scene.name;
  const int w = scene.width, h = scene.height;
  auto plain = [&](const Frame& f) {
    return make_image(w, h, [&](int x, int y) { return pixel_at(f, scene.format, x, y); });
  };
  if (has_color(fixedgl) && !write_png(base + "_fixedgl.png", w, h, plain(fixedgl), err))
    return false;
  if (has_color(osmesa) && !write_png(base + "_osmesa.png", w, h, plain(osmesa), err))
    return false;
  if (!has_color(fixedgl) || !has_color(osmesa)) return true;
  Rgb diff = make_image(w, h, [&](int x, int y) {
    return color_difference(fixedgl, osmesa, scene.format, x, y);
  });
  if (!write_png(base + "_diff.png", w, h, diff, err)) return false;
  if (fixedgl.depth_bytes == 0 || fixedgl.depth_bytes != osmesa.depth_bytes) return true;
  Rgb depth = make_image(
      w, h, [&](int x, int y) { return depth_difference(scene, fixedgl, osmesa, x, y); });
  return write_png(base + "_depthdiff.png", w, h, depth, err);
}

namespace {

std::string image_cell(const std::string& file, const Scene& scene, bool present) {
  if (!present) return "<td>-</td>";
  // Scaled to about 200 pixels, in whole steps so pixels stay square.
  int largest = std::max(scene.width, scene.height);
  int scale = std::max(1, static_cast<int>(std::lround(200.0 / largest)));
  return "<td><a href=\"" + file + "\"><img src=\"" + file + "\" width=\"" +
         std::to_string(scene.width * scale) + "\" height=\"" +
         std::to_string(scene.height * scale) + "\"></a></td>";
}

void write_row(std::ofstream& html, const ReportRow& row) {
  const Scene& s = *row.scene;
  const Diff& d = row.diff;
  bool both = row.has_fixedgl && row.has_osmesa;
  html << "<tr class=\"" << (row.passed ? "pass" : "fail") << "\"><td><b>" << s.name
       << "</b><br>" << s.width << "x" << s.height << ", depth " << s.depth_bits
       << ", stencil " << s.stencil_bits << (s.exact ? "" : ", approximate") << "<br>"
       << (row.passed ? "pass" : "FAIL") << "<br>colour: " << d.color_mismatches
       << " px (max " << d.max_channel_error << ")<br>depth: " << d.depth_mismatches
       << " px (max " << d.max_depth_error << ")<br>stencil: " << d.stencil_mismatches
       << " px";
  for (const std::string& text : d.problems) html << "<br><i>" << escape_html(text) << "</i>";
  for (const std::string& text : row.notes) html << "<br><i>" << escape_html(text) << "</i>";
  html << "</td>" << image_cell(s.name + "_fixedgl.png", s, row.has_fixedgl)
       << image_cell(s.name + "_osmesa.png", s, row.has_osmesa)
       << image_cell(s.name + "_diff.png", s, both)
       << image_cell(s.name + "_depthdiff.png", s, both && row.has_depth) << "</tr>\n";
}

}  // namespace

bool write_html_report(const std::string& dir, const std::vector<ReportRow>& rows,
                     std::string* err) {
  const std::string path = dir + "/index.html";
  std::ofstream html(path);
  if (!html) {
    *err = "cannot write " + path;
    return false;
  }
  int failed = static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const ReportRow& r) { return !r.passed; }));
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>FixedGL conformance"
          "</title>\n<style>body{font-family:sans-serif;background:#222;color:#ddd}"
          "td{vertical-align:top;padding:4px;font-size:12px}"
          "img{image-rendering:pixelated;background:#000}"
          "tr.fail td:first-child{color:#f66}tr.pass td:first-child{color:#6c6}</style>"
          "</head><body>\n<h1>FixedGL vs OSMesa</h1>\n<p>"
       << rows.size() - failed << " passed, " << failed
       << " failed. Differences are amplified x32; in depth differences yellow marks a "
          "depth mismatch (brighter = larger) and blue a stencil mismatch.</p>\n"
          "<table><tr><th>scene</th><th>FixedGL</th><th>OSMesa</th><th>colour diff</th>"
          "<th>depth diff</th></tr>\n";
  for (const ReportRow& row : rows) write_row(html, row);
  html << "</table></body></html>\n";
  if (!html) {
    *err = "error writing " + path;
    return false;
  }
  return true;
}
