# Clyde: a SIMNON-style continuous-system simulation language for robot
# manipulators. One project; a library target per folder (a room, see
# cmake/clyde_room.cmake and docs/architecture.md); the clyde binary.
cmake_minimum_required(VERSION 3.25)
project(clyde VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CLYDE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(CLYDE_FUZZ "Build the libFuzzer targets, sanitised (clang only)" OFF)
option(CLYDE_TESTS "Build the tests" ON)
option(CLYDE_BENCH "Build the benchmarks" ON)
option(CLYDE_PYTHON "Build the Python module (when pybind11 is found)" ON)

add_compile_options(-Wall -Wextra -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 at -O2/-O3 warns falsely about overlapping memcpy inside
  # std::string's operator+ (GCC bug 105651); nothing of ours is involved.
  add_compile_options(-Wno-restrict)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # Spirit X3 grammars mix >> (sequence) and > (expectation) as designed.
  add_compile_options(-Wno-overloaded-shift-op-parentheses)
  # GCC's per-function switches ([[gnu::optimize(...)]] on the tape's
  # evaluator and the small Schur solve) are tuning only; Clang, which
  # builds the sanitised configuration, ignores them.
  add_compile_options(-Wno-unknown-attributes)
  # Some tests silence GCC-only warnings (-Wrestrict, -Wmaybe-uninitialized)
  # by pragma; Clang does not know them.
  add_compile_options(-Wno-unknown-warning-option)
endif()
# Fuzzing is sanitised too. Its coverage counters go into every object, but
# only the fuzz targets link libFuzzer (-fsanitize=fuzzer), so the same
# build runs the tests (scripts/test).
if(CLYDE_SANITIZE OR CLYDE_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CLYDE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module (interpreter/python) is Debian's Python's: a shared
# module, so every library it links is position-independent (without
# semantic interposition, so calls within a library stay direct and
# inlinable, as in the executable). Not in sanitised or fuzzing builds,
# whose runtimes a Python interpreter would have to preload.
if(CLYDE_PYTHON AND NOT CLYDE_SANITIZE AND NOT CLYDE_FUZZ)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
  else()
    message(STATUS "pybind11 or Python's headers not found: no Python module")
  endif()
endif()

find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# SUNDIALS' own CMake package drags in MPI, PETSc and hypre; we need only the
# serial solvers, so the libraries are found directly.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
# CVODES, not CVODE: it holds all of CVODE's API (the integrators use it
# as CVODE) and adds forward sensitivities (solvers/cvodes_sensitivity).
# Linking both would give two definitions of every CVode* function.
set(sundials_components cvodes arkode nvecserial sunmatrixdense sunlinsoldense
    sunmatrixband sunlinsolband
    sunnonlinsolnewton sunnonlinsolfixedpoint)
foreach(c IN LISTS sundials_components)
  find_library(SUNDIALS_${c}_LIBRARY sundials_${c} REQUIRED)
  list(APPEND SUNDIALS_LIBRARIES ${SUNDIALS_${c}_LIBRARY})
endforeach()
add_library(sundials_serial INTERFACE)
target_include_directories(sundials_serial SYSTEM INTERFACE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(sundials_serial INTERFACE ${SUNDIALS_LIBRARIES})

include(cmake/clyde_room.cmake)
add_subdirectory(lang)
add_subdirectory(interpreter)
add_subdirectory(blocks)
if(pybind11_FOUND)
  add_subdirectory(interpreter/python)
endif()

if(CLYDE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
