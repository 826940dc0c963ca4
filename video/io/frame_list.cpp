#include "video/io/frame_list.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

namespace bidacl::io {

bool naturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      // Compare digit runs by value: strip leading zeros, then length, then digits.
      size_t ia = i, jb = j;
      while (ia + 1 < i2 && a[ia] == '0') ++ia;
      while (jb + 1 < j2 && b[jb] == '0') ++jb;
      if (i2 - ia != j2 - jb) return i2 - ia < j2 - jb;
      const int c = a.compare(ia, i2 - ia, b, jb, j2 - jb);
      if (c != 0) return c < 0;
      if (i2 - i != j2 - j) return i2 - i < j2 - j;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::vector<std::string> listFrames(const std::string& dir, const std::vector<std::string>& extensionsIn) {
  namespace fs = std::filesystem;
  static const std::vector<std::string> kImages = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".ppm"};
  const auto& extensions = extensionsIn.empty() ? kImages : extensionsIn;
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw std::runtime_error(dir + ": no such directory");
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a directory");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end())
      names.push_back(entry.path().filename().string());
  }
  if (ec) throw std::runtime_error(dir + ": cannot list (" + ec.message() + ")");
  if (names.empty()) {
    std::string list;
    for (const auto& e : extensions) list += (list.empty() ? "" : " ") + e;
    throw std::runtime_error(dir + ": holds no frames (" + list + ")");
  }
  std::sort(names.begin(), names.end(), naturalLess);
  for (auto& n : names) n = (fs::path(dir) / n).string();
  return names;
}

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace bidacl::io
