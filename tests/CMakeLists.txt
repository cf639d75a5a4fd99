find_package(GTest REQUIRED)
include(GoogleTest)

# pendular_test(NAME LABEL [PROCESSORS N] LIBS... SOURCES...): one GoogleTest executable under
# a ctest label (unit, consistency, validation).
function(pendular_test name label)
  cmake_parse_arguments(T "" "PROCESSORS" "LIBS;SOURCES" ${ARGN})
  if(NOT T_PROCESSORS)
    set(T_PROCESSORS 1)
  endif()
  # support/test_main.cpp: GoogleTest's main plus a table cache of the test's own.
  add_executable(${name} ${T_SOURCES} support/test_main.cpp)
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             PENDULAR_BINARY="$<TARGET_FILE:pendular>")
  pendular_warnings(${name})
  # One OpenMP thread per test: ctest runs tests side by side, and OpenMP threads that wait
  # for a descheduled partner at every barrier made a 0.03 s test take 46 s. Tests that
  # compare thread counts set them explicitly and reserve that many cores (PROCESSORS), so
  # that nothing runs beside them. Single values only: gtest_discover_tests (CMake 3.25)
  # splits a list-valued property, and DISCOVERY_TIMEOUT must come before PROPERTIES (after
  # it, it ended the property list and the environment was dropped: every test ran on all
  # cores).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} ENVIRONMENT "OMP_NUM_THREADS=1"
                                  PROCESSORS ${T_PROCESSORS})
endfunction()

# ---- core / io ----
pendular_test(test_parameters unit LIBS pendular_io SOURCES unit/test_parameters.cpp)
pendular_test(test_packing_file unit LIBS pendular_io SOURCES unit/test_packing_file.cpp)
pendular_test(test_thread_balance unit LIBS pendular_core SOURCES unit/test_thread_balance.cpp)
pendular_test(test_spin_barrier unit PROCESSORS 2 LIBS pendular_core
              SOURCES unit/test_spin_barrier.cpp)
pendular_test(test_simd_rows unit LIBS pendular_core SOURCES unit/test_simd_rows.cpp)
pendular_test(test_strain_rate_control unit LIBS pendular_drivers SOURCES unit/test_strain_rate_control.cpp)

# ---- dem ----
pendular_test(test_contact_law unit LIBS pendular_io SOURCES unit/test_contact_law.cpp)
pendular_test(test_hertz_mindlin unit LIBS pendular_io SOURCES unit/test_hertz_mindlin.cpp)
pendular_test(test_rolling_resistance unit LIBS pendular_io SOURCES unit/test_rolling_resistance.cpp)
pendular_test(test_neighbors unit LIBS pendular_io SOURCES unit/test_neighbors.cpp)
pendular_test(test_dem_scenario unit LIBS pendular_io SOURCES unit/test_dem_scenario.cpp)
pendular_test(test_every_key unit LIBS pendular_run SOURCES unit/test_every_key.cpp)
add_dependencies(test_dem_scenario pendular)
pendular_test(test_threads consistency PROCESSORS 2 LIBS pendular_run
              SOURCES consistency/test_threads.cpp)
pendular_test(test_reference_contact_pass consistency PROCESSORS 2 LIBS pendular_io
              SOURCES consistency/test_reference_contact_pass.cpp)
pendular_test(test_wet_threads consistency PROCESSORS 2 LIBS pendular_run
              SOURCES consistency/test_wet_threads.cpp)
pendular_test(test_periodic_cell consistency PROCESSORS 2 LIBS pendular_run
              SOURCES consistency/test_periodic_cell.cpp)
pendular_test(test_dem_collision validation LIBS pendular_io
              SOURCES validation/test_dem_collision.cpp)
pendular_test(test_impact_benchmarks validation LIBS pendular_io
              SOURCES validation/test_impact_benchmarks.cpp)
pendular_test(test_fabric unit LIBS pendular_analysis SOURCES unit/test_fabric.cpp)
pendular_test(test_meniscus_fusion unit LIBS pendular_io SOURCES unit/test_meniscus_fusion.cpp)
pendular_test(test_capillary_dem validation LIBS pendular_run
              SOURCES validation/test_capillary_dem.cpp)
pendular_test(test_quasi_static validation LIBS pendular_run SOURCES validation/test_quasi_static.cpp)
pendular_test(test_stress_paths validation LIBS pendular_run SOURCES validation/test_stress_paths.cpp)
pendular_test(test_suction_path validation PROCESSORS 2 LIBS pendular_run SOURCES validation/test_suction_path.cpp)
pendular_test(test_capillary_split validation PROCESSORS 2 LIBS pendular_run OpenMP::OpenMP_CXX
              SOURCES validation/test_capillary_split.cpp)
pendular_test(test_wall_menisci validation PROCESSORS 2 LIBS pendular_run
              SOURCES validation/test_wall_menisci.cpp)
pendular_test(test_pendular_regime validation LIBS pendular_run
              SOURCES validation/test_pendular_regime.cpp)
pendular_test(test_water_conservation validation PROCESSORS 2 LIBS pendular_run SOURCES validation/test_water_conservation.cpp)
pendular_test(test_density_scaling validation LIBS pendular_run
              SOURCES validation/test_density_scaling.cpp)
pendular_test(test_energy_balance validation LIBS pendular_run
              SOURCES validation/test_energy_balance.cpp)
pendular_test(test_dem_preparation validation LIBS pendular_run
              SOURCES validation/test_dem_preparation.cpp)

# ---- capillary ----
pendular_test(test_capillary_solver unit LIBS pendular_capillary
              SOURCES unit/test_capillary_solver.cpp)
pendular_test(test_wall_bridge_table unit LIBS pendular_capillary
              SOURCES unit/test_wall_bridge_table.cpp)
pendular_test(test_interface_split unit LIBS pendular_capillary
              SOURCES unit/test_interface_split.cpp)
pendular_test(test_capillary_table unit LIBS pendular_capillary nlohmann_json::nlohmann_json
              SOURCES unit/test_capillary_table.cpp)
pendular_test(test_capillary_volume_table unit LIBS pendular_capillary nlohmann_json::nlohmann_json
              SOURCES unit/test_capillary_volume_table.cpp)
pendular_test(test_capillary_table_threads consistency PROCESSORS 2 LIBS pendular_capillary OpenMP::OpenMP_CXX
              SOURCES unit/test_capillary_table_threads.cpp)
pendular_test(test_bridge_cli unit LIBS pendular_capillary nlohmann_json::nlohmann_json
              SOURCES unit/test_bridge_cli.cpp)
add_dependencies(test_bridge_cli pendular)
pendular_test(test_bridge_args unit LIBS pendular_bridge_args SOURCES unit/test_bridge_args.cpp)
pendular_test(test_bridge_limits validation LIBS pendular_capillary
              SOURCES validation/test_bridge_limits.cpp)

# ---- model ----
pendular_test(test_model_quadrature unit LIBS pendular_model SOURCES unit/test_model_quadrature.cpp)
pendular_test(test_model_plane_law unit LIBS pendular_model SOURCES unit/test_model_plane_law.cpp)
pendular_test(test_model_scenario unit LIBS pendular_io SOURCES unit/test_model_scenario.cpp)
pendular_test(test_model_calibration unit LIBS pendular_io SOURCES unit/test_model_calibration.cpp)
pendular_test(test_model_homogenisation validation LIBS pendular_io
              SOURCES validation/test_model_homogenisation.cpp)
pendular_test(test_model_convergence validation LIBS pendular_io
              SOURCES validation/test_model_convergence.cpp)
pendular_test(test_model_cli validation LIBS pendular_io SOURCES validation/test_model_cli.cpp)
add_dependencies(test_model_cli pendular)

# ---- cli / python ----

# ---- usability: checkpoints, CLI, Python ----
pendular_test(test_checkpoint consistency LIBS pendular_run SOURCES unit/test_checkpoint.cpp)
pendular_test(test_resume_threads consistency PROCESSORS 2 LIBS pendular_run
              SOURCES consistency/test_resume_threads.cpp)
pendular_test(test_output_errors unit LIBS pendular_run SOURCES unit/test_output_errors.cpp)
if(PENDULAR_BUILD_PYTHON)
  # pytest: the module (tests/python), ParaView files, SIGKILL/SIGINT restarts of the CLI.
  add_test(NAME python_tests
           COMMAND ${CMAKE_COMMAND} -E env
                   "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/python"
                   "PENDULAR_BINARY=$<TARGET_FILE:pendular>" "OMP_NUM_THREADS=1"
                   /usr/bin/python3 -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/python -q -p no:cacheprovider
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 300)
endif()
# Installs into a temporary prefix and builds a tiny program with find_package(pendular).
add_test(NAME package_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/package
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake)
set_tests_properties(package_install PROPERTIES LABELS package TIMEOUT 300)

# ---- fuzzing: every input parser under mutated inputs (tests/fuzz) ----
add_subdirectory(fuzz)

# ---- style: formatting checked by clang-format ----
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${CLANG_FORMAT} -DROOT=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
  set_tests_properties(format PROPERTIES LABELS format)
else()
  message(WARNING "clang-format not found: the format test is not registered (formatting is "
                 "not checked)")
endif()

# ---- docs: the generated scenario reference is up to date ----
add_test(NAME scenario_reference_up_to_date
         COMMAND sh -c "$<TARGET_FILE:pendular> reference run | diff -u ${PROJECT_SOURCE_DIR}/docs/scenario-run.md -")
set_tests_properties(scenario_reference_up_to_date PROPERTIES LABELS unit)
add_test(NAME model_reference_up_to_date
         COMMAND sh -c "$<TARGET_FILE:pendular> reference model | diff -u ${PROJECT_SOURCE_DIR}/docs/model-scenario.md -")
set_tests_properties(model_reference_up_to_date PROPERTIES LABELS unit)
