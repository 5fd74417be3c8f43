cmake_minimum_required(VERSION 3.18)
project(sphSlam VERSION 0.1.0 LANGUAGES CXX)

# Build the suite: the shared library libsph, the applications, and the tests.
# Installing (cmake --install) puts the applications into <prefix>/bin and libsph into
# <prefix>/lib; the default prefix is this source tree, so `source etc/bashrc` finds them.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "${PROJECT_SOURCE_DIR}" CACHE PATH "Install prefix" FORCE)
endif()
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

option(SPH_BUILD_TESTS "Build the unit tests" ON)
# The particle state's floating-point type (sph::Real, libsph/core/Types.hpp). double is the
# default and the only one the tests are written for; single builds the library, the
# applications and the benchmark with Real = float (time and the ODE states stay double) to
# measure what single precision gains and costs (etc/doc/performance.md, "Precision").
set(SPH_PRECISION double CACHE STRING "Floating-point type of the particle state: double or single")
set_property(CACHE SPH_PRECISION PROPERTY STRINGS double single)
if(NOT SPH_PRECISION MATCHES "^(double|single)$")
  message(FATAL_ERROR "SPH_PRECISION is '${SPH_PRECISION}': expected double or single")
endif()
if(SPH_PRECISION STREQUAL single AND SPH_BUILD_TESTS)
  message(STATUS "SPH_PRECISION single: the unit tests (written for double) are not built")
  set(SPH_BUILD_TESTS OFF)
endif()
if(SPH_PRECISION STREQUAL single)
  # Real = float, and unsuffixed literals (0.5 * x) float too, so that no particle loop
  # is computed in double and converted back
  add_compile_definitions(SPH_SINGLE_PRECISION)
  add_compile_options(-fsingle-precision-constant)
endif()

# The particle loops are written for the compiler to vectorise (omp simd): built for this
# machine's CPU by default (-march=native: AVX2, AVX-512 where the CPU has them); OFF builds
# binaries that run on any x86-64. -fno-math-errno lets sqrt vectorise (errno is never read).
option(SPH_NATIVE "Compile for the building machine's CPU (-march=native)" ON)
add_compile_options(-fno-math-errno)
if(SPH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native SPH_COMPILER_HAS_MARCH_NATIVE)
  if(NOT SPH_COMPILER_HAS_MARCH_NATIVE)
    message(FATAL_ERROR "SPH_NATIVE: the compiler does not take -march=native; configure with -DSPH_NATIVE=OFF")
  endif()
  add_compile_options(-march=native)
endif()

# AddressSanitizer and UndefinedBehaviorSanitizer on libsph, the applications and the unit
# tests (a debugging build, 2-3x slower); any finding stops the program with exit 1
option(SPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency comes from a Debian package; a missing one stops configuration and
# names the package (etc/installDependencies installs them all).
macro(sph_require pkg debian)
  find_package(${pkg} ${ARGN} QUIET)
  if(NOT ${pkg}_FOUND)
    message(FATAL_ERROR "${pkg} not found: install the Debian package '${debian}' "
                        "(or run etc/installDependencies as root)")
  endif()
endmacro()

sph_require(Eigen3 libeigen3-dev NO_MODULE)
sph_require(yaml-cpp libyaml-cpp-dev)
sph_require(VTK libvtk9-dev COMPONENTS CommonCore CommonDataModel IOXML IOGeometry IOPLY FiltersCore)
sph_require(SUNDIALS libsundials-dev)
sph_require(OpenMP libomp-dev)
if(SPH_BUILD_TESTS)
  sph_require(GTest libgtest-dev)
endif()

add_subdirectory(libsph)
add_subdirectory(applications)

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(tests/benchmarks)
