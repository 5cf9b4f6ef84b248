# The Python extension surfacegeodesics._core: the VTK-free core bound with
# nanobind for the pip package (pyproject.toml builds this directory through
# the top-level CMakeLists.txt with SURFACEGEODESICS_PYTHON_ONLY=ON).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(nanobind CONFIG REQUIRED)

nanobind_add_module(_core NB_STATIC src/core_module.cpp)
target_link_libraries(_core PRIVATE geodesic_core)
install(TARGETS _core LIBRARY DESTINATION surfacegeodesics)
# The ParaView Python plugin (surfacegeodesics_plugin.py) reads the C++
# plugin's properties from this file.
install(FILES "${PROJECT_SOURCE_DIR}/Plugin/SurfaceGeodesicPath.xml" DESTINATION surfacegeodesics)
