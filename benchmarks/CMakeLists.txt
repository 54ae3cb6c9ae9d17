# Benchmark programs (not tests): build with -DPROXNLP_BUILD_BENCHMARKS=ON.
find_package(benchmark REQUIRED)
find_package(gflags REQUIRED)

add_executable(hs71_benchmark hs71_benchmark.cc)
target_link_libraries(hs71_benchmark PRIVATE proxnlp benchmark::benchmark)

# hs_runner: proxnlp vs IPOPT on Hock–Schittkowski (docs/benchmarks.md). IPOPT
# is needed by this program only, never by the library or the tests, so it is
# built only when pkg-config finds IPOPT. The solves are split over one
# translation unit per problem file and solver to bound compile time and
# memory (nested jets).
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
endif()
if(IPOPT_FOUND)
  # kRunUnitParts (hs_runs.h) translation units per problem file and solver.
  set(hs_run_units)
  foreach(solver proxnlp ipopt)
    string(SUBSTRING ${solver} 0 1 initial)
    string(TOUPPER ${initial} initial)
    string(SUBSTRING ${solver} 1 -1 rest)
    set(SOLVER_HEADER ${solver})
    set(SOLVER_NAME ${initial}${rest})
    foreach(RANGE 001_045 046_085 086_119)
      foreach(PART 0 1)
        set(unit ${CMAKE_CURRENT_BINARY_DIR}/hs_runs_${solver}_${RANGE}_${PART}.cc)
        configure_file(hs/hs_runs_unit.cc.in ${unit} @ONLY)
        list(APPEND hs_run_units ${unit})
      endforeach()
    endforeach()
  endforeach()
  add_executable(hs_runner hs/hs_runner.cc hs/ipopt_driver.cc ${hs_run_units})
  target_include_directories(hs_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(hs_runner PRIVATE proxnlp PkgConfig::IPOPT gflags)
  target_compile_definitions(hs_runner PRIVATE
    PROXNLP_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
else()
  message(STATUS "IPOPT not found by pkg-config: hs_runner is not built")
endif()

# mgh_runner: proxnlp vs ceres::Solve on the bound-constrained
# Moré–Garbow–Hillstrom problems (Ceres only).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mgh/mgh_runner.cc)
  add_executable(mgh_runner mgh/mgh_runner.cc)
  target_include_directories(mgh_runner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(mgh_runner PRIVATE proxnlp gflags)
endif()

# Scale benchmarks (pose graphs, trajectory optimisation, bundle adjustment):
# plain programs with gflags, compared against Ceres and, when found, IPOPT.
add_subdirectory(common)
add_subdirectory(pose_graph)
add_subdirectory(trajectory)
add_subdirectory(bundle_adjustment)
# Real-time re-solves: the unicycle MPC in closed loop, and HS71 and a dense
# QP against IPOPT.
add_subdirectory(mpc)
