// Compares two sequences of frames pixel by pixel and prints, per frame, how
// many pixels differ. A sequence is a directory of frame_NNNNN.ppm files
// (FIXEDGL_CAPTURE) or one file holding a stream of binary PNM images
// (glretrace -s -). Exit status: 0 when both have the same frames and sizes
// and, with --expect-equal, no pixel differs; 1 otherwise; 2 on bad input.
//
//   ppm_diff [--expect-equal] [--label NAME] A B
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// Reads a header number, skipping whitespace and # comments.
bool read_number(const std::string& s, size_t& at, int& out) {
  while (at < s.size()) {
    if (s[at] == '#') {
      while (at < s.size() && s[at] != '\n') ++at;
    } else if (std::isspace(static_cast<unsigned char>(s[at]))) {
      ++at;
    } else {
      break;
    }
  }
  if (at >= s.size() || !std::isdigit(static_cast<unsigned char>(s[at]))) return false;
  out = 0;
  while (at < s.size() && std::isdigit(static_cast<unsigned char>(s[at])))
    out = out * 10 + (s[at++] - '0');
  return true;
}

// Appends every P6 image of `data` (8-bit samples only).
bool parse_stream(const std::string& data, std::vector<Image>& out) {
  size_t at = 0;
  while (at < data.size()) {
    if (std::isspace(static_cast<unsigned char>(data[at]))) {
      ++at;
      continue;
    }
    if (data.compare(at, 2, "P6") != 0) return false;
    at += 2;
    Image img;
    int maxval = 0;
    if (!read_number(data, at, img.width) || !read_number(data, at, img.height) ||
        !read_number(data, at, maxval) || maxval != 255)
      return false;
    ++at;  // the single whitespace before the samples
    const size_t bytes = size_t(img.width) * size_t(img.height) * 3;
    if (data.size() - at < bytes) return false;
    img.rgb.assign(data.begin() + long(at), data.begin() + long(at + bytes));
    at += bytes;
    out.push_back(std::move(img));
  }
  return true;
}

bool read_file(const std::string& path, std::string& data) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  data.assign(std::istreambuf_iterator<char>(f), {});
  return true;
}

bool load(const std::string& path, std::vector<Image>& frames) {
  std::vector<std::string> files;
  if (std::filesystem::is_directory(path)) {
    for (const auto& e : std::filesystem::directory_iterator(path))
      if (e.path().extension() == ".ppm") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  for (const std::string& f : files) {
    std::string data;
    if (!read_file(f, data) || !parse_stream(data, frames)) {
      std::fprintf(stderr, "ppm_diff: cannot read %s\n", f.c_str());
      return false;
    }
  }
  return true;
}

long mismatches(const Image& a, const Image& b) {
  long n = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3)
    n += std::memcmp(&a.rgb[i], &b.rgb[i], 3) != 0;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  bool expect_equal = false;
  std::string label = "frames";
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--expect-equal") == 0) expect_equal = true;
    else if (std::strcmp(argv[i], "--label") == 0 && i + 1 < argc) label = argv[++i];
    else paths.push_back(argv[i]);
  }
  if (paths.size() != 2) {
    std::fprintf(stderr, "usage: ppm_diff [--expect-equal] [--label NAME] A B\n");
    return 2;
  }
  std::vector<Image> a, b;
  if (!load(paths[0], a) || !load(paths[1], b)) return 2;
  bool ok = a.size() == b.size() && !a.empty();
  long differing_frames = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].width != b[i].width || a[i].height != b[i].height) {
      std::printf("%s %zu: sizes differ (%dx%d, %dx%d)\n", label.c_str(), i, a[i].width,
                  a[i].height, b[i].width, b[i].height);
      ok = false;
      continue;
    }
    const long n = mismatches(a[i], b[i]);
    differing_frames += n != 0;
    std::printf("%s %zu: %ld mismatching pixels of %d\n", label.c_str(), i, n,
                a[i].width * a[i].height);
  }
  std::printf("%s: %zu and %zu frames, %ld differ\n", label.c_str(), a.size(), b.size(),
              differing_frames);
  if (expect_equal && differing_frames) ok = false;
  return ok ? 0 : 1;
}
