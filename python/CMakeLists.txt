# The nanobind extension threepoint._core, built by scikit-build-core (pip install .).
# The C++ headers are the single source of truth; this directory only binds them.
find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)

# nanobind from the build environment (a pip package): ask it where its CMake files are, on every
# configure (an isolated build has a new environment each time; the build directory is reused).
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_DIR COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED)

# Three translation units (module, curve, stream) keep the compile short on two cores.
nanobind_add_module(_core NB_STATIC NOMINSIZE
  src/module.cpp
  src/curve.cpp
  src/stream.cpp)
target_link_libraries(_core PRIVATE threepoint::threepoint)
target_compile_features(_core PRIVATE cxx_std_17)
# `pip install .` builds on the machine that runs it, so by default for that machine's CPU (AVX and
# FMA in the sampler); pass -Ccmake.define.THREEPOINT_PYTHON_NATIVE=OFF to build a portable wheel.
option(THREEPOINT_PYTHON_NATIVE "Build the Python extension for this machine's CPU (-march=native)" ON)
if(NOT MSVC)
  target_compile_options(_core PRIVATE -O3)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native THREEPOINT_PY_MARCH_NATIVE)
  if(THREEPOINT_PYTHON_NATIVE AND THREEPOINT_PY_MARCH_NATIVE)
    target_compile_options(_core PRIVATE -march=native)
  endif()
endif()

install(TARGETS _core LIBRARY DESTINATION threepoint)
