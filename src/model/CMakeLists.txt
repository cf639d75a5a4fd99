# Chang-Hicher microstructural model: depends on pendular_core only.
add_library(pendular_model STATIC
  model_config.cpp
  quadrature.cpp
  plane_law.cpp
  interlocking.cpp
  capillary_force.cpp
  homogenisation.cpp
  assembly.cpp
  loading_path.cpp
  calibration.cpp
  dem_comparison.cpp
)
target_link_libraries(pendular_model PUBLIC pendular_core)
pendular_warnings(pendular_model)
