// Pictures for the video path. Two sources:
//  - render_panning_frame: the video benchmark's synthetic sequence (docs/video.md): a camera
//    panning 5 px right and 2 px down per frame over a multi-scale texture with hard edges and
//    text-like blocks, a moving red disc, a moving blue bar and a frame counter;
//  - SceneRenderer: what the simulated drone's camera sees from its pose: sky, horizon, a
//    textured ground with a runway and a few boxes (a ray caster, one ray per pixel).
#pragma once

#include <cstdint>

#include "jpeg_codec.h"
#include "swiftlet/math/quaternion.h"
#include "swiftlet/math/vec3.h"

namespace swiftlet::sim {

inline constexpr int kCameraWidth = 640;
inline constexpr int kCameraHeight = 480;

void render_panning_frame(int index, jpeg::Image& out, int width = kCameraWidth,
                          int height = kCameraHeight);

// A four-digit seven-segment counter on a black box (76 x 36 px) with its corner at (x0, y0):
// the panning sequence's frame number, and the simulated camera's frame-count overlay.
void draw_counter(jpeg::Image& out, int value, int x0, int y0);

struct CameraMount {
  float pitch_up_rad = 0.15f;       // camera tilted up from the body x axis (FPV style)
  float horizontal_fov_rad = 1.2f;  // ~69 degrees, the OV5640 module's lens class
};

class SceneRenderer {
 public:
  explicit SceneRenderer(CameraMount mount = {}) : mount_(mount) {}
  // position: NED metres (down negative above ground); attitude: body to NED.
  void render(const Vec3& position_ned, const Quaternion& attitude, jpeg::Image& out,
              int width = kCameraWidth, int height = kCameraHeight) const;

 private:
  CameraMount mount_;
};

}  // namespace swiftlet::sim
