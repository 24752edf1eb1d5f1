# The core's parsers under libFuzzer (cmake/SwiftletFuzz.cmake): every link decoder, and the
# drone's JPEG scanner (from the camera-format frames ground/fuzz generates).
swiftlet_fuzz_target(fuzz_link_decoders
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_link_decoders.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/framing.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/messages.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/authenticator.cpp
          ${CMAKE_SOURCE_DIR}/core/src/link/sender_table.cpp
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/link_decoders
  MAX_LEN 1300)
swiftlet_fuzz_target(fuzz_jpeg_scanner
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_jpeg_scanner.cpp
          ${CMAKE_SOURCE_DIR}/core/src/video/jpeg_header.cpp
          ${CMAKE_SOURCE_DIR}/core/src/video/resync_index.cpp
          ${CMAKE_SOURCE_DIR}/core/src/video/scan_decoder.cpp
  CORPUS ${CMAKE_BINARY_DIR}/fuzz-corpus/jpeg
  DEPENDS fuzz_video_corpus
  MAX_LEN 4096)
