include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# src/ mirrors include/hexapod/: every .cpp under src/ belongs to the core library except src/nlopt/
# (hexapod::nlopt). Private headers sit next to their sources and are included by their path below
# src/ ("fk/solvers.hpp"); tests and benchmarks reach them through hexapod_private_headers.
file(GLOB HEXAPOD_CORE_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/src/fk/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/src/tracking/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/src/all_solutions/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/src/calibration/*.cpp")
add_library(hexapod ${HEXAPOD_CORE_SOURCES})
target_include_directories(hexapod PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
# Not installed, not exported: the private headers for the project's own tests and benchmarks.
add_library(hexapod_private_headers INTERFACE)
target_include_directories(hexapod_private_headers INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/src")
# The homotopy tracker of all_solutions works on complex numbers of order one: textbook complex
# multiplication and division (no C99 Annex G NaN/overflow recovery via __muldc3) is safe there and
# several times faster.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fcx-limited-range HEXAPOD_HAS_CX_LIMITED_RANGE)
if(HEXAPOD_HAS_CX_LIMITED_RANGE)
  file(GLOB HEXAPOD_ALL_SOLUTIONS_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/all_solutions/*.cpp")
  set_source_files_properties(${HEXAPOD_ALL_SOLUTIONS_SOURCES} PROPERTIES COMPILE_OPTIONS -fcx-limited-range)
endif()
# SIMD lane kernels: the all-solutions path tracker's (src/all_solutions/lanes_*.cpp) and the FK
# batches' (src/fk/newton_lanes_*.cpp), each compiled once more for AVX2 and for AVX-512 (the files
# <stem>_avx2.cpp, <stem>_avx512.cpp); lane_isa.cpp picks at run time what the CPU runs. Those files
# share no inline code with the rest (no Eigen, no standard headers), so the rule "-march=native on
# every target or on none" is kept. HEXAPOD_NATIVE compiles the baseline files for the native CPU
# instead. The sanitizer and fuzz builds leave the kernels uninstrumented: clang's coverage and
# sanitizer instrumentation of their large straight-line functions took 200-450 s per file (1.7 s
# without), g++'s ASan ~25 s per file (a tenth of that build's CPU in CI). They only index fixed-size
# arrays with compile-time constants (no pointer arithmetic, no allocation); the code around them,
# which builds their inputs and reads their outputs, is instrumented in both builds.
set(HEXAPOD_LANES_X86 OFF)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64" AND NOT HEXAPOD_NATIVE)
  set(HEXAPOD_LANES_X86 ON)
  target_compile_definitions(hexapod PRIVATE HEXAPOD_LANES_X86=1)
endif()
function(hexapod_lane_kernels stem)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${stem}_*.cpp")
  if(HEXAPOD_LANES_X86)
    set_property(SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/src/${stem}_avx2.cpp" APPEND PROPERTY
                 COMPILE_OPTIONS -mavx2 -mfma)
    set_property(SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/src/${stem}_avx512.cpp" APPEND PROPERTY
                 COMPILE_OPTIONS -mavx512f -mavx512dq -mavx2 -mfma)
  endif()
  if(HEXAPOD_BUILD_FUZZ OR HEXAPOD_SANITIZE)
    set_property(SOURCE ${sources} APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=all)
  endif()
endfunction()
hexapod_lane_kernels(all_solutions/lanes)
hexapod_lane_kernels(fk/newton_lanes)
# The FK kernels also without floating-point contraction, so that every lane rounds as the scalar
# solve does (solve_batch reproduces solve bit for bit). The lanes are used only where the scalar
# path is compiled without contraction as well: x86-64 without HEXAPOD_NATIVE (HEXAPOD_FK_LANES);
# elsewhere the scalar loop.
file(GLOB HEXAPOD_FK_LANE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/fk/newton_lanes_*.cpp")
set_property(SOURCE ${HEXAPOD_FK_LANE_SOURCES} APPEND PROPERTY COMPILE_OPTIONS -ffp-contract=off)
if(HEXAPOD_LANES_X86)
  target_compile_definitions(hexapod PRIVATE HEXAPOD_FK_LANES=1)
endif()
add_library(hexapod::hexapod ALIAS hexapod)
target_include_directories(hexapod PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hexapod PUBLIC Eigen3::Eigen)
find_package(Threads REQUIRED)
target_link_libraries(hexapod PUBLIC Threads::Threads)
target_compile_features(hexapod PUBLIC cxx_std_17)
hexapod_set_warnings(hexapod)

install(TARGETS hexapod EXPORT hexapodTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/hexapod DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# hexapod/version.hpp: HEXAPOD_VERSION* macros generated from project(hexapod VERSION ...).
set(HEXAPOD_GENERATED_INCLUDE_DIR "${CMAKE_CURRENT_BINARY_DIR}/generated/include")
configure_file("${PROJECT_SOURCE_DIR}/cmake/version.hpp.in" "${HEXAPOD_GENERATED_INCLUDE_DIR}/hexapod/version.hpp" @ONLY)
target_include_directories(hexapod PUBLIC $<BUILD_INTERFACE:${HEXAPOD_GENERATED_INCLUDE_DIR}>)
install(FILES "${HEXAPOD_GENERATED_INCLUDE_DIR}/hexapod/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexapod)
# pkg-config for builds without CMake: pkg-config --cflags --libs hexapod. Relocatable: the prefix
# is found from the .pc file's own folder (the consumer test installs into a scratch prefix).
file(RELATIVE_PATH HEXAPOD_PC_RELATIVE_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" HEXAPOD_PC_RELATIVE_PREFIX "${HEXAPOD_PC_RELATIVE_PREFIX}")
configure_file("${PROJECT_SOURCE_DIR}/cmake/hexapod.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/hexapod.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hexapod.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
install(EXPORT hexapodTargets NAMESPACE hexapod:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)

if(HEXAPOD_BUILD_NLOPT AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/nlopt")
  file(GLOB HEXAPOD_NLOPT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/nlopt/*.cpp")
  add_library(hexapod_nlopt ${HEXAPOD_NLOPT_SOURCES})
  add_library(hexapod::nlopt ALIAS hexapod_nlopt)
  set_target_properties(hexapod_nlopt PROPERTIES EXPORT_NAME nlopt)
  target_link_libraries(hexapod_nlopt PUBLIC hexapod ${HEXAPOD_NLOPT_TARGET})
  target_include_directories(hexapod_nlopt PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
  hexapod_set_warnings(hexapod_nlopt)
  install(TARGETS hexapod_nlopt EXPORT hexapodNloptTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT hexapodNloptTargets NAMESPACE hexapod:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
  if(HEXAPOD_NLOPT_TARGET STREQUAL "NLopt::nlopt_cxx")
    set(HEXAPOD_NLOPT_PKG nlopt_cxx)
  else()
    set(HEXAPOD_NLOPT_PKG nlopt)
  endif()
  configure_file("${PROJECT_SOURCE_DIR}/cmake/hexapod-nlopt.pc.in" "${CMAKE_CURRENT_BINARY_DIR}/hexapod-nlopt.pc" @ONLY)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hexapod-nlopt.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

configure_package_config_file(
  "${PROJECT_SOURCE_DIR}/cmake/hexapodConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/hexapodConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/hexapodConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hexapodConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/hexapodConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexapod)

if(HEXAPOD_BUILD_PYTHON)
  file(GLOB HEXAPOD_BINDING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp")
  pybind11_add_module(_core ${HEXAPOD_BINDING_SOURCES})
  # pybind11's headers cost 5-12 s per translation unit (more in sanitizer builds): compile the
  # bindings as two unity batches (one per core) instead of a dozen files.
  set_target_properties(_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
  target_link_libraries(_core PRIVATE hexapod)
  target_link_libraries(_core PRIVATE hexapod_private_headers)  # default_bounds(step=): detail::snap_bounds
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    # The core library is linked in statically with default visibility: bind its calls inside the
    # module directly instead of through the PLT (measurable in the per-pose batch loops).
    target_link_options(_core PRIVATE "LINKER:-Bsymbolic")
  endif()
  if(TARGET hexapod_nlopt)
    target_link_libraries(_core PRIVATE hexapod_nlopt)
    target_compile_definitions(_core PRIVATE HEXAPOD_WITH_NLOPT=1)
  endif()
  if(SKBUILD)
    install(TARGETS _core LIBRARY DESTINATION hexapod)
  else()
    # Development build: drop the module next to the Python sources (git-ignored), so that
    # PYTHONPATH=python imports the package straight from the tree.
    # HEXAPOD_PYTHON_OUTPUT_DIR moves it elsewhere (the sanitizer build stages its own package).
    set(HEXAPOD_PYTHON_OUTPUT_DIR "${PROJECT_SOURCE_DIR}/python/hexapod" CACHE PATH "Where the dev build puts _core")
    set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${HEXAPOD_PYTHON_OUTPUT_DIR}")
    # -DHEXAPOD_STUBS=ON: regenerate python/hexapod/_core.pyi (pybind11-stubgen) after each _core build.
    # Off by default: the committed stub is checked against the module by tests/python/test_stubs.py.
    option(HEXAPOD_STUBS "Regenerate hexapod/_core.pyi after building _core (needs pybind11-stubgen)" OFF)
    if(HEXAPOD_STUBS)
      get_filename_component(_hexapod_module_dir "${HEXAPOD_PYTHON_OUTPUT_DIR}" DIRECTORY)
      add_custom_command(TARGET _core POST_BUILD
        COMMAND "${Python_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/scripts/stubs.py" --module-dir "${_hexapod_module_dir}"
        COMMENT "Generating hexapod/_core.pyi" VERBATIM)
    endif()
  endif()
endif()
