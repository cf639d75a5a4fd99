add_library(pendular_drivers STATIC
  simulation.cpp
  periodic_step.cpp
  energy_ledger.cpp
  equilibrium.cpp
  sample_generator.cpp
  stages.cpp
  axial_loading.cpp
  stress_targets.cpp
  strain_rate_control.cpp
  protocol.cpp
  wetting.cpp
  suction_path.cpp
)
target_link_libraries(pendular_drivers PUBLIC pendular_contact pendular_capillary)
pendular_warnings(pendular_drivers)
