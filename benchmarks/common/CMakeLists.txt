# Shared pieces of the scale benchmarks: the forked peak-memory runner and,
# when pkg-config finds IPOPT, the IPOPT least-squares TNLP.
find_package(gflags REQUIRED)
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
endif()

add_library(proxnlp_benchmark_common STATIC forked_run.cc timed_solve.cc)
target_include_directories(proxnlp_benchmark_common PUBLIC
  ${PROJECT_SOURCE_DIR}/benchmarks)
target_link_libraries(proxnlp_benchmark_common PUBLIC proxnlp gflags)

if(IPOPT_FOUND)
  target_sources(proxnlp_benchmark_common PRIVATE ipopt_least_squares.cc)
  target_link_libraries(proxnlp_benchmark_common PUBLIC PkgConfig::IPOPT)
  target_compile_definitions(proxnlp_benchmark_common PUBLIC
    PROXNLP_HAVE_IPOPT)
  message(STATUS "Benchmarks: IPOPT ${IPOPT_VERSION} found")
else()
  message(STATUS "Benchmarks: IPOPT not found, comparisons with IPOPT off")
endif()
