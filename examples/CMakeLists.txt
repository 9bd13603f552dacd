# Examples: examples/NN_name.cpp next to NN_name.py; each C++ example is built and run as a test.
# Works in-tree (add_subdirectory) and standalone against an installed package, which is how
# tests/consumer/run_consumer_test.cmake builds them: cmake -S examples -DCMAKE_PREFIX_PATH=<prefix>.
if(NOT TARGET hexapod::hexapod)
  cmake_minimum_required(VERSION 3.18)
  project(hexapod_examples LANGUAGES CXX)
  find_package(hexapod REQUIRED)
  enable_testing()
  set(HEXAPOD_BUILD_TESTS ON)
endif()

file(GLOB HEXAPOD_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source ${HEXAPOD_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(example_${name} ${source})
  target_link_libraries(example_${name} PRIVATE hexapod::hexapod)
  if(HEXAPOD_BUILD_TESTS)
    add_test(NAME example_${name} COMMAND example_${name})
  endif()
endforeach()
