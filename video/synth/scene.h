#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "video/synth/geometry.h"
#include "video/synth/texture.h"

namespace bidacl::synth {

// Shapes in their own (object) coordinates, centred at the origin.
struct Shape {
  enum class Kind {
    Sphere,     // radius size.x; a camera inside sees its inner surface (the backdrop)
    Box,        // half extents size
    Rectangle,  // the z = 0 plane, |x| ≤ size.x, |y| ≤ size.y (a textured panel)
    Plane,      // the whole z = 0 plane (the ground)
  };
  Kind kind = Kind::Sphere;
  Vec3 size{1, 1, 1};
};

// The radius of the smallest origin-centred sphere holding the shape (infinite for Plane).
double boundingRadius(const Shape& shape);

// Constant linear and angular velocity (per frame; time t is the frame index, and may be
// fractional): at time t the object is rotated by angularVelocity·t about its centre,
// after its start rotation, and its centre has moved by velocity·t.
struct Motion {
  Pose start;
  Vec3 velocity;
  Vec3 angularVelocity;  // axis · radians per frame, in world coordinates
  Pose at(double t) const { return {rotation(angularVelocity * t) * start.R, start.t + velocity * t}; }
};

struct Material {
  Texture texture;
  double specular = 0;  // strength of the highlight relative to the scene's setting
  double shininess = 30;
};

struct Object {
  std::string name;
  Shape shape;
  Material material;
  Motion motion;
};

// Pinhole intrinsics in pixels; pixel centres at integer coordinates (docs/release-conventions.md#alignment), so the
// ray of pixel (x, y) has direction ((x − cx)/fx, (y − cy)/fy, 1) in camera coordinates
// (x right, y down, z forward).
struct Intrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

// A rectified stereo rig: the right camera sits `baseline` metres along the left
// camera's x axis with the same orientation, so a point at depth Z has disparity
// x_left − x_right = fx·baseline / Z > 0 on the same row.
struct Rig {
  Intrinsics intrinsics;
  double baseline = 0.12;
  Motion motion;          // world from left camera
  // Hand-held shake: sinusoidal offsets of the camera position (metres) and rotation
  // (radians) with per-axis periods (frames) and phases.
  Vec3 shakeTranslation, shakeRotation, shakePeriod{37, 53, 29}, shakePhase;

  Pose leftAt(double t) const;
  Pose rightAt(double t) const { return leftAt(t) * Pose{Mat3{}, Vec3(baseline, 0, 0)}; }
};

// The shape of the exposure drift; its size is a photometric setting (Effects). With
// amplitude a, camera v has gain (1 + a·viewOffset[v]) · (1 + a·(0.6 sin(2πt/periodA +
// phaseA[v]) + 0.4 sin(2πt/periodB + phaseB[v]))) at frame t: slow auto-exposure
// changes that differ between the two cameras.
struct Exposure {
  double periodA = 60, periodB = 23;
  double phaseA[2] = {0, 0}, phaseB[2] = {0, 0};
  double viewOffset[2] = {0, 0};
  double gain(double t, int view, double amplitude) const;
};

struct Scene {
  Rig rig;
  std::vector<Object> objects;
  Vec3 towardLight = normalized(Vec3(-0.4, -1.0, -0.6));  // world direction to a distant light (y is down)
  double ambient = 0.35;
  Exposure exposure;
  uint64_t seed = 0;  // sensor noise stream
};

}  // namespace bidacl::synth
