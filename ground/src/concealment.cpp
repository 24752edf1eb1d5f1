#include "swiftlet/ground/concealment.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace swiftlet::ground {

const char* to_string(Concealment c) {
  switch (c) {
    case Concealment::kPaper:
      return "paper";
    case Concealment::kPrevious:
      return "previous";
    case Concealment::kMotion:
      return "motion";
  }
  return "?";
}

bool parse_concealment(const char* name, Concealment& out) {
  for (Concealment c : {Concealment::kPaper, Concealment::kPrevious, Concealment::kMotion}) {
    if (std::strcmp(name, to_string(c)) == 0) {
      out = c;
      return true;
    }
  }
  return false;
}

namespace {

// Offset of channel c of pixel (x, y) in an interleaved RGB buffer `width` pixels wide, computed
// in size_t so that no int product can overflow.
std::size_t rgb_index(int width, int x, int y, int c) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
          static_cast<std::size_t>(x)) *
             3 +
         static_cast<std::size_t>(c);
}

// Integer luma (BT.601 weights 0.299/0.587/0.114 in 1/256) of a whole image.
void luma_plane(const jpeg::Image& im, std::vector<std::uint8_t>& out) {
  const std::size_t n = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
  out.resize(n);
  const std::uint8_t* p = im.rgb.data();
  for (std::size_t i = 0; i < n; ++i, p += 3) {
    out[i] = static_cast<std::uint8_t>((77u * p[0] + 150u * p[1] + 29u * p[2]) >> 8);
  }
}

struct Planes {
  int w = 0, h = 0;
  std::vector<std::uint8_t> cur, prev;
  int at(const std::vector<std::uint8_t>& p, int x, int y) const {
    x = std::clamp(x, 0, w - 1);
    y = std::clamp(y, 0, h - 1);
    return p[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
             static_cast<std::size_t>(x)];
  }
};

// Sum of absolute luma differences between the current MCU at (x0, y0) and the previous
// frame displaced by (dx, dy), over every `step`-th pixel; stops early once past `limit`.
int block_sad(const Planes& p, int x0, int y0, int bw, int bh, int dx, int dy, int step,
              int limit = 1 << 30) {
  int sad = 0;
  const bool inside = x0 + dx >= 0 && y0 + dy >= 0 && x0 + dx + bw <= p.w && y0 + dy + bh <= p.h &&
                      x0 + bw <= p.w && y0 + bh <= p.h;
  if (!inside) {
    for (int y = 0; y < bh; y += step)
      for (int x = 0; x < bw; x += step)
        sad += std::abs(p.at(p.cur, x0 + x, y0 + y) - p.at(p.prev, x0 + x + dx, y0 + y + dy));
    return sad;
  }
  const auto w = static_cast<std::size_t>(p.w);
  for (int y = 0; y < bh && sad <= limit; y += step) {
    const std::uint8_t* c =
        p.cur.data() + static_cast<std::size_t>(y0 + y) * w + static_cast<std::size_t>(x0);
    const std::uint8_t* q = p.prev.data() + static_cast<std::size_t>(y0 + y + dy) * w +
                            static_cast<std::size_t>(x0 + dx);
    for (int x = 0; x < bw; x += step) sad += std::abs(int{c[x]} - int{q[x]});
  }
  return sad;
}

MotionVector search(const Planes& p, int x0, int y0, int bw, int bh, MotionVector centre, int rx,
                    int ry, int step, int pixel_step, int* best_sad = nullptr) {
  MotionVector best = centre;
  int best_cost = block_sad(p, x0, y0, bw, bh, centre.dx, centre.dy, pixel_step);
  for (int dy = centre.dy - ry; dy <= centre.dy + ry; dy += step) {
    for (int dx = centre.dx - rx; dx <= centre.dx + rx; dx += step) {
      const int cost = block_sad(p, x0, y0, bw, bh, dx, dy, pixel_step, best_cost);
      if (cost < best_cost) {
        best_cost = cost;
        best = {dx, dy};
      }
    }
  }
  if (best_sad) *best_sad = best_cost;
  return best;
}

bool same_size(const jpeg::Image& a, const jpeg::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size() && !b.empty();
}

void copy_block(jpeg::Image& dst, const jpeg::Image& src, int x0, int y0, int bw, int bh,
                MotionVector v) {
  const int x1 = std::min(x0 + bw, dst.width), y1 = std::min(y0 + bh, dst.height);
  for (int y = y0; y < y1; ++y) {
    const int sy = std::clamp(y + v.dy, 0, src.height - 1);
    for (int x = x0; x < x1; ++x) {
      const int sx = std::clamp(x + v.dx, 0, src.width - 1);
      std::memcpy(&dst.rgb[rgb_index(dst.width, x, y, 0)],
                  &src.rgb[rgb_index(src.width, sx, sy, 0)], 3);
    }
  }
}

// Where each MCU of a frame sits, in pixels.
struct McuGrid {
  explicit McuGrid(const DecodedFrame& f)
      : bw(f.mcu_width), bh(f.mcu_height), mcus_x(f.mcus_x), mcus_y(f.mcus_y) {}
  int bw, bh;
  int mcus_x, mcus_y;
  std::uint32_t count() const {
    return static_cast<std::uint32_t>(mcus_x) * static_cast<std::uint32_t>(mcus_y);
  }
  int x(std::uint32_t m) const {
    return static_cast<int>(m % static_cast<std::uint32_t>(mcus_x)) * bw;
  }
  int y(std::uint32_t m) const {
    return static_cast<int>(m / static_cast<std::uint32_t>(mcus_x)) * bh;
  }
};

// A block whose luma spans less than this (sampled every other pixel) is flat: any vector
// matches it, so it says nothing about the motion.
constexpr int kMinTextureSpan = 24;

bool textured(const Planes& p, int x0, int y0, int bw, int bh) {
  int lo = 255, hi = 0;
  for (int y = 0; y < bh; y += 2)
    for (int x = 0; x < bw; x += 2) {
      const int v = p.at(p.cur, x0 + x, y0 + y);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  return hi - lo >= kMinTextureSpan;
}

// Global motion: block matching of textured received MCUs on a sparse grid (a coarse search at
// 2-pixel steps on every other pixel, refined at full resolution, also tried around the last
// frame's vector), then the component-wise median, robust to moving objects. Keeps `last`
// when no MCU qualifies.
MotionVector global_motion(const Planes& p, const McuGrid& g, const std::vector<std::uint8_t>& ok,
                           MotionVector last) {
  std::vector<int> xs, ys;
  constexpr int kRangeX = 24, kRangeY = 16;
  constexpr int kGrid = 8;  // an 8 x 8 grid of candidate MCUs: enough for a robust median
  const int step_x = std::max(1, g.mcus_x / kGrid), step_y = std::max(1, g.mcus_y / kGrid);
  for (int my = step_y / 2; my < g.mcus_y; my += step_y) {
    for (int mx = step_x / 2; mx < g.mcus_x; mx += step_x) {
      const std::uint32_t m =
          static_cast<std::uint32_t>(my) * static_cast<std::uint32_t>(g.mcus_x) +
          static_cast<std::uint32_t>(mx);
      if (!ok[m]) continue;
      const int x0 = g.x(m), y0 = g.y(m);
      if (!textured(p, x0, y0, g.bw, g.bh)) continue;
      int coarse_cost = 0, predicted_cost = 0;
      MotionVector v = search(p, x0, y0, g.bw, g.bh, {}, kRangeX, kRangeY, 2, 2, &coarse_cost);
      const MotionVector w = search(p, x0, y0, g.bw, g.bh, last, 1, 1, 1, 2, &predicted_cost);
      if (predicted_cost <= coarse_cost) v = w;
      v = search(p, x0, y0, g.bw, g.bh, v, 1, 1, 1, 1);
      xs.push_back(v.dx);
      ys.push_back(v.dy);
    }
  }
  if (xs.empty()) return last;
  std::nth_element(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(xs.size() / 2), xs.end());
  std::nth_element(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(ys.size() / 2), ys.end());
  return {xs[xs.size() / 2], ys[ys.size() / 2]};
}

// A received MCU's own vector (a small search around the global one), found on first use.
class LocalVectors {
 public:
  LocalVectors(const Planes& p, const McuGrid& g, MotionVector global)
      : p_(p), g_(g), global_(global), vectors_(g.count()), known_(g.count(), 0) {}
  MotionVector operator()(std::uint32_t m) {
    if (!known_[m]) {
      vectors_[m] = search(p_, g_.x(m), g_.y(m), g_.bw, g_.bh, global_, 3, 3, 1, 1);
      known_[m] = 1;
    }
    return vectors_[m];
  }

 private:
  const Planes& p_;
  const McuGrid& g_;
  MotionVector global_;
  std::vector<MotionVector> vectors_;
  std::vector<std::uint8_t> known_;
};

// Which of a lost MCU's four neighbours arrived.
struct Neighbours {
  bool up = false, down = false, left = false, right = false;
  bool any() const { return up || down || left || right; }
};

Neighbours received_neighbours(const McuGrid& g, const std::vector<std::uint8_t>& ok,
                               std::uint32_t m) {
  const auto columns = static_cast<std::uint32_t>(g.mcus_x);
  const std::uint32_t mx = m % columns, my = m / columns;
  Neighbours n;
  n.up = my > 0 && ok[m - columns];
  n.down = my + 1 < static_cast<std::uint32_t>(g.mcus_y) && ok[m + columns];
  n.left = mx > 0 && ok[m - 1];
  n.right = mx + 1 < columns && ok[m + 1];
  return n;
}

// How badly the previous frame's block displaced by v continues the received pixels just
// outside the lost MCU: sum of absolute luma steps across each received edge.
int boundary_cost(const Planes& p, const McuGrid& g, std::uint32_t m, MotionVector v,
                  Neighbours n) {
  const int x0 = g.x(m), y0 = g.y(m), bw = g.bw, bh = g.bh;
  int cost = 0;
  for (int x = 0; x < bw; ++x) {
    if (n.up)
      cost += std::abs(p.at(p.prev, x0 + x + v.dx, y0 + v.dy) - p.at(p.cur, x0 + x, y0 - 1));
    if (n.down)
      cost +=
          std::abs(p.at(p.prev, x0 + x + v.dx, y0 + bh - 1 + v.dy) - p.at(p.cur, x0 + x, y0 + bh));
  }
  for (int y = 0; y < bh; ++y) {
    if (n.left)
      cost += std::abs(p.at(p.prev, x0 + v.dx, y0 + y + v.dy) - p.at(p.cur, x0 - 1, y0 + y));
    if (n.right)
      cost +=
          std::abs(p.at(p.prev, x0 + bw - 1 + v.dx, y0 + y + v.dy) - p.at(p.cur, x0 + bw, y0 + y));
  }
  return cost;
}

// Candidates {global, zero, the received neighbours' own vectors}, the lowest boundary cost
// winning (global on a tie); an MCU with no received neighbour takes the global vector.
MotionVector vector_for_lost_mcu(const Planes& p, const McuGrid& g,
                                 const std::vector<std::uint8_t>& ok, std::uint32_t m,
                                 MotionVector global, LocalVectors& local) {
  const Neighbours n = received_neighbours(g, ok, m);
  if (!n.any()) return global;
  const auto columns = static_cast<std::uint32_t>(g.mcus_x);
  MotionVector candidates[6] = {global, {}, global, global, global, global};
  int count = 2;
  if (n.up) candidates[count++] = local(m - columns);
  if (n.down) candidates[count++] = local(m + columns);
  if (n.left) candidates[count++] = local(m - 1);
  if (n.right) candidates[count++] = local(m + 1);
  MotionVector best = global;
  int best_cost = boundary_cost(p, g, m, best, n);
  for (int i = 1; i < count; ++i) {
    const int cost = boundary_cost(p, g, m, candidates[i], n);
    if (cost < best_cost) {
      best_cost = cost;
      best = candidates[i];
    }
  }
  return best;
}

}  // namespace

std::uint32_t Concealer::conceal(DecodedFrame& frame, const jpeg::Image& previous) {
  const std::uint32_t lost = frame.mcu_count() - frame.mcus_decoded;
  if (lost == 0 || frame.image.empty()) return 0;
  const bool have_previous = same_size(frame.image, previous);
  if (mode_ == Concealment::kPaper || !have_previous) {
    fill_paper(frame);
  } else if (mode_ == Concealment::kPrevious) {
    fill_previous(frame, previous);
  } else {
    fill_motion(frame, previous);
  }
  return lost;
}

void Concealer::fill_paper(DecodedFrame& f) const {
  jpeg::Image& im = f.image;
  const int bw = f.mcu_width, bh = f.mcu_height;
  for (std::uint32_t m = 0; m < f.mcu_count(); ++m) {
    if (f.mcu_ok[m]) continue;
    const int x0 = static_cast<int>(m % f.mcus_x) * bw, y0 = static_cast<int>(m / f.mcus_x) * bh;
    for (int y = y0; y < std::min(y0 + bh, im.height); ++y)
      for (int x = x0; x < std::min(x0 + bw, im.width); ++x)
        std::memset(&im.rgb[rgb_index(im.width, x, y, 0)], 128, 3);
  }
  // Gaussian blur (5-tap binomial 1 4 6 4 1, separable) over each lost MCU and a 4-pixel margin,
  // reading from a copy, so the grey patch fades into its surroundings.
  const jpeg::Image src = im;
  constexpr int kMargin = 4;
  constexpr int kTaps[5] = {1, 4, 6, 4, 1};
  const int w = im.width, h = im.height;
  auto index = [w](int x, int y, int c) { return rgb_index(w, x, y, c); };
  std::vector<int> rows;  // the horizontal pass over the region plus 2 rows each side
  for (std::uint32_t m = 0; m < f.mcu_count(); ++m) {
    if (f.mcu_ok[m]) continue;
    const int x0 = std::max(0, static_cast<int>(m % f.mcus_x) * bw - kMargin);
    const int x1 = std::min(w, static_cast<int>(m % f.mcus_x) * bw + bw + kMargin);
    const int y0 = std::max(0, static_cast<int>(m / f.mcus_x) * bh - kMargin);
    const int y1 = std::min(h, static_cast<int>(m / f.mcus_x) * bh + bh + kMargin);
    const int rw = x1 - x0, rh = y1 - y0 + 4;
    rows.assign(rgb_index(rw, 0, rh, 0), 0);
    for (int j = 0; j < rh; ++j) {
      const int y = std::clamp(y0 - 2 + j, 0, h - 1);
      for (int i = 0; i < rw; ++i)
        for (int c = 0; c < 3; ++c) {
          int sum = 0;
          for (int t = 0; t < 5; ++t)
            sum += kTaps[t] * src.rgb[index(std::clamp(x0 + i + t - 2, 0, w - 1), y, c)];
          rows[rgb_index(rw, i, j, c)] = sum;
        }
    }
    for (int j = 0; j < y1 - y0; ++j)
      for (int i = 0; i < rw; ++i)
        for (int c = 0; c < 3; ++c) {
          int sum = 0;
          for (int t = 0; t < 5; ++t) sum += kTaps[t] * rows[rgb_index(rw, i, j + t, c)];
          im.rgb[index(x0 + i, y0 + j, c)] = static_cast<std::uint8_t>((sum + 128) / 256);
        }
  }
}

void Concealer::fill_previous(DecodedFrame& f, const jpeg::Image& previous) const {
  for (std::uint32_t m = 0; m < f.mcu_count(); ++m) {
    if (f.mcu_ok[m]) continue;
    copy_block(f.image, previous, static_cast<int>(m % f.mcus_x) * f.mcu_width,
               static_cast<int>(m / f.mcus_x) * f.mcu_height, f.mcu_width, f.mcu_height, {});
  }
}

// Motion-compensated concealment in three steps: the frame's global motion from its received
// MCUs, then for each lost MCU the vector whose displaced block best continues its received
// neighbours, then the copy.
void Concealer::fill_motion(DecodedFrame& f, const jpeg::Image& previous) {
  Planes p;
  p.w = f.image.width;
  p.h = f.image.height;
  luma_plane(f.image, p.cur);
  luma_plane(previous, p.prev);
  const McuGrid grid{f};
  global_ = global_motion(p, grid, f.mcu_ok, global_);
  LocalVectors local(p, grid, global_);
  for (std::uint32_t m = 0; m < grid.count(); ++m) {
    if (f.mcu_ok[m]) continue;
    const MotionVector v = vector_for_lost_mcu(p, grid, f.mcu_ok, m, global_, local);
    copy_block(f.image, previous, grid.x(m), grid.y(m), grid.bw, grid.bh, v);
  }
}

}  // namespace swiftlet::ground
