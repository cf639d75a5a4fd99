# pendular_fuzz: the mutation fuzzer of the input parsers (tests/fuzz/fuzz_main.cpp). Built
# with the tests: six small files, so it costs the build little, and the `fuzz` test below
# needs it in every configuration CI builds. `bash bench/fuzz.sh` runs the long campaign.
add_executable(pendular_fuzz
  fuzz_main.cpp
  fuzz_target.cpp
  mutator.cpp
  # one file per target
  target_scenario.cpp
  target_packing.cpp
  target_checkpoint.cpp
  target_bridge_args.cpp
)
target_link_libraries(pendular_fuzz PRIVATE pendular_run pendular_bridge_args fmt::fmt)
target_compile_definitions(pendular_fuzz PRIVATE
  PENDULAR_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
pendular_warnings(pendular_fuzz)

# A short pass: 2000 inputs per target, the same every time (fixed seed).
add_test(NAME fuzz_parsers
         COMMAND pendular_fuzz --runs 2000 --seed 1
                 --findings ${CMAKE_CURRENT_BINARY_DIR}/fuzz-findings)
set_tests_properties(fuzz_parsers PROPERTIES LABELS fuzz TIMEOUT 600
                                             ENVIRONMENT "OMP_NUM_THREADS=1")
