# mpc_benchmark: the unicycle MPC re-solves and the small problems against
# IPOPT (docs/benchmarks_mpc.md). IPOPT, when found, comes through
# proxnlp_benchmark_common (PROXNLP_HAVE_IPOPT), and with it the HS71 TNLP
# of hs/ipopt_driver.
add_executable(mpc_benchmark
  mpc_benchmark.cc
  closed_loop_benchmark.cc
  dense_qp.cc
  small_problem_benchmark.cc)
target_link_libraries(mpc_benchmark PRIVATE proxnlp_benchmark_common)
if(IPOPT_FOUND)
  target_sources(mpc_benchmark PRIVATE
    dense_qp_ipopt.cc
    ${PROJECT_SOURCE_DIR}/benchmarks/hs/ipopt_driver.cc)
endif()
