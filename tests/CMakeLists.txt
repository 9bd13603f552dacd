# C++ tests: one doctest executable per tests/cpp/test_<area>.cpp, plus one real-time binary that
# counts allocations (tests/cpp/realtime/*.cpp), plus a consumer build against the installed package.

add_library(hexapod_doctest_main OBJECT cpp/doctest_main.cpp)
target_link_libraries(hexapod_doctest_main PUBLIC doctest::doctest)

file(GLOB HEXAPOD_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cpp/test_*.cpp")
foreach(source ${HEXAPOD_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source} $<TARGET_OBJECTS:hexapod_doctest_main>)
  target_link_libraries(${name} PRIVATE hexapod hexapod_private_headers doctest::doctest)
  if(HEXAPOD_SANITIZE)
    target_compile_definitions(${name} PRIVATE HEXAPOD_SANITIZED=1)  # test::sample_count(full, sanitized)
  endif()
  if(TARGET hexapod_nlopt)
    target_link_libraries(${name} PRIVATE hexapod_nlopt)
    target_compile_definitions(${name} PRIVATE HEXAPOD_WITH_NLOPT=1)
  endif()
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# The allocation counter replaces malloc/operator new; AddressSanitizer needs its own, so the
# real-time binary is left out of sanitizer builds (the other tests run there).
if(NOT HEXAPOD_SANITIZE)
  file(GLOB HEXAPOD_REALTIME_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cpp/realtime/*.cpp")
  add_executable(test_realtime ${HEXAPOD_REALTIME_SOURCES} $<TARGET_OBJECTS:hexapod_doctest_main>)
  target_link_libraries(test_realtime PRIVATE hexapod hexapod_private_headers doctest::doctest)
  add_test(NAME test_realtime COMMAND test_realtime)
endif()

# A tiny controller project that does find_package(hexapod) against a fresh install of this tree.
# Not in sanitizer builds: the installed library then needs the sanitizer runtimes, which the
# consumer (built without -fsanitize) does not link.
if(NOT HEXAPOD_SANITIZE)
  add_test(NAME test_consumer_package
    COMMAND ${CMAKE_COMMAND}
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DGENERATOR=${CMAKE_GENERATOR}
      -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DCXX=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
endif()
