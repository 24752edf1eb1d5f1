# libFuzzer harnesses, built with clang (the host build may use GCC) with ASan and UBSan, any
# finding fatal. Each harness lives beside the code it tests (core/fuzz, ground/fuzz, ...) and
# registers here; CTest runs each for SWIFTLET_FUZZ_SECONDS from its seed corpus (the short CI
# run), and `make fuzz SECONDS=n` runs them all for longer (scripts/fuzz.sh).
find_program(SWIFTLET_CLANGXX clang++)
if(NOT SWIFTLET_CLANGXX)
  message(WARNING "clang++ not found: fuzzing skipped (scripts/install-deps.sh installs it)")
endif()
set(SWIFTLET_FUZZ_SECONDS 10 CACHE STRING "seconds each fuzz harness runs in the test suite")
set_property(GLOBAL PROPERTY SWIFTLET_FUZZ_LIST "")

# swiftlet_fuzz_target(NAME SOURCES ... [INCLUDES dir...] [LIBS flag...] [DEFINES def...]
#                      [CORPUS dir] [DICT file] [MAX_LEN n] [DEPENDS target...])
# The binary is bin/NAME; it rebuilds when any source or header it includes changes (DEPFILE).
function(swiftlet_fuzz_target name)
  if(NOT SWIFTLET_CLANGXX OR NOT SWIFTLET_FUZZ)
    return()
  endif()
  cmake_parse_arguments(F "" "CORPUS;DICT;MAX_LEN" "SOURCES;INCLUDES;LIBS;DEFINES;DEPENDS" ${ARGN})
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  set(out ${CMAKE_BINARY_DIR}/bin/${name})
  set(flags -I${CMAKE_SOURCE_DIR}/core/include)
  foreach(dir ${F_INCLUDES})
    list(APPEND flags -I${dir})
  endforeach()
  foreach(def ${F_DEFINES})
    list(APPEND flags -D${def})
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND ${SWIFTLET_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=all -MD -MF ${out}.d ${flags} ${F_SOURCES} ${F_LIBS} -o ${out}
    DEPENDS ${F_SOURCES}
    DEPFILE ${out}.d
    COMMENT "libFuzzer target ${name}"
    VERBATIM)
  add_custom_target(${name}_build ALL DEPENDS ${out})
  if(F_DEPENDS)
    add_dependencies(${name}_build ${F_DEPENDS})
  endif()
  set_property(GLOBAL APPEND PROPERTY SWIFTLET_FUZZ_LIST "${name}|${out}|${F_CORPUS}|${F_DICT}|${F_MAX_LEN}")
  if(SWIFTLET_BUILD_TESTS)
    string(REGEX REPLACE "^fuzz_" "" short ${name})
    add_test(NAME fuzz.${short}
             COMMAND sh ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh ${SWIFTLET_FUZZ_SECONDS} ${CMAKE_BINARY_DIR}/fuzz-work
                     "${name}|${out}|${F_CORPUS}|${F_DICT}|${F_MAX_LEN}")
    set_tests_properties(fuzz.${short} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endif()
endfunction()

# After every harness has registered: the list `make fuzz` runs.
function(swiftlet_fuzz_finish)
  get_property(list GLOBAL PROPERTY SWIFTLET_FUZZ_LIST)
  string(REPLACE ";" "\n" text "${list}")
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "${text}\n")
endfunction()
