# The ground station's parsers under libFuzzer (cmake/SwiftletFuzz.cmake): the video receiver
# (reassembly, resync decoding, concealment; libjpeg-turbo itself is not instrumented), the
# page's WebSocket messages with the replies built from them, and an HTTP request's target,
# Host, Origin and cookie as the server reads them.
if(NOT SWIFTLET_FUZZ OR NOT SWIFTLET_CLANGXX)
  return()
endif()
# Seed corpora of real camera-format frames: small JPEGs (4:2:2, 4:2:0, grey, restart markers)
# and their chunk datagrams, written at build time.
add_executable(make_video_corpus make_video_corpus.cpp)
target_link_libraries(make_video_corpus PRIVATE swiftlet_sim swiftlet_ports_libjpeg)
set(_corpus ${CMAKE_BINARY_DIR}/fuzz-corpus)
add_custom_command(OUTPUT ${_corpus}/stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${_corpus}/jpeg ${_corpus}/video
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_corpus}/jpeg ${_corpus}/video
  COMMAND make_video_corpus ${_corpus}/jpeg ${_corpus}/video
  COMMAND ${CMAKE_COMMAND} -E touch ${_corpus}/stamp
  DEPENDS make_video_corpus
  COMMENT "video fuzz corpora")
add_custom_target(fuzz_video_corpus ALL DEPENDS ${_corpus}/stamp)

file(GLOB _video_core ${CMAKE_SOURCE_DIR}/core/src/video/*.cpp)
swiftlet_fuzz_target(fuzz_video_receiver
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_video_receiver.cpp ${_video_core}
          ${CMAKE_SOURCE_DIR}/core/src/link/framing.cpp ${CMAKE_SOURCE_DIR}/core/src/text/text_writer.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/frame_reassembler.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/frame_decoder.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/concealment.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/video_receiver.cpp
          ${CMAKE_SOURCE_DIR}/ports/libjpeg/jpeg_codec.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/ground/include ${CMAKE_SOURCE_DIR}/ports/libjpeg
  LIBS -ljpeg
  CORPUS ${_corpus}/video
  DEPENDS fuzz_video_corpus
  MAX_LEN 8192)
swiftlet_fuzz_target(fuzz_page_messages
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_page_messages.cpp ${CMAKE_SOURCE_DIR}/ground/src/page_messages.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/ground/include
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/page_messages
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/page_messages.dict
  MAX_LEN 4096)
swiftlet_fuzz_target(fuzz_http_request
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_http_request.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/static_files.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/host_policy.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/access_token.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/ground/include
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/http_request
  DICT ${CMAKE_CURRENT_SOURCE_DIR}/http_request.dict
  MAX_LEN 2048)
swiftlet_fuzz_target(fuzz_mavlink_parser
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_mavlink_parser.cpp
          ${CMAKE_SOURCE_DIR}/ground/mavlink/src/codec.cpp
          ${CMAKE_SOURCE_DIR}/ground/mavlink/src/frame.cpp
          ${CMAKE_SOURCE_DIR}/ports/mbedtls/sha256.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/ground/mavlink/include ${CMAKE_SOURCE_DIR}/ports/mbedtls
  LIBS -lmbedcrypto
  CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/mavlink
  MAX_LEN 1024)
