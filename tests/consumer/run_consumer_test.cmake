# Installs the already-built tree into a scratch prefix, then configures, builds and runs the consumer.
file(REMOVE_RECURSE "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/consumer" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
if(EXISTS "${WORK_DIR}/build/consumer_nlopt")
  run("${WORK_DIR}/build/consumer_nlopt")
endif()

# Installed package files besides the headers and the library.
file(GLOB_RECURSE pc_files "${WORK_DIR}/prefix/*/hexapod.pc")
file(GLOB_RECURSE version_files "${WORK_DIR}/prefix/*/hexapodConfigVersion.cmake")
if(NOT pc_files OR NOT version_files OR NOT EXISTS "${WORK_DIR}/prefix/include/hexapod/version.hpp")
  message(FATAL_ERROR "install is missing hexapod.pc, hexapodConfigVersion.cmake or hexapod/version.hpp")
endif()
# The same consumer built with pkg-config only (no CMake package), when pkg-config is there.
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG AND CXX)  # CXX: the compiler of the tree, passed by tests/CMakeLists.txt
  list(GET pc_files 0 pc_file)
  get_filename_component(pc_dir "${pc_file}" DIRECTORY)
  set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
  execute_process(COMMAND ${PKG_CONFIG} --cflags --libs hexapod RESULT_VARIABLE rc OUTPUT_VARIABLE flags
                  ERROR_VARIABLE err OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --cflags --libs hexapod failed: ${err}")
  endif()
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run(${CXX} -std=c++17 -O1 "${SOURCE_DIR}/tests/consumer/main.cpp" -o "${WORK_DIR}/consumer_pkgconfig" ${flags})
  run("${WORK_DIR}/consumer_pkgconfig")
endif()

# The examples, built the way a user builds them: standalone, against the installed package.
file(GLOB examples "${SOURCE_DIR}/examples/*.cpp")
if(examples)
  run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/examples" -G "${GENERATOR}"
      -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
  run(${CMAKE_COMMAND} --build "${WORK_DIR}/examples")
  run(${CMAKE_CTEST_COMMAND} --test-dir "${WORK_DIR}/examples" --output-on-failure)
endif()
