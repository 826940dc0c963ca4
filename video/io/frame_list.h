#pragma once
#include <string>
#include <vector>

namespace bidacl::io {

// "frame2" < "frame10": digit runs compare by value, the rest byte by byte.
bool naturalLess(const std::string& a, const std::string& b);

// The image files (png, jpg, jpeg, bmp, tif, tiff, ppm; any case; PFM is a disparity format, not a frame) of a directory,
// naturally sorted, as full paths. Throws naming the directory when it is missing,
// not a directory, or holds no such file.
std::vector<std::string> listFrames(const std::string& dir, const std::vector<std::string>& extensions = {});

// The file name without directory and extension ("out/0007.png" → "0007").
std::string stem(const std::string& path);

}  // namespace bidacl::io
