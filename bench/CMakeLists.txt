# C++ benchmarks: one executable per bench/bench_*.cpp (chrono, min/median/p99; see bench/README.md).
file(GLOB HEXAPOD_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source ${HEXAPOD_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hexapod hexapod_private_headers)
  if(TARGET hexapod_nlopt)
    target_link_libraries(${name} PRIVATE hexapod_nlopt)
    target_compile_definitions(${name} PRIVATE HEXAPOD_WITH_NLOPT=1)
  endif()
endforeach()

# Performance records (bench/README.md): `ctest -L perf` runs benchmarks at a short size and writes
# JSON under build/.../perf/; scripts/test.sh excludes the label (ctest -LE perf).
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/perf")
add_test(NAME perf_singular_values
         COMMAND bench_singular_values 500 30 --json "${CMAKE_BINARY_DIR}/perf/bench_singular_values.json"
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(perf_singular_values PROPERTIES LABELS perf RUN_SERIAL TRUE)
# FK in lanes (bench_fk_lanes): lanes vs the scalar loop, every kernel, at a short size.
add_test(NAME perf_fk_lanes
         COMMAND bench_fk_lanes 5 --json "${CMAKE_BINARY_DIR}/perf/bench_fk_lanes.json" "${PROJECT_SOURCE_DIR}")
set_tests_properties(perf_fk_lanes PROPERTIES LABELS perf RUN_SERIAL TRUE)

# The default FK against the bare Newton loop and without sigma_min (issue #15 items 2 and 6).
add_test(NAME perf_fk COMMAND bench_fk 2 --json "${CMAKE_BINARY_DIR}/perf/bench_fk.json" "${PROJECT_SOURCE_DIR}")
set_tests_properties(perf_fk PROPERTIES LABELS perf RUN_SERIAL TRUE)
# The tracker's cycle: median against plain Newton, and the tail of its own work (issue #15 item 6).
add_test(NAME perf_tracking
         COMMAND bench_tracking 20000 --json "${CMAKE_BINARY_DIR}/perf/bench_tracking.json" "${PROJECT_SOURCE_DIR}")
set_tests_properties(perf_tracking PROPERTIES LABELS perf RUN_SERIAL TRUE)
# Dietmaier's 40 modes against multi-start Newton (issue #15 item 6), no random instances.
add_test(NAME perf_all_solutions
         COMMAND bench_all_solutions 0 20 --json "${CMAKE_BINARY_DIR}/perf/bench_all_solutions.json"
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(perf_all_solutions PROPERTIES LABELS perf RUN_SERIAL TRUE)

# The working-area evaluation's paper configuration at a coarse step (bench/README.md, issue #15 item 3).
add_test(NAME perf_workspace
         COMMAND bench_workspace 3 --paper --step 2 --json "${CMAKE_BINARY_DIR}/perf/bench_workspace.json"
                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(perf_workspace PROPERTIES LABELS perf RUN_SERIAL TRUE)
