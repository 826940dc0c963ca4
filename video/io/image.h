#pragma once
#include <cstddef>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "net/reference/host_tensor.h"

namespace bidacl::io {

// An image file decoded by OpenCV as stored (IMREAD_UNCHANGED). A PNG's header is checked
// against the file's size before OpenCV allocates: deflate packs at most 1032 bytes into
// one, so a header claiming more pixels than that is refused naming the file and both
// sizes. Throws naming the file when it is missing or not a readable image.
cv::Mat readImage(const std::string& path);
// The same from bytes in memory; errors name `path`.
cv::Mat decodeImage(const uint8_t* data, size_t size, const std::string& path);

// Reads an image file (PNG, JPEG, … whatever OpenCV decodes) as (3, H, W) RGB floats in
// 0..255, the networks' input convention. Grey and infrared frames are replicated to
// three channels, alpha is dropped, 16-bit images are scaled to 0..255.
ref::HostTensor readRgb(const std::string& path);

// Writes (3, H, W) RGB or (1, H, W) grey floats in 0..255 as an 8-bit image (format from
// the extension), atomically.
void writeImage8(const std::string& path, const ref::HostTensor& image);

// KITTI's 16-bit PNG disparity: value = round(disparity·256), 0 = invalid. Read gives
// (1, H, W) disparity in pixels with invalid pixels as 0.
ref::HostTensor readDisparityPng16(const std::string& path);
ref::HostTensor decodeDisparityPng16(const uint8_t* data, size_t size, const std::string& path);
void writeDisparityPng16(const std::string& path, const ref::HostTensor& disparity);

// Encodes with OpenCV into memory and writes atomically (the extension picks the codec).
void writeEncoded(const std::string& path, const cv::Mat& image);

}  // namespace bidacl::io
