# Whole-scene benchmarks (not part of the test run): build/bench/bench_settling --help
add_executable(bench_settling settling_bench.cpp)
target_link_libraries(bench_settling PRIVATE sandpile_sim CLI11::CLI11)
add_executable(bench_settled_bed settled_bed_bench.cpp)
target_link_libraries(bench_settled_bed PRIVATE sandpile_sim CLI11::CLI11)
add_executable(bench_scaling scaling_bench.cpp)
target_link_libraries(bench_scaling PRIVATE sandpile_sim CLI11::CLI11)
add_executable(bench_team_cost team_cost_bench.cpp)
target_link_libraries(bench_team_cost PRIVATE OpenMP::OpenMP_CXX CLI11::CLI11)
