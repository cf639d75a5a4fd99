# The parse step of `pendular bridge`, a library so that tests and the fuzzer can call it.
add_library(pendular_bridge_args STATIC bridge_args.cpp)
target_include_directories(pendular_bridge_args PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pendular_bridge_args PUBLIC pendular_capillary CLI11::CLI11)
pendular_warnings(pendular_bridge_args)

add_executable(pendular
  main.cpp
  # one file per subcommand
  python_figure.cpp
  cmd_run.cpp
  cmd_figures.cpp
  cmd_reference.cpp
  cmd_bridge.cpp
  model_common.cpp
  cmd_model.cpp
  cmd_model_calibrate.cpp
  cmd_model_compare.cpp
)
target_link_libraries(pendular PRIVATE pendular_run pendular_bridge_args pendular_capillary pendular_model CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
target_compile_definitions(pendular PRIVATE PENDULAR_VERSION="${PROJECT_VERSION}"
                                            PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pendular_warnings(pendular)
install(TARGETS pendular RUNTIME DESTINATION bin)
# The figure scripts the CLI runs (`pendular figures`, `pendular run` without --no-figures).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/pendular_figures DESTINATION share/pendular/python
        PATTERN __pycache__ EXCLUDE)
