# Warnings for every Swiftlet target; errors when SWIFTLET_WERROR is on (CI).
function(swiftlet_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wimplicit-fallthrough)
  if(SWIFTLET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Host-only code (simulator, tools) may mix float and double freely: the single-precision rule
# (-Wdouble-promotion) is for the flight core, which runs on the S3's float-only FPU.
function(swiftlet_host_warnings target)
  swiftlet_warnings(${target})
  target_compile_options(${target} PRIVATE -Wno-double-promotion)
endfunction()
