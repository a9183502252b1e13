# Whole-scene benchmarks (not part of the test run): build/bench/bench_settling --help
add_executable(bench_settling settling_bench.cpp)
target_link_libraries(bench_settling PRIVATE sandpile_sim CLI11::CLI11)
add_executable(bench_settled_bed settled_bed_bench.cpp)
target_link_libraries(bench_settled_bed PRIVATE sandpile_sim CLI11::CLI11)
add_executable(bench_scaling scaling_bench.cpp)
target_link_libraries(bench_scaling PRIVATE sandpile_sim CLI11::CLI11)
add_executable(bench_team_cost team_cost_bench.cpp)
target_link_libraries(bench_team_cost PRIVATE sandpile_sim OpenMP::OpenMP_CXX CLI11::CLI11)
# The contact-network statistics of analysis/network/ on an FCC block of N spheres.
add_executable(bench_network_stats network_stats_bench.cpp)
target_link_libraries(bench_network_stats PRIVATE sandpile_analysis CLI11::CLI11)
add_executable(bench_contact_law contact_law_bench.cpp)
target_link_libraries(bench_contact_law PRIVATE sandpile_sim OpenMP::OpenMP_CXX CLI11::CLI11)
# The law is a header the bench compiles itself: with sandpile_sim's flags, or its square roots
# stay scalar calls (errno) and the bench times another code than the kernels run.
target_compile_options(bench_contact_law PRIVATE -fno-math-errno -fno-trapping-math)

# A test of the bench itself, here where the bench is built (the sanitizer job leaves both out).
# bench_settled_bed --copies: copies of one bed stepped at once on threads of their own must end
# in the state one copy alone ends in, or the two-core ceiling of docs/PERFORMANCE.md would time
# simulations that share something (and the bench would refuse them).
if(BUILD_TESTING)
  add_test(NAME settled_bed_copies_are_independent
           COMMAND bash -c "set -e; bench=$<TARGET_FILE:bench_settled_bed>; args='--scene ${PROJECT_SOURCE_DIR}/data/scenes/zhou2001_ci.toml --settle 0.05 --steps 300 --repeats 1'; \
one=$($bench $args --threads 1 | grep fingerprint); three=$($bench $args --copies 3 | grep fingerprint); \
echo \"alone: $one; three copies: $three\"; test -n \"$one\" && test \"$one\" = \"$three\"; \
if $bench $args --copies 2 --threads 2 2> /dev/null; then echo '--copies with --threads 2 was not refused'; exit 1; fi")
  set_tests_properties(settled_bed_copies_are_independent PROPERTIES LABELS integration)
endif()
