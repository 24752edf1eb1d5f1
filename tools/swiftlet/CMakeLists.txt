find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(swiftlet
  ahrs_eval_command.cpp
  estimator_experiment_command.cpp
  experiment_command.cpp
  gcs_command.cpp
  pair_command.cpp
  imu_sync_bench.cpp
  link_bench.cpp
  link_commands.cpp
  main.cpp
  params_command.cpp
  sim_commands.cpp
  video_bench_command.cpp
  video_commands.cpp
  video_sequence_command.cpp
)
target_link_libraries(swiftlet PRIVATE swiftlet_core swiftlet_ahrs_eval swiftlet_sim swiftlet_sim_realtime swiftlet_ground swiftlet_ros swiftlet_mavlink swiftlet_ports_mbedtls swiftlet_video_bench CLI11::CLI11 nlohmann_json::nlohmann_json)
# CLI11 and nlohmann-json, parsed once rather than in each of the 12 files: measured 3.8 -> 2.6 s
# of front-end time per file (13.4 -> 11.9 s in all; the rest is code generation).
target_precompile_headers(swiftlet PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <iostream> <string>
                                           <vector> <functional> <memory>)
target_compile_definitions(swiftlet PRIVATE SWIFTLET_VERSION="${PROJECT_VERSION}"
                                            SWIFTLET_WEB_DIR="${SWIFTLET_WEB_ROOT}")
add_dependencies(swiftlet web_root)
swiftlet_host_warnings(swiftlet)

if(SWIFTLET_BUILD_TESTS)
  add_test(NAME cli.version COMMAND swiftlet --version)
  set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "swiftlet ${PROJECT_VERSION}")
  add_test(NAME cli.params_json COMMAND swiftlet params --json)
  set_tests_properties(cli.params_json PROPERTIES PASS_REGULAR_EXPRESSION "\"name\": \"ctl.law\"")
  add_test(NAME cli.params_get_unknown COMMAND swiftlet params --get no.such.param)
  set_tests_properties(cli.params_get_unknown PROPERTIES WILL_FAIL ON)
  set(_trial ${CMAKE_SOURCE_DIR}/tools/ahrs_eval/tests/data/still_level.csv)
  add_test(NAME cli.ahrs_eval_json COMMAND swiftlet ahrs-eval ${_trial} --json)
  set_tests_properties(cli.ahrs_eval_json PROPERTIES PASS_REGULAR_EXPRESSION
    "\"heading_rmse_deg\":[0-9.e+-]+,\"inclination_rmse_deg\":[0-9.e+-]+,.*\"samples_scored\":31,.*\"total_rmse_deg\":[0-9.e+-]+")
  # With no options it scores what flies by default: est.kind, est.bias_gain, est.tau_*, est.mag.
  add_test(NAME cli.ahrs_eval_defaults_are_the_flight_defaults COMMAND swiftlet ahrs-eval ${_trial} --json)
  set_tests_properties(cli.ahrs_eval_defaults_are_the_flight_defaults PROPERTIES PASS_REGULAR_EXPRESSION
    "\"bias_gain\":0.005,.*\"filter\":\"inertial\",.*\"mag\":false,.*\"tau_acc\":3.0,\"tau_mag\":9.0")
  add_test(NAME cli.experiment_estimator_json
           COMMAND swiftlet experiment estimator --manoeuvre forward --seconds 6 --json)
  set_tests_properties(cli.experiment_estimator_json PROPERTIES PASS_REGULAR_EXPRESSION
    "\"rotor_drag\":true,.*\"estimator\":\"inertial\",\"manoeuvre\":\"forward\".*\"estimator\":\"madgwick\"")
  add_test(NAME cli.ahrs_eval_madgwick_6axis COMMAND swiftlet ahrs-eval ${_trial} --filter madgwick --no-mag)
  set_tests_properties(cli.ahrs_eval_madgwick_6axis PROPERTIES PASS_REGULAR_EXPRESSION "madgwick 6-axis")
  add_test(NAME cli.ahrs_eval_missing_file COMMAND swiftlet ahrs-eval /nonexistent.csv)
  set_tests_properties(cli.ahrs_eval_missing_file PROPERTIES WILL_FAIL ON)
  add_test(NAME cli.ahrs_eval_bad_csv COMMAND swiftlet ahrs-eval ${CMAKE_SOURCE_DIR}/README.md)
  set_tests_properties(cli.ahrs_eval_bad_csv PROPERTIES WILL_FAIL ON)
  add_test(NAME cli.ahrs_eval_bad_filter COMMAND swiftlet ahrs-eval ${_trial} --filter kalman)
  set_tests_properties(cli.ahrs_eval_bad_filter PROPERTIES WILL_FAIL ON)
  add_test(NAME cli.bench_sitl_json COMMAND swiftlet bench sitl --seconds 2 --repeat 1 --json)
  set_tests_properties(cli.bench_sitl_json PROPERTIES PASS_REGULAR_EXPRESSION "\"realtime_factor\":[0-9.]+")
  add_test(NAME cli.sim_replay_bad_vehicle COMMAND swiftlet sim replay --vehicle nope --motors x.csv)
  set_tests_properties(cli.sim_replay_bad_vehicle PROPERTIES WILL_FAIL ON)
  add_test(NAME cli.experiment_step_report
           COMMAND sh -c "rm -rf exp_out && $<TARGET_FILE:swiftlet> experiment step --seeds 1 --tune-budget 3 --out exp_out --json >/dev/null && test -s exp_out/report.md && test -s exp_out/summary.json && test -s exp_out/step_default_hybrid.csv && grep -q 'Mount: rig' exp_out/report.md && grep -Eq 'mount.{1,4}rig' exp_out/summary.json")
  add_test(NAME link.loopback_end_to_end
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/link_loopback.sh $<TARGET_FILE:swiftlet>)
  set_tests_properties(link.loopback_end_to_end PROPERTIES TIMEOUT 60 RUN_SERIAL ON)
  add_test(NAME video.loopback_end_to_end
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/video_loopback.sh $<TARGET_FILE:swiftlet>)
  set_tests_properties(video.loopback_end_to_end PROPERTIES TIMEOUT 60 RUN_SERIAL ON)
  add_test(NAME gcs.loopback_end_to_end
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/gcs_loopback.sh $<TARGET_FILE:swiftlet>)
  set_tests_properties(gcs.loopback_end_to_end PROPERTIES TIMEOUT 60 RUN_SERIAL ON)
  # Under a sanitizer the simulated camera renders and JPEG-encodes every frame in instrumented
  # code and manages ~10 FPS here (42 frames in 4 s under ASan, measured), so these two tests
  # check that frames flow and arrive complete at 5 FPS, not the 25 FPS rate.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
    set_tests_properties(video.loopback_end_to_end gcs.loopback_end_to_end PROPERTIES
                         ENVIRONMENT "SWIFTLET_MIN_FPS=5")
  endif()
  # The page in Debian's chromium (playwright-core from npm); the screenshot is kept as an artifact.
  add_test(NAME web.page_e2e
           COMMAND sh ${CMAKE_SOURCE_DIR}/web/tests/page_e2e.sh $<TARGET_FILE:swiftlet>
                   ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/web-artifacts)
  set_tests_properties(web.page_e2e PROPERTIES TIMEOUT 300 RUN_SERIAL ON)
  add_test(NAME web.battery_e2e
           COMMAND sh ${CMAKE_SOURCE_DIR}/web/tests/battery_e2e.sh $<TARGET_FILE:swiftlet>
                   ${CMAKE_SOURCE_DIR}/web ${CMAKE_BINARY_DIR}/web-artifacts)
  set_tests_properties(web.battery_e2e PROPERTIES TIMEOUT 120 RUN_SERIAL ON)
  add_test(NAME web.units COMMAND node ${CMAKE_SOURCE_DIR}/web/tests/units.test.mjs)
  add_test(NAME demo.script COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/demo_script.sh $<TARGET_FILE:swiftlet>
                                         ${CMAKE_SOURCE_DIR}/scripts/demo.sh)
  set_tests_properties(demo.script PROPERTIES TIMEOUT 90 RUN_SERIAL ON)
  add_test(NAME cli.messages COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_messages.sh $<TARGET_FILE:swiftlet>)
  set_tests_properties(cli.messages PROPERTIES TIMEOUT 60)
  add_test(NAME gcs.token_beyond_localhost
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/gcs_token.sh $<TARGET_FILE:swiftlet>)
  set_tests_properties(gcs.token_beyond_localhost PROPERTIES TIMEOUT 60)
  add_test(NAME cli.bench_video_json
           COMMAND swiftlet bench video --frames 8 --seeds 1 --loss 0,10 --json --work bench_video_work)
  set_tests_properties(cli.bench_video_json PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION
    "\"capture_to_display_ms\":{\"max\":[0-9.]+,\"p50\":[0-9.]+,\"p95\":[0-9.]+}.*\"receiver\":\"swiftlet adaptive\"")
  # A folder without frames (docs/ has PNG figures now, which would load as originals).
  # A photograph flown over (any PNG will do: one of the docs' figures), then benchmarked.
  add_test(NAME cli.video_sequence_then_bench
           COMMAND sh -c "rm -rf video_sequence_work && $<TARGET_FILE:swiftlet> video sequence --photo ${CMAKE_SOURCE_DIR}/docs/experiments/estimator_flight/bank.png --out video_sequence_work --frames 4 --size 128x96 --flight agile && $<TARGET_FILE:swiftlet> bench video --input video_sequence_work --no-gstreamer --loss 10 --seeds 1 --quality 30")
  set_tests_properties(cli.video_sequence_then_bench PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION
                       "4 frames \\(JPEG mean [0-9.]+ KB.*\\| 10% \\| swiftlet adaptive \\| 4/4")
  add_test(NAME cli.video_sequence_bad_flight COMMAND swiftlet video sequence --photo ${CMAKE_SOURCE_DIR}/docs/experiments/estimator_flight/bank.png --out video_sequence_bad --flight loop)
  set_tests_properties(cli.video_sequence_bad_flight PROPERTIES WILL_FAIL OFF PASS_REGULAR_EXPRESSION "--flight must be cruise or agile")
  add_test(NAME cli.bench_video_bad_input COMMAND swiftlet bench video --input ${CMAKE_SOURCE_DIR}/tools/video_bench --no-gstreamer)
  set_tests_properties(cli.bench_video_bad_input PROPERTIES PASS_REGULAR_EXPRESSION "no .png or .jpg files")
  # docs/parameters.md is generated from the table; fail when it is stale.
  add_test(NAME docs.parameters_current
           COMMAND sh -c "$<TARGET_FILE:swiftlet> params --markdown | diff -u ${CMAKE_SOURCE_DIR}/docs/parameters.md -")
endif()
if(SWIFTLET_BUILD_TESTS)
  # `swiftlet pair` writes the firmware's console line: into a file here, as into a serial port.
  add_test(NAME cli.pair_writes_the_key_line
           COMMAND sh -c "d=$(mktemp -d) && (umask 077; printf '%064d' 7 > $d/key) && : > $d/tty && $<TARGET_FILE:swiftlet> pair --key $d/key --port $d/tty 2>/dev/null && grep -qx 'key 0000000000000000000000000000000000000000000000000000000000000007' $d/tty; r=$?; rm -rf $d; exit $r")
endif()

# `make firmware` without ESP-IDF: a clear message and exit 0, whichever part is missing.
# Labels (cmake/SwiftletTesting.cmake): the scripts that run programs against each other are
# e2e, the browser's unit tests web, everything else here cli.
if(SWIFTLET_BUILD_TESTS)
  get_property(_tests DIRECTORY PROPERTY TESTS)
  foreach(_t ${_tests})
    if(_t MATCHES "loopback|web.page_e2e|web.battery_e2e|demo.script|gcs.token")
      set_tests_properties(${_t} PROPERTIES LABELS e2e)
    elseif(_t STREQUAL "web.units")
      set_tests_properties(${_t} PROPERTIES LABELS web)
    else()
      set_tests_properties(${_t} PROPERTIES LABELS cli)
    endif()
  endforeach()
endif()

add_test(NAME firmware.build_without_idf
         COMMAND sh -c "out=$(env -u IDF_PATH sh ${CMAKE_SOURCE_DIR}/scripts/build-firmware.sh) && echo \"$out\" | grep -q 'no ESP-IDF environment (IDF_PATH is not set)' && out=$(IDF_PATH=/nonexistent PATH=/usr/bin:/bin sh ${CMAKE_SOURCE_DIR}/scripts/build-firmware.sh) && echo \"$out\" | grep -q 'idf.py is not on PATH'")
set_tests_properties(firmware.build_without_idf PROPERTIES LABELS cli)
