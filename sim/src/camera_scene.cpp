#include "swiftlet/sim/camera_scene.h"

#include <algorithm>
#include <cmath>

namespace swiftlet::sim {

namespace {

// A 32-bit integer hash (lowbias32, C. Wellons' hash-prospector constants): cheap, well mixed.
std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
std::uint32_t hash2(int x, int y, std::uint32_t salt) {
  return hash(static_cast<std::uint32_t>(x) * 0x9E3779B1u ^
              hash(static_cast<std::uint32_t>(y) + salt));
}
float unit(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }

// Bilinear value noise with lattice spacing `scale`, in [0, 1].
float value_noise(float x, float y, float scale, std::uint32_t salt) {
  const float fx = x / scale, fy = y / scale;
  const float x0 = std::floor(fx), y0 = std::floor(fy);
  const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
  float tx = fx - x0, ty = fy - y0;
  tx = tx * tx * (3.0f - 2.0f * tx);
  ty = ty * ty * (3.0f - 2.0f * ty);
  const float a = unit(hash2(ix, iy, salt)), b = unit(hash2(ix + 1, iy, salt));
  const float c = unit(hash2(ix, iy + 1, salt)), d = unit(hash2(ix + 1, iy + 1, salt));
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f) + 0.5f);
}

void put(jpeg::Image& im, int x, int y, float r, float g, float b) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  std::uint8_t* p =
      im.rgb.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(im.width) +
                       static_cast<std::size_t>(x)) *
                          3;
  p[0] = to_byte(r);
  p[1] = to_byte(g);
  p[2] = to_byte(b);
}

void resize(jpeg::Image& im, int width, int height) {
  im.width = width;
  im.height = height;
  im.rgb.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0);
}

// The panning sequence's world: 96-px tiles with hard edges, three noise octaves, and
// text-like blocks (rows of dark glyph rectangles on a light panel) in some tiles.
void world_colour(int wx, int wy, float rgb[3]) {
  constexpr int kTile = 96;
  const int tx = wx >= 0 ? wx / kTile : (wx - kTile + 1) / kTile;
  const int ty = wy >= 0 ? wy / kTile : (wy - kTile + 1) / kTile;
  const std::uint32_t th = hash2(tx, ty, 17);
  const float n = 90.0f * value_noise(static_cast<float>(wx), static_cast<float>(wy), 64.0f, 1) +
                  22.0f * value_noise(static_cast<float>(wx), static_cast<float>(wy), 16.0f, 2) +
                  6.0f * value_noise(static_cast<float>(wx), static_cast<float>(wy), 4.0f, 3);
  rgb[0] = 30.0f + n + static_cast<float>(th & 63);
  rgb[1] = 30.0f + n + static_cast<float>((th >> 6) & 63);
  rgb[2] = 30.0f + n + static_cast<float>((th >> 12) & 63);
  if ((th >> 20) % 24 == 0) {
    const int lx = wx - tx * kTile, ly = wy - ty * kTile;
    if (lx >= 8 && lx < kTile - 8 && ly >= 8 && ly < kTile - 8) {
      const int row = (ly - 8) / 11, in_row = (ly - 8) % 11;
      const int col = (lx - 8) / 7, in_col = (lx - 8) % 7;
      const bool glyph =
          in_row < 8 && in_col < 5 && (hash2(tx * 97 + col, ty * 89 + row, 5) & 3) != 0;
      const float v = glyph ? 25.0f : 225.0f;
      rgb[0] = rgb[1] = rgb[2] = v;
    }
  }
}

// Seven-segment digits for the frame counter: segments a..g as bits 0..6.
constexpr std::uint8_t kSegments[10] = {0x3F, 0x06, 0x5B, 0x4F, 0x66, 0x6D, 0x7D, 0x07, 0x7F, 0x6F};
void draw_digit(jpeg::Image& im, int x0, int y0, int digit) {
  constexpr int w = 14, h = 24, t = 3;
  const std::uint8_t s = kSegments[digit];
  auto bar = [&](int x, int y, int bw, int bh) {
    for (int y1 = y; y1 < y + bh; ++y1)
      for (int x1 = x; x1 < x + bw; ++x1) put(im, x1, y1, 255, 255, 255);
  };
  if (s & 0x01) bar(x0, y0, w, t);
  if (s & 0x02) bar(x0 + w - t, y0, t, h / 2);
  if (s & 0x04) bar(x0 + w - t, y0 + h / 2, t, h / 2);
  if (s & 0x08) bar(x0, y0 + h - t, w, t);
  if (s & 0x10) bar(x0, y0 + h / 2, t, h / 2);
  if (s & 0x20) bar(x0, y0, t, h / 2);
  if (s & 0x40) bar(x0, y0 + h / 2 - 1, w, t);
}

}  // namespace

void render_panning_frame(int index, jpeg::Image& out, int width, int height) {
  resize(out, width, height);
  const int ox = 5 * index, oy = 2 * index;
  float rgb[3];
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      world_colour(x + ox, y + oy, rgb);
      put(out, x, y, rgb[0], rgb[1], rgb[2]);
    }
  }
  const float f = static_cast<float>(index);
  const float cx = std::fmod(80.0f + 6.0f * f, static_cast<float>(width) + 80.0f) - 40.0f;
  const float cy = 0.5f * static_cast<float>(height) + 100.0f * std::sin(f * 0.12f);
  for (int y = static_cast<int>(cy) - 41; y <= static_cast<int>(cy) + 41; ++y) {
    for (int x = static_cast<int>(cx) - 41; x <= static_cast<int>(cx) + 41; ++x) {
      const float dx = static_cast<float>(x) - cx, dy = static_cast<float>(y) - cy;
      if (dx * dx + dy * dy <= 40.0f * 40.0f) put(out, x, y, 220, 30, 30);
    }
  }
  const int bar_x = width - ((8 * index) % (width + 40));
  for (int y = height / 2 - 110; y < height / 2 + 90; ++y)
    for (int x = bar_x; x < bar_x + 28; ++x) put(out, x, y, 30, 50, 210);
  draw_counter(out, index, 8, 8);
}

void draw_counter(jpeg::Image& out, int value, int x0, int y0) {
  for (int y = y0; y < y0 + 36; ++y)
    for (int x = x0; x < x0 + 76; ++x) put(out, x, y, 0, 0, 0);
  int n = value < 0 ? 0 : value;
  for (int d = 3; d >= 0; --d, n /= 10) draw_digit(out, x0 + 6 + d * 17, y0 + 6, n % 10);
}

namespace {

struct Box {
  Vec3 min, max;
  float r, g, b;
};
// A few buildings and pylons around the take-off point (NED, metres, ground at z = 0).
constexpr Box kBoxes[] = {
    {{12.0f, -4.0f, -3.0f}, {16.0f, 1.0f, 0.0f}, 180, 90, 60},
    {{20.0f, 6.0f, -6.0f}, {24.0f, 10.0f, 0.0f}, 150, 150, 165},
    {{8.0f, 8.0f, -1.5f}, {9.5f, 9.5f, 0.0f}, 230, 200, 40},
    {{-10.0f, -12.0f, -4.0f}, {-6.0f, -8.0f, 0.0f}, 90, 130, 190},
    {{30.0f, -15.0f, -8.0f}, {34.0f, -11.0f, 0.0f}, 120, 110, 100},
};

// Ray-box slab test: distance to the entry point, or a negative value for a miss.
float hit_box(const Vec3& p, const Vec3& d, const Box& b, int& axis) {
  float t0 = 0.0f, t1 = 1e9f;
  const float ps[3] = {p.x, p.y, p.z}, ds[3] = {d.x, d.y, d.z};
  const float lo[3] = {b.min.x, b.min.y, b.min.z}, hi[3] = {b.max.x, b.max.y, b.max.z};
  axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(ds[i]) < 1e-9f) {
      if (ps[i] < lo[i] || ps[i] > hi[i]) return -1.0f;
      continue;
    }
    float a = (lo[i] - ps[i]) / ds[i], c = (hi[i] - ps[i]) / ds[i];
    if (a > c) std::swap(a, c);
    if (a > t0) {
      t0 = a;
      axis = i;
    }
    t1 = std::min(t1, c);
    if (t0 > t1) return -1.0f;
  }
  return t0 > 0.0f ? t0 : -1.0f;
}

void ground_colour(float x, float y, float distance, float rgb[3]) {
  // Fewer octaves with distance: one ray per pixel would alias fine texture far away.
  float n = 0.6f * value_noise(x, y, 8.0f, 11);
  if (distance < 40.0f) n += 0.25f * value_noise(x, y, 1.5f, 12);
  if (distance < 12.0f) n += 0.15f * value_noise(x, y, 0.3f, 13);
  const int fx = static_cast<int>(std::floor(x / 10.0f)),
            fy = static_cast<int>(std::floor(y / 10.0f));
  const float field = static_cast<float>(hash2(fx, fy, 21) & 31);
  rgb[0] = 60.0f + field + 60.0f * n;
  rgb[1] = 100.0f + field + 70.0f * n;
  rgb[2] = 40.0f + 40.0f * n;
  const float ry = y - 6.0f;  // a runway to the right of the take-off point, with centre dashes
  if (std::fabs(ry) < 3.0f && x > -20.0f && x < 200.0f) {
    const bool dash = std::fabs(ry) < 0.25f && std::fmod(std::fabs(x), 6.0f) < 3.0f;
    const float v = dash ? 235.0f : 70.0f + 25.0f * n;
    rgb[0] = rgb[1] = rgb[2] = v;
  }
}

}  // namespace

void SceneRenderer::render(const Vec3& position_ned, const Quaternion& attitude, jpeg::Image& out,
                           int width, int height) const {
  resize(out, width, height);
  const float focal = 0.5f * static_cast<float>(width) / std::tan(0.5f * mount_.horizontal_fov_rad);
  const float ct = std::cos(mount_.pitch_up_rad), st = std::sin(mount_.pitch_up_rad);
  const float cx = 0.5f * static_cast<float>(width), cy = 0.5f * static_cast<float>(height);
  // The lens sits a few centimetres above the body's origin, so a landed drone still sees the
  // ground in front of it.
  const Vec3 p{position_ned.x, position_ned.y, std::min(position_ned.z - 0.06f, -0.03f)};
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      // Camera ray (forward, right, down), tilted about the body's y axis, then to NED.
      const float dy = (static_cast<float>(u) + 0.5f - cx) / focal;
      const float dz = (static_cast<float>(v) + 0.5f - cy) / focal;
      const Vec3 body{ct + dz * st, dy, -st + dz * ct};
      const Vec3 d = rotate(attitude, body);
      float best = 1e9f;
      float rgb[3] = {0, 0, 0};
      for (const Box& b : kBoxes) {
        int axis = 0;
        const float t = hit_box(p, d, b, axis);
        if (t > 0.0f && t < best) {
          best = t;
          const float shade = axis == 2 ? 1.0f : (axis == 0 ? 0.8f : 0.62f);
          rgb[0] = b.r * shade;
          rgb[1] = b.g * shade;
          rgb[2] = b.b * shade;
        }
      }
      if (d.z > 1e-4f && p.z < 0.0f) {
        const float t = -p.z / d.z;
        if (t < best) {
          best = t;
          ground_colour(p.x + t * d.x, p.y + t * d.y, t, rgb);
        }
      }
      if (best >= 1e9f) {  // sky: brighter toward the horizon
        const float up =
            std::clamp(-d.z / std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), 0.0f, 1.0f);
        rgb[0] = 170.0f - 90.0f * up;
        rgb[1] = 200.0f - 70.0f * up;
        rgb[2] = 235.0f - 20.0f * up;
      } else {
        const float haze = std::clamp(best / 250.0f, 0.0f, 0.8f);  // distance fog
        rgb[0] += (175.0f - rgb[0]) * haze;
        rgb[1] += (195.0f - rgb[1]) * haze;
        rgb[2] += (215.0f - rgb[2]) * haze;
      }
      put(out, u, v, rgb[0], rgb[1], rgb[2]);
    }
  }
}

}  // namespace swiftlet::sim
