# Benchmark tools (not part of the test run; Tools/run-benchmarks.sh drives them).
#
# Builds inside the project (the top level adds this directory when present)
# or standalone, without VTK or ParaView:
#   cmake -S Tools/benchmark -B build/bench -DCMAKE_BUILD_TYPE=Release
cmake_minimum_required(VERSION 3.16)
if (NOT TARGET geodesic_core)
  project(SurfaceGeodesicsBenchmark LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif ()
  # Another copy of the core (e.g. an exported snapshot of a commit) can be
  # measured with -DSURFACEGEODESICS_CORE_DIR=/path/to/Filters/Core.
  get_filename_component(_core_default "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/Core" ABSOLUTE)
  set(SURFACEGEODESICS_CORE_DIR "${_core_default}" CACHE PATH "Filters/Core directory to benchmark")
  add_subdirectory("${SURFACEGEODESICS_CORE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/geodesic_core")
endif ()

add_library(geodesic_bench_io STATIC mesh_io.cpp bench_stats.cpp)
target_compile_features(geodesic_bench_io PUBLIC cxx_std_17)
target_include_directories(geodesic_bench_io PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(bench_geodesic bench_geodesic.cpp bench_batch.cpp)
target_link_libraries(bench_geodesic PRIVATE SurfaceGeodesics::Core geodesic_bench_io)

add_executable(subdivide_mesh subdivide_mesh.cpp)
target_link_libraries(subdivide_mesh PRIVATE geodesic_bench_io)

if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach (_target IN ITEMS geodesic_bench_io bench_geodesic subdivide_mesh)
    target_compile_options(${_target} PRIVATE -Wall -Wextra -Wpedantic)
  endforeach ()
endif ()
