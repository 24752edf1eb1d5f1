# Fuzz targets, built with clang's libFuzzer (the host build may use GCC), and a short, bounded
# fuzz run in CTest.
find_program(SWIFTLET_CLANGXX clang++)
if(NOT SWIFTLET_CLANGXX)
  message(WARNING "clang++ not found: link decoder fuzzing skipped (scripts/install-deps.sh installs it)")
  return()
endif()

# swiftlet_fuzz_target(NAME SOURCES ... [INCLUDES dirs...] [LIBS flags...]): one libFuzzer
# binary in bin/, with ASan and UBSan, any finding fatal.
function(swiftlet_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;INCLUDES;LIBS" ${ARGN})
  set(out ${CMAKE_BINARY_DIR}/bin/${name})
  set(includes -I${CMAKE_SOURCE_DIR}/core/include)
  foreach(dir ${F_INCLUDES})
    list(APPEND includes -I${dir})
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND ${SWIFTLET_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=all ${includes} ${F_SOURCES} ${F_LIBS} -o ${out}
    DEPENDS ${F_SOURCES}
    COMMENT "libFuzzer target ${name}"
    VERBATIM)
  set(${name}_binary ${out} PARENT_SCOPE)
endfunction()

swiftlet_fuzz_target(fuzz_link_decoders SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_link_decoders.cpp
  ${CMAKE_SOURCE_DIR}/core/src/link/protocol.cpp
  ${CMAKE_SOURCE_DIR}/core/src/link/authenticator.cpp)
set(_out ${fuzz_link_decoders_binary})

# The video path: the drone's JPEG scanner (portable core) and the ground's receiver (with
# libjpeg-turbo, which is not instrumented).
file(GLOB _video_core ${CMAKE_SOURCE_DIR}/core/src/video/*.cpp)
swiftlet_fuzz_target(fuzz_jpeg_scanner SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_jpeg_scanner.cpp
  ${CMAKE_SOURCE_DIR}/core/src/video/jpeg_header.cpp
  ${CMAKE_SOURCE_DIR}/core/src/video/resync_index.cpp
  ${CMAKE_SOURCE_DIR}/core/src/video/scan_decoder.cpp)
set(_scanner_out ${fuzz_jpeg_scanner_binary})
swiftlet_fuzz_target(fuzz_video_receiver
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_video_receiver.cpp ${_video_core}
          ${CMAKE_SOURCE_DIR}/core/src/link/protocol.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/frame_reassembler.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/frame_decoder.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/concealment.cpp
          ${CMAKE_SOURCE_DIR}/ground/src/video_receiver.cpp
          ${CMAKE_SOURCE_DIR}/ports/libjpeg/jpeg_codec.cpp
  INCLUDES ${CMAKE_SOURCE_DIR}/ground/include ${CMAKE_SOURCE_DIR}/ports/libjpeg
  LIBS -ljpeg)
set(_receiver_out ${fuzz_video_receiver_binary})
add_custom_target(fuzz_targets ALL DEPENDS ${_out} ${_scanner_out} ${_receiver_out})

if(SWIFTLET_BUILD_TESTS)
  # 10 s of coverage-guided fuzzing from a fixed seed; any crash, leak or UB fails the test.
  add_test(NAME fuzz.link_decoders
           COMMAND ${_out} -seed=1 -max_total_time=10 -max_len=1300 -print_final_stats=1)
  # The video targets start from real frames (make_video_corpus), copied so runs stay fresh.
  add_executable(make_video_corpus make_video_corpus.cpp)
  target_link_libraries(make_video_corpus PRIVATE swiftlet_sim swiftlet_ports_libjpeg)
  set(_corpus ${CMAKE_BINARY_DIR}/fuzz-corpus)
  add_test(NAME fuzz.video_corpus
           COMMAND sh -c "rm -rf ${_corpus} && mkdir -p ${_corpus}/jpeg ${_corpus}/video && $<TARGET_FILE:make_video_corpus> ${_corpus}/jpeg ${_corpus}/video")
  set_tests_properties(fuzz.video_corpus PROPERTIES FIXTURES_SETUP video_corpus)
  add_test(NAME fuzz.jpeg_scanner
           COMMAND ${_scanner_out} -seed=1 -max_total_time=10 -max_len=4096 -print_final_stats=1 ${_corpus}/jpeg)
  add_test(NAME fuzz.video_receiver
           COMMAND ${_receiver_out} -seed=1 -max_total_time=15 -max_len=8192 -rss_limit_mb=1024
                   -print_final_stats=1 ${_corpus}/video)
  set_tests_properties(fuzz.jpeg_scanner fuzz.video_receiver PROPERTIES FIXTURES_REQUIRED video_corpus)
endif()
