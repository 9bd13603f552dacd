# libFuzzer targets: one executable per fuzz/fuzz_<name>.cpp (see docs/reliability.md).
file(GLOB HEXAPOD_FUZZ_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
foreach(source ${HEXAPOD_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE hexapod)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
