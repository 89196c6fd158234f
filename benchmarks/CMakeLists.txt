# Benchmark drivers (not tests: CI never runs them; benchmarks/*.sh do).
add_executable(pd_solid_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/pd_solid_benchmark.cc)
target_link_libraries(pd_solid_benchmark hfpd_lib)
deal_ii_setup_target(pd_solid_benchmark)
