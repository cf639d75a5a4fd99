find_package(benchmark REQUIRED)
# Micro benchmarks (Google Benchmark) and macro benchmarks (particle-steps/s); see bench/README.md.

# ---- dem ----
add_executable(bench_dem_step bench_dem_step.cpp)
target_link_libraries(bench_dem_step PRIVATE pendular_run benchmark::benchmark)
pendular_warnings(bench_dem_step)

# ---- capillary ----
add_executable(bench_capillary bench_capillary.cpp)
target_link_libraries(bench_capillary PRIVATE pendular_capillary benchmark::benchmark)
pendular_warnings(bench_capillary)
add_executable(bench_bridge_profiles bench_bridge_profiles.cpp)
target_link_libraries(bench_bridge_profiles PRIVATE pendular_capillary nlohmann_json::nlohmann_json)
pendular_warnings(bench_bridge_profiles)
add_executable(capillary_approximations capillary_approximations.cpp)
target_link_libraries(capillary_approximations PRIVATE pendular_capillary)
pendular_warnings(capillary_approximations)

# Chang-Hicher model: wall time of one triaxial and of a calibration.
add_executable(bench_model bench_model.cpp)
target_link_libraries(bench_model PRIVATE pendular_io benchmark::benchmark)
pendular_warnings(bench_model)
