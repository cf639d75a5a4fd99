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
target_link_libraries(pendular PRIVATE pendular_run pendular_capillary pendular_model CLI11::CLI11
                                       nlohmann_json::nlohmann_json)
target_compile_definitions(pendular PRIVATE PENDULAR_VERSION="${PROJECT_VERSION}"
                                            PENDULAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pendular_warnings(pendular)
install(TARGETS pendular RUNTIME DESTINATION bin)
# The figure scripts the CLI runs (`pendular figures`, `pendular run` without --no-figures).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/pendular_figures DESTINATION share/pendular/python
        PATTERN __pycache__ EXCLUDE)
