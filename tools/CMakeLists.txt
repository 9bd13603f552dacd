# Developer tools (not installed). make_start_system regenerates cpp/src/all_solutions/start_system.cpp:
#   ninja -C build make_start_system && build/tools/make_start_system cpp/src/all_solutions/start_system.cpp
add_executable(make_start_system make_start_system.cpp)
target_link_libraries(make_start_system PRIVATE hexapod)

# find_division_geometry: the one-off search that found division_point_hexapod() (docs/tracking/README.md).
add_executable(find_division_geometry find_division_geometry.cpp)
target_link_libraries(find_division_geometry PRIVATE hexapod)
