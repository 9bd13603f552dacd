# Finds the third-party packages and stops with the Debian package to install when one is missing.

find_package(Eigen3 3.4 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  message(FATAL_ERROR
    "Eigen 3.4 not found. Install it with:  apt-get install libeigen3-dev")
endif()

if(HEXAPOD_BUILD_NLOPT)
  # Debian ships two configs (nlopt, nlopt_cxx); CMake versions pick differently.
  find_package(NLopt QUIET)
  if(TARGET NLopt::nlopt_cxx)
    set(HEXAPOD_NLOPT_TARGET NLopt::nlopt_cxx)
  elseif(TARGET NLopt::nlopt)
    set(HEXAPOD_NLOPT_TARGET NLopt::nlopt)
  else()
    message(FATAL_ERROR
      "NLopt not found. Install it with:  apt-get install libnlopt-cxx-dev  "
      "(or configure with -DHEXAPOD_BUILD_NLOPT=OFF)")
  endif()
endif()

if(HEXAPOD_BUILD_TESTS)
  find_package(doctest QUIET)
  if(NOT TARGET doctest::doctest)
    message(FATAL_ERROR
      "doctest not found. Install it with:  apt-get install doctest-dev  "
      "(or configure with -DHEXAPOD_BUILD_TESTS=OFF)")
  endif()
endif()

if(HEXAPOD_BUILD_PYTHON)
  find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.12 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    # pybind11 from PyPI knows where its CMake config is.
    execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                    OUTPUT_VARIABLE _pybind11_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_pybind11_dir)
      find_package(pybind11 2.12 CONFIG QUIET PATHS "${_pybind11_dir}" NO_DEFAULT_PATH)
    endif()
  endif()
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR
      "pybind11 >= 2.12 not found. Install it from PyPI:  pip install 'pybind11>=2.12'  "
      "(Debian's pybind11 2.10 crashes with numpy 2)")
  endif()
endif()
