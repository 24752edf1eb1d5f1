// Writes the video fuzz targets' seed corpora: small camera-format JPEGs (4:2:2, 4:2:0, grey,
// with restart markers) for the scanner, and their chunk datagrams for the receiver.
#include <cstdio>
#include <string>
#include <vector>

#include "jpeg_codec.h"
#include "swiftlet/link/framing.h"
#include "swiftlet/sim/camera_scene.h"
#include "swiftlet/video/chunker.h"

namespace {
void write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_video_corpus JPEG_DIR DATAGRAM_DIR\n");
    return 2;
  }
  using namespace swiftlet;
  for (int variant = 0; variant < 4; ++variant) {
    jpeg::Image im;
    sim::render_panning_frame(variant * 7, im, 96, 64);
    jpeg::EncodeOptions o;
    o.subsample_422 = variant != 1;
    o.grayscale = variant == 2;
    o.restart_interval = variant == 3 ? 5 : 0;
    const std::vector<std::uint8_t> f = jpeg::encode(im, o);
    std::vector<std::uint8_t> scanner_input{64};  // byte 0: chunk size 64 + 4 * 64 = 320
    scanner_input.insert(scanner_input.end(), f.begin(), f.end());
    write(std::string(argv[1]) + "/seed" + std::to_string(variant), scanner_input);

    video::ChunkerSettings cs;
    cs.chunk_size = 200;
    cs.parity_chunks = variant == 0 ? 1 : 0;
    video::VideoChunker chunker(cs);
    std::vector<std::uint8_t> stream;
    std::uint8_t payload[link::kMaxPacket], packet[link::kMaxPacket];
    for (std::uint32_t id = 1; id <= 2; ++id) {
      chunker.begin_frame(f.data(), f.size(), id, id * 40000);
      for (int j = 0; !chunker.done(); ++j) {
        const std::size_t n = chunker.next_chunk(payload, sizeof payload);
        const std::size_t size = video::frame_chunk(0, 0, payload, n, packet, sizeof packet);
        if (id == 2 && j == 1) continue;  // one loss, so the seeds reach the resync path
        stream.push_back(static_cast<std::uint8_t>(size));
        stream.push_back(static_cast<std::uint8_t>(size >> 8));
        stream.insert(stream.end(), packet, packet + size);
      }
    }
    write(std::string(argv[2]) + "/seed" + std::to_string(variant), stream);
  }
  return 0;
}
