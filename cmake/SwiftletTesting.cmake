# Test labels, so a change can be checked in seconds (`make check`, DEVELOPERS.md) and the whole
# suite still runs in `make test`. Every test carries one label:
#   unit tests, by part:  core  ports  sim  ground  mavlink  ros  tools  firmware  web
#   the rest:             realtime (threads against the clock)  e2e (programs over loopback,
#                         the browser)  cli (the swiftlet command's own checks)  cross  fuzz  tsan
# One label each because gtest_discover_tests cannot pass a list-valued property.
# `unit_tests` builds every unit-test program, `unit_tests_<part>` one part's.
include(GoogleTest)

set(SWIFTLET_UNIT_PARTS core ports sim ground mavlink ros tools firmware web)
add_custom_target(unit_tests)
foreach(_part ${SWIFTLET_UNIT_PARTS})
  add_custom_target(unit_tests_${_part})
endforeach()

# Adds programs (or any targets) a part's unit tests need to `unit_tests` and its part's target.
function(swiftlet_unit_test_dependencies part)
  add_dependencies(unit_tests ${ARGN})
  add_dependencies(unit_tests_${part} ${ARGN})
endfunction()

# A GoogleTest program's tests, labelled with their part; extra arguments go to
# gtest_discover_tests' PROPERTIES.
function(swiftlet_unit_tests target part)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${part} ${ARGN})
  swiftlet_unit_test_dependencies(${part} ${target})
endfunction()
