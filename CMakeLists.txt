cmake_minimum_required(VERSION 3.25)
project(tpdnet VERSION 0.1.0 LANGUAGES C CXX)

# tpdnet: effective thermal conductivity of granular beds by contact-conductance networks.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/scripts/cmake")

option(TPDNET_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TPDNET_BUILD_BENCH "Build the Google Benchmark targets in bench/" OFF)
option(TPDNET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
if(TPDNET_SANITIZE)
  # Every undefined behaviour aborts (a test then fails), instead of printing and carrying on.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CHOLMOD REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(toml11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HYPRE REQUIRED)
find_package(ZLIB REQUIRED)  # gzip-compressed dumps
# voro++ (Debian voro++-dev): the bed's radical (Laguerre) tessellation. Debian ships no CMake config.
find_path(VORO_INCLUDE_DIR voro++/voro++.hh REQUIRED)
find_library(VORO_LIBRARY voro++ REQUIRED)
add_library(voro::voro UNKNOWN IMPORTED)
set_target_properties(voro::voro PROPERTIES IMPORTED_LOCATION "${VORO_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${VORO_INCLUDE_DIR}")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TPDNET_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Data files compiled into the library, so that the executable needs no data directory at run time.
set(TPDNET_EMBEDDED_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cpp")
# The default scene's packing (regenerate with scripts/make-packings.sh).
set(TPDNET_EMBEDDED_PACKINGS bed2d_ss304_10kg_parallel.csv bed2d_ss304_10kg_parallel.contacts.csv)
set(TPDNET_EMBEDDED_FILES "${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/default.toml")
foreach(name ${TPDNET_EMBEDDED_PACKINGS})
  list(APPEND TPDNET_EMBEDDED_FILES "${CMAKE_CURRENT_SOURCE_DIR}/data/packings/${name}")
endforeach()
string(REPLACE ";" "," TPDNET_EMBEDDED_PACKINGS_ARG "${TPDNET_EMBEDDED_PACKINGS}")
add_custom_command(
  OUTPUT "${TPDNET_EMBEDDED_CPP}"
  COMMAND ${CMAKE_COMMAND}
    -DDEFAULT_SCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/scenes/default.toml
    -DDATA_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data
    "-DPACKINGS=${TPDNET_EMBEDDED_PACKINGS_ARG}"
    -DOUTPUT=${TPDNET_EMBEDDED_CPP}
    -P "${CMAKE_CURRENT_SOURCE_DIR}/scripts/cmake/embed_data.cmake"
  DEPENDS ${TPDNET_EMBEDDED_FILES} "${CMAKE_CURRENT_SOURCE_DIR}/scripts/cmake/embed_data.cmake"
  COMMENT "Embedding the default scene and its packing")

# The material and fluid tables as literal C++ tables, written by a build-time tool that reads the data
# files through the library's own readers (src/bed/materials.cpp): no TOML is parsed for them at run time.
set(TPDNET_MATERIALS_CPP "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_materials.cpp")
add_executable(tpdnet_embed_materials src/tools/embed_materials.cpp src/bed/materials.cpp src/base/atomic_file.cpp)
target_include_directories(tpdnet_embed_materials PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                                          "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_compile_options(tpdnet_embed_materials PRIVATE ${TPDNET_WARNINGS})
target_link_libraries(tpdnet_embed_materials PRIVATE toml11::toml11)
add_custom_command(
  OUTPUT "${TPDNET_MATERIALS_CPP}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/generated"
  COMMAND tpdnet_embed_materials "${CMAKE_CURRENT_SOURCE_DIR}/data/materials.toml"
          "${CMAKE_CURRENT_SOURCE_DIR}/data/fluids.toml" "${TPDNET_MATERIALS_CPP}"
  DEPENDS tpdnet_embed_materials "${CMAKE_CURRENT_SOURCE_DIR}/data/materials.toml"
          "${CMAKE_CURRENT_SOURCE_DIR}/data/fluids.toml"
  COMMENT "Compiling the material and fluid tables")

# The library core, by layer (README's Layout; tests/check_layers.py enforces that includes only run
# down): base, bed data and physics, readers, the bed (contacts, conductances, network, DEM), solvers,
# the scene, runs, writers.
add_library(tpdnet_lib SHARED
  src/base/atomic_file.cpp
  src/base/csv.cpp
  src/base/spatial_index.cpp
  src/bed/materials.cpp
  src/bed/packing.cpp
  src/bed/lattice.cpp
  src/network/renumber.cpp
  src/bed/network.cpp
  src/geometry/porosity.cpp
  src/physics/correlations.cpp
  src/geometry/boundary.cpp
  src/physics/hertz.cpp
  src/physics/contact_models.cpp
  src/physics/gas_models.cpp
  src/physics/liquid_models.cpp
  src/physics/conduction/registry.cpp
  src/physics/conduction/formulas.cpp
  src/physics/conduction/vargas2002.cpp
  src/physics/conduction/voronoi_core.cpp
  src/physics/conduction/gap_integral.cpp
  src/physics/conduction/batchelor_obrien.cpp
  src/physics/conduction/liggghts.cpp
  src/physics/conduction/lammps_radius.cpp
  src/physics/conduction/face_tubes.cpp
  src/physics/conduction/radical_face.cpp
  src/physics/face_shape.cpp
  src/input/lammps_dump.cpp
  src/network/contacts.cpp
  src/network/conductance.cpp
  src/network/bed_network.cpp
  src/network/keff.cpp
  src/network/interior_keff.cpp
  src/dem/contact_law.cpp
  src/dem/neighbour_list.cpp
  src/dem/settle.cpp
  src/dem/generators.cpp
  src/solvers/sparse_spd_solver.cpp
  src/solvers/solver_module_loader.cpp
  src/solvers/ic_pcg_solver.cpp
  src/solvers/solver_rule.cpp
  src/solvers/free_system.cpp
  src/solvers/galerkin_guess.cpp
  src/solvers/steady.cpp
  src/solvers/time_series.cpp
  src/solvers/transient.cpp
  src/solvers/explicit.cpp
  src/scene/scene.cpp
  src/scene/scene_keys.cpp
  src/scene/key_rows.cpp
  src/scene/keys_packing.cpp
  src/scene/keys_dem.cpp
  src/scene/keys_materials.cpp
  src/scene/keys_boundary.cpp
  src/scene/keys_solve.cpp
  src/scene/scene_bed.cpp
  src/run/run.cpp
  src/run/sweep.cpp
  src/run/uniform_medium.cpp
  src/run/keff_tensor.cpp
  src/output/results.cpp
  src/output/plot.cpp
  src/output/sweep_output.cpp
  src/output/transient_output.cpp
  src/output/vtk_output.cpp
  src/output/resolve_output.cpp
  src/tessellation/laguerre.cpp
  src/tessellation/face_pairs.cpp
  src/resolve/contact_disc.cpp
  src/resolve/discretize.cpp
  src/resolve/film_face.cpp
  src/resolve/level.cpp
  src/resolve/neck_link.cpp
  src/resolve/periodic.cpp
  src/resolve/richardson.cpp
  src/resolve/resolve.cpp
  "${TPDNET_EMBEDDED_CPP}"
  "${TPDNET_MATERIALS_CPP}")
target_include_directories(tpdnet_lib PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
                                             "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
                                      PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_compile_options(tpdnet_lib PRIVATE ${TPDNET_WARNINGS})
target_compile_definitions(tpdnet_lib PUBLIC TPDNET_VERSION="${PROJECT_VERSION}")
target_link_libraries(tpdnet_lib
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX ZLIB::ZLIB ${CMAKE_DL_LIBS}
  PRIVATE Eigen3::Eigen toml11::toml11 voro::voro
          SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixsparse_shared
          SUNDIALS::sunlinsolklu_shared SUNDIALS::sunlinsolspgmr_shared)
set_target_properties(tpdnet_lib PROPERTIES OUTPUT_NAME tpdnet EXPORT_NAME tpdnet LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}"
                                            VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
add_library(tpdnet::tpdnet ALIAS tpdnet_lib)
# Calls inside the library bind to its own functions at link time: fewer symbol lookups at every start.
target_link_options(tpdnet_lib PRIVATE -Wl,-Bsymbolic-functions)

# The AMG and CHOLMOD back ends (hypre and MPI, about twenty shared libraries; CHOLMOD and OpenBLAS) as
# modules the library loads on demand from its own folder: runs that never take a path do not load it.
add_library(tpdnet_amg MODULE src/solvers/amg_module.cpp src/solvers/amg_solver.cpp
                              src/solvers/struct_grid_solver.cpp)
target_include_directories(tpdnet_amg PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_compile_options(tpdnet_amg PRIVATE ${TPDNET_WARNINGS})
target_compile_definitions(tpdnet_amg PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)  # C API of MPI only
target_link_libraries(tpdnet_amg PRIVATE tpdnet_lib HYPRE::HYPRE OpenMP::OpenMP_CXX Eigen3::Eigen)
set_target_properties(tpdnet_amg PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
add_library(tpdnet_cholmod MODULE src/solvers/cholmod_module.cpp src/solvers/cholmod_solver.cpp)
target_include_directories(tpdnet_cholmod PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_compile_options(tpdnet_cholmod PRIVATE ${TPDNET_WARNINGS})
target_link_libraries(tpdnet_cholmod PRIVATE tpdnet_lib CHOLMOD::CHOLMOD)
set_target_properties(tpdnet_cholmod PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# Applications on the library, next to the CLI: the paper's figures and the validation against
# measured beds.
add_library(tpdnet_apps src/apps/measurements.cpp src/apps/validate.cpp src/apps/figures.cpp src/apps/compare.cpp)
target_include_directories(tpdnet_apps PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_compile_options(tpdnet_apps PRIVATE ${TPDNET_WARNINGS})
target_link_libraries(tpdnet_apps PUBLIC tpdnet_lib)
add_dependencies(tpdnet_apps tpdnet_amg tpdnet_cholmod)  # everything that runs the library can take the AMG path

add_executable(tpdnet src/cli/main.cpp src/cli/commands.cpp)
target_compile_options(tpdnet PRIVATE ${TPDNET_WARNINGS})
target_include_directories(tpdnet PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(tpdnet PRIVATE tpdnet_apps CLI11::CLI11)

# The Python module (import tpdnet) at build/python/tpdnet/, when pybind11 and Debian's python3 with numpy
# are found (scripts/install-deps.sh installs them). Debian's interpreter is preferred: its numpy is the
# one the module and the tests use (a python3 earlier on PATH, e.g. pyenv's, may have none).
option(TPDNET_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
if(TPDNET_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(TPDNET_PYTHON_DIR "${CMAKE_BINARY_DIR}/python")
    pybind11_add_module(tpdnet_python NO_EXTRAS src/python/module.cpp)  # no LTO: a minute of link for nothing
    set_target_properties(tpdnet_python PROPERTIES OUTPUT_NAME _tpdnet LIBRARY_OUTPUT_DIRECTORY "${TPDNET_PYTHON_DIR}/tpdnet")
    target_compile_options(tpdnet_python PRIVATE ${TPDNET_WARNINGS})
    target_link_libraries(tpdnet_python PRIVATE tpdnet_apps)
    # Copied at configure time and again whenever it changes (configure_file makes it a dependency of the
    # build system; a POST_BUILD copy missed edits of __init__.py alone).
    configure_file("${CMAKE_CURRENT_SOURCE_DIR}/src/python/tpdnet/__init__.py"
                   "${TPDNET_PYTHON_DIR}/tpdnet/__init__.py" COPYONLY)
  else()
    message(WARNING "tpdnet: no Python module (needs pybind11-dev, python3-dev, python3-numpy: scripts/install-deps.sh)")
  endif()
endif()

# LIGGGHTS (Debian's liggghts; scripts/install-deps.sh installs it): test_liggghts reads back a real pour,
# bench_start steps the 1e4 lattice with it. Without it both skip those parts.
find_program(TPDNET_LIGGGHTS_EXECUTABLE liggghts)
if(NOT TPDNET_LIGGGHTS_EXECUTABLE)
  message(WARNING "liggghts not found: test_liggghts and bench_start skip their LIGGGHTS runs "
                  "(scripts/install-deps.sh installs it)")
  set(TPDNET_LIGGGHTS_EXECUTABLE "")
endif()

# Installation (cmake --install build --prefix P): the library, the back-end modules beside it (it loads
# them from its own folder), the executable, the public headers (include/tpdnet: everything a consumer may
# include; src/ holds the private ones), a CMake package (find_package(tpdnet) -> tpdnet::tpdnet) and a
# pkg-config file. examples/cpp/ is a consumer; tests/check_install.sh builds it against an installed tree.
install(TARGETS tpdnet_lib EXPORT tpdnetTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tpdnet_amg tpdnet_cholmod LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS tpdnet RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(tpdnet PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY include/tpdnet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT tpdnetTargets NAMESPACE tpdnet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tpdnet)
configure_package_config_file(scripts/cmake/tpdnetConfig.cmake.in "${CMAKE_BINARY_DIR}/tpdnetConfig.cmake"
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tpdnet)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/tpdnetConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_BINARY_DIR}/tpdnetConfig.cmake" "${CMAKE_BINARY_DIR}/tpdnetConfigVersion.cmake"
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tpdnet)
# Relocatable: the prefix is found from the .pc file's own place (cmake --install --prefix P works).
file(RELATIVE_PATH TPDNET_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(scripts/cmake/tpdnet.pc.in "${CMAKE_BINARY_DIR}/tpdnet.pc" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/tpdnet.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(TPDNET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TPDNET_BUILD_BENCH)
  add_subdirectory(bench)
endif()
