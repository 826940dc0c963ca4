#pragma once
#include <string>
#include <vector>

namespace bidacl::datasets {

// One frame of one view in Dynamic Replica's frame_annotations_<split>.jgz (PyTorch3D
// Implicitron FrameAnnotation + camera_name), paths resolved against the split directory.
struct DynamicReplicaFrame {
  int number = 0;
  std::string image, depth, flow, flowMask;
  int height = 0, width = 0;
  // viewpoint: focal_length[0], intrinsics_format, T.
  double focal = 0;
  std::string intrinsicsFormat = "ndc_norm_image_bounds";
  double translation[3] = {0, 0, 0};
};

struct DynamicReplicaAnnotations {
  std::string sequence;
  std::vector<DynamicReplicaFrame> left, right;  // sorted by frame_number
  // The file lists this sequence's frames out of frame_number order (the release keeps
  // the file's order; bidacl sorts, README "Dynamic Replica").
  bool reordered = false;
};

// The annotation list (JSON text) grouped by sequence, sequences in order of first
// appearance as the release's loader keeps them, each view's frames sorted by
// frame_number. Throws std::runtime_error naming `file` and the annotation at fault
// for anything missing, mistyped or out of range. Touches no file.
std::vector<DynamicReplicaAnnotations> parseDynamicReplicaAnnotations(const std::string& json, const std::string& file,
                                                                      const std::string& splitDir);

}  // namespace bidacl::datasets
