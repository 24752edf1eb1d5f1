// video_probe MODE [N]: the drone-side video work per frame for callgrind to count
// (scripts/count-video-instructions.sh): the resync index alone, or the whole chunker (index,
// chunk encoding, optional parity) over the synthetic sequence. Frames are made before counting.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "swiftlet/link/framing.h"
#include "swiftlet/video/chunker.h"
#include "swiftlet/video/resync_index.h"
#include "video_bench.h"

namespace swiftlet::videobench {

// noinline + external linkage so callgrind's --toggle-collect can find them by name.
__attribute__((noinline)) std::uint32_t measure_resync_index(
    const std::vector<std::uint8_t>& f, video::JpegHeader& h,
    std::vector<video::ResyncPoint>& points) {
  return build_resync_index(f.data(), f.size(), video::kDefaultChunkSize, h, points.data(),
                            points.size())
      .mcus;
}
__attribute__((noinline)) std::size_t measure_chunk_frame(video::VideoChunker& c,
                                                          const std::vector<std::uint8_t>& f,
                                                          std::uint32_t id) {
  std::uint8_t out[link::kMaxPacket];
  std::size_t bytes = 0;
  c.begin_frame(f.data(), f.size(), id, 0);
  while (!c.done()) bytes += c.next_chunk(out, sizeof out);
  return bytes;
}

}  // namespace swiftlet::videobench

int main(int argc, char** argv) {
  using namespace swiftlet;
  if (argc < 2) {
    std::fprintf(stderr, "usage: video_probe index|chunk|chunk-fec2|chunk-fec4 [FRAMES]\n");
    return 2;
  }
  const char* mode = argv[1];
  const long n = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 100;
  if (n <= 0) {
    std::fprintf(stderr, "error: FRAMES must be a positive count\n");
    return 2;
  }
  const videobench::Sequence seq = videobench::synthetic_sequence(static_cast<int>(n), 50);
  std::size_t sink = 0, bytes = 0;
  for (const auto& f : seq.jpegs) bytes += f.size();
  if (std::strcmp(mode, "index") == 0) {
    video::JpegHeader h;
    for (const auto& f : seq.jpegs) {
      std::vector<video::ResyncPoint> points((f.size() + 999) / 1000);
      sink += videobench::measure_resync_index(f, h, points);
    }
  } else if (std::strncmp(mode, "chunk", 5) == 0) {
    video::ChunkerSettings s;
    if (std::strcmp(mode, "chunk-fec2") == 0) s.parity_chunks = 2;
    if (std::strcmp(mode, "chunk-fec4") == 0) s.parity_chunks = 4;
    static video::VideoChunker chunker(s);  // ~10 KB of parity buffers: not on the stack
    std::uint32_t id = 1;
    for (const auto& f : seq.jpegs) sink += videobench::measure_chunk_frame(chunker, f, id++);
  } else {
    std::fprintf(stderr, "error: unknown mode '%s'\n", mode);
    return 2;
  }
  std::printf("%s x%ld frames, mean %zu bytes (%zu)\n", mode, n,
              bytes / static_cast<std::size_t>(n), sink);
  return 0;
}
