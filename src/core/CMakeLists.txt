add_library(pendular_core STATIC
  error.cpp
  rng.cpp
  principal.cpp
  particle_store.cpp
  wall_set.cpp
  integrator.cpp
  thread_balance.cpp
  step_guard.cpp
)
target_include_directories(pendular_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                 $<INSTALL_INTERFACE:include/pendular>)
target_link_libraries(pendular_core PUBLIC Eigen3::Eigen fmt::fmt)
pendular_warnings(pendular_core)
target_link_libraries(pendular_core PUBLIC OpenMP::OpenMP_CXX)
