# Sanitizer build of the VTK-free core and its GoogleTest suite, standalone
# (no VTK, no ParaView): Filters/Core and Testing/Core are added as they are,
# every object compiled with AddressSanitizer and UndefinedBehaviorSanitizer.
# -fno-sanitize-recover=all makes any undefined-behaviour report fatal, so a
# test that triggers one fails; _GLIBCXX_ASSERTIONS adds the standard
# library's bounds checks (an index past size() but within capacity is not
# seen by AddressSanitizer). With -DSURFACEGEODESICS_SANITIZE=thread it is a
# ThreadSanitizer build instead (it cannot be combined with AddressSanitizer),
# for the threads of computePaths (batch_paths.h). Driven by
# Tools/run-sanitizers.sh.
cmake_minimum_required(VERSION 3.16)
project(SurfaceGeodesicsSanitizers LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif ()
# -O1: fast enough for the fuzz test, and still exact stack traces.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g" CACHE STRING "Flags of the sanitizer build" FORCE)

if (NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "The sanitizer build needs GCC or Clang.")
endif ()
set(SURFACEGEODESICS_SANITIZE "address" CACHE STRING
  "address (AddressSanitizer + UndefinedBehaviorSanitizer) or thread (ThreadSanitizer)")
if (SURFACEGEODESICS_SANITIZE STREQUAL "thread")
  set(_sanitize -fsanitize=thread -fno-omit-frame-pointer)
else ()
  set(_sanitize -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_definitions(_GLIBCXX_ASSERTIONS)
endif ()
add_compile_options(${_sanitize})
add_link_options(${_sanitize})

get_filename_component(_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
get_filename_component(_shared "${_root}/../shared/data" ABSOLUTE)
set(SURFACEGEODESICS_SHARED_DATA_DIR "${_shared}" CACHE PATH
  "Optional directory of real meshes (tests skip when absent)")

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory("${_root}/Filters/Core" core)
add_subdirectory("${_root}/Testing/Core" core-tests)
