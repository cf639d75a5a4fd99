# The run layer: turns a configuration into a simulation and its protocol, and runs it
# (outputs, recording, checkpoint and resume policy, progress); shared by the CLI and Python.
add_library(pendular_run STATIC
  experiment.cpp
  run_recorder.cpp
  dem_runner.cpp
)
target_link_libraries(pendular_run PUBLIC pendular_io)
pendular_warnings(pendular_run)
target_compile_definitions(pendular_run PRIVATE PENDULAR_VERSION_STRING="${PROJECT_VERSION}")
