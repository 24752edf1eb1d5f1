// libFuzzer target for the ground's video path: the input is a sequence of datagrams (16-bit
// little-endian length, bytes), fed to a VideoReceiver that reassembles, decodes (resync
// decoder + libjpeg-turbo) and conceals what it can, with the clock advancing per datagram.
#include <cstddef>
#include <cstdint>

#include "swiftlet/ground/video_receiver.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  swiftlet::ground::VideoReceiverSettings settings;
  settings.reassembly.max_frames = 3;
  settings.size = {0, 0};  // any size and rate: the decoder behind the guards is what is fuzzed
  settings.max_fps = 0.0;
  settings.concealment = static_cast<swiftlet::ground::Concealment>(size % 3);
  swiftlet::ground::VideoReceiver rx(settings);
  std::uint64_t now = 1;
  std::size_t at = 0;
  while (at + 2 <= size) {
    const std::size_t n = data[at] | (std::size_t{data[at + 1]} << 8);
    at += 2;
    const std::size_t take = n < size - at ? n : size - at;
    rx.on_datagram(data + at, take, now);
    at += take;
    now += 1500;
    rx.poll(now);
  }
  rx.poll(now + 1000000, true);
  return 0;
}
