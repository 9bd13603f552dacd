cmake_minimum_required(VERSION 3.18)
project(hexapod_consumer LANGUAGES CXX)
find_package(hexapod 0.1 REQUIRED)  # also checks hexapodConfigVersion.cmake
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hexapod::hexapod)
if(TARGET hexapod::nlopt)  # its NLopt dependency must resolve, whichever NLopt target the system has
  add_executable(consumer_nlopt main.cpp)
  target_link_libraries(consumer_nlopt PRIVATE hexapod::nlopt)
endif()
