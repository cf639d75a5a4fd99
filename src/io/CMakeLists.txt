add_library(pendular_io STATIC
  field_spec.cpp
  parameters.cpp
  dem_fields.cpp
  dem_scenario.cpp
  stage_list.cpp
  series_writer.cpp
  fabric_writer.cpp
  vtk_writer.cpp
  checkpoint_file.cpp
  run_state.cpp
  packing_file.cpp
  model_scenario.cpp
  model_output.cpp
  dem_output.cpp
)
target_link_libraries(pendular_io PUBLIC pendular_analysis pendular_model tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
pendular_warnings(pendular_io)
