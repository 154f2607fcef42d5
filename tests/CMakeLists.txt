find_package(GTest REQUIRED)
include(GoogleTest)

# Under TPDNET_SANITIZE the library and the executable are instrumented; the tests' own code is not
# (compiling the gtest-heavy test files with the sanitizers took two thirds of the sanitizer build's
# 990 s of compile time). The sanitizers' run time is linked in, so every library call a test makes is
# checked.
if(TPDNET_SANITIZE)
  set_property(DIRECTORY PROPERTY COMPILE_OPTIONS "")
endif()

set(TPDNET_TESTS
  test_materials
  test_hertz
  test_packing
  test_spatial_index
  test_contacts
  test_network
  test_steady
  test_keff
  test_boundary
  test_gas
  test_liquid
  test_correlations
  test_sweep
  test_transient
  test_integrators
  test_transient_io
  test_vtk_output
  test_scene
  test_scene_keys
  test_dem
  test_dem_periodic
  test_amg
  test_lammps_dump
  test_liggghts
  test_figures
  test_cli
  test_robustness
  test_conduction_models
  test_bounds
  test_validation_data
  test_validate
  test_resolve
  test_resolve_jump
  test_resolve_periodic
  test_resolve_links
  test_csv
  test_tessellation
  test_face_model
  test_uniform_medium
  test_compare
  test_interior_keff
  test_keff_tensor
  test_face_quadrature
  test_film_face
  test_contact_disc)
foreach(t ${TPDNET_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE tpdnet_apps GTest::gtest_main Eigen3::Eigen)  # the apps bring src/: tests see private headers
  target_include_directories(${t} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  # The tests' own code is light (the library does the work, built as configured): -O1 compiles the
  # gtest/JSON-heavy test files in about a third of -O3's time.
  target_compile_options(${t} PRIVATE ${TPDNET_WARNINGS} -O1)
  target_compile_definitions(${t} PRIVATE
    TPDNET_EXE="$<TARGET_FILE:tpdnet>"
    TPDNET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One OpenMP thread per test process: ctest runs two processes on two cores (tests that need more
  # threads ask for them). test_figures runs as one process: its tests share one figure set, which a
  # process per test would rebuild for each (6 x 5 s, 6 x 27 s under the sanitizers).
  if(t STREQUAL "test_figures")
    add_test(NAME FigureSet.AllFigures COMMAND ${t})
    set_tests_properties(FigureSet.AllFigures PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
  else()
    gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
  endif()
endforeach()
add_dependencies(test_cli tpdnet)
target_link_libraries(test_dem PRIVATE OpenMP::OpenMP_CXX)
target_link_libraries(test_dem_periodic PRIVATE OpenMP::OpenMP_CXX)
target_link_libraries(test_tessellation PRIVATE OpenMP::OpenMP_CXX)
add_dependencies(test_robustness tpdnet)
add_dependencies(test_vtk_output tpdnet)
# test_liggghts runs a real LIGGGHTS pour (TPDNET_LIGGGHTS_EXECUTABLE: the top-level CMakeLists finds it).
target_compile_definitions(test_liggghts PRIVATE TPDNET_LIGGGHTS="${TPDNET_LIGGGHTS_EXECUTABLE}")

# A short seeded fuzzing run of the CLI (scripts/fuzz.py; about 200 mutated scenes, packings and dumps):
# fails on a signal, an internal error, a time-out, a leftover file or a non-finite number.
find_package(Python3 COMPONENTS Interpreter)
# docs/scene-keys.md is `tpdnet keys --markdown` (regenerate: ./build/tpdnet keys --markdown > docs/scene-keys.md),
# and `tpdnet keys` prints what it printed before the options table was split by section (tests/data/keys.txt;
# a deliberate change of a key updates it with ./build/tpdnet keys > tests/data/keys.txt).
add_test(NAME Docs.SceneKeysPageIsCurrent
         COMMAND bash -c "diff -u \"$1\" <(\"$0\" keys --markdown)" "$<TARGET_FILE:tpdnet>" "${PROJECT_SOURCE_DIR}/docs/scene-keys.md")
add_test(NAME Keys.ListingUnchanged
         COMMAND bash -c "diff -u \"$1\" <(\"$0\" keys)" "$<TARGET_FILE:tpdnet>" "${CMAKE_CURRENT_SOURCE_DIR}/data/keys.txt")
if(Python3_Interpreter_FOUND)
  # The C++ package: a consumer built against the installed tree (find_package and pkg-config). Not under
  # the sanitizers: an uninstrumented consumer cannot load an instrumented library (ASan must come first).
  if(NOT TPDNET_SANITIZE)
    add_test(NAME Install.ConsumerBuildsAgainstTheInstalledTree
             COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}")
  endif()
  # Every numeric scene key at its limits: exit 0 with finite outputs or exit 1 with the place, never 2-4.
  add_test(NAME Keys.EveryNumericKeyAtItsLimits
           COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/key_limits.py" "$<TARGET_FILE:tpdnet>")
  # README stays short, the docs' links resolve (tests/check_docs.py).
  add_test(NAME Docs.LinksResolveAndReadmeIsShort COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py" "${PROJECT_SOURCE_DIR}")
  # Includes run down the layers (folders) of docs/development.md's Layout only.
  add_test(NAME Layers.IncludesRunDownOnly COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py" "${PROJECT_SOURCE_DIR}")
  add_test(NAME Fuzz.ShortSeededRun
           COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/scripts/fuzz.py" --tpdnet "$<TARGET_FILE:tpdnet>"
                   --cases 200 --seed 1 --timeout 60)
else()
  message(WARNING "python3 not found: the fuzzing test is skipped (scripts/install-deps.sh installs python3)")
endif()

# The Python module's tests (pytest) and the examples as smoke tests, when the module is built.
if(TARGET tpdnet_python)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE TPDNET_NO_PYTEST OUTPUT_QUIET
                  ERROR_QUIET)
  set(TPDNET_PYTHON_ENV "PYTHONPATH=${TPDNET_PYTHON_DIR}" "TPDNET_EXE=$<TARGET_FILE:tpdnet>"
                        "TPDNET_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "OMP_NUM_THREADS=1" "MPLBACKEND=Agg")
  if(TPDNET_NO_PYTEST)
    message(WARNING "tpdnet: python3-pytest not found: the Python tests are not run")
  else()
    add_test(NAME Python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                        "${CMAKE_CURRENT_SOURCE_DIR}/python")
    set_tests_properties(Python.pytest PROPERTIES ENVIRONMENT "${TPDNET_PYTHON_ENV}")
  endif()
  foreach(example pressure_sweep liggghts_dump load_study)
    add_test(NAME Python.example.${example} COMMAND ${Python_EXECUTABLE} "${PROJECT_SOURCE_DIR}/examples/${example}.py"
                                                    "${CMAKE_CURRENT_BINARY_DIR}")
    set_tests_properties(Python.example.${example} PROPERTIES ENVIRONMENT "${TPDNET_PYTHON_ENV}")
  endforeach()
endif()
