cmake_minimum_required(VERSION 3.18)
project(proxnlp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PROXNLP_BUILD_TESTS "Build the tests" ON)
option(PROXNLP_BUILD_EXAMPLES "Build the examples" ON)
option(PROXNLP_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(PROXNLP_SANITIZE
  "Build with AddressSanitizer and UndefinedBehaviorSanitizer (see scripts/test-sanitize)" OFF)

find_package(Ceres 2.1 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB PROXNLP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(proxnlp ${PROXNLP_SOURCES})
add_library(proxnlp::proxnlp ALIAS proxnlp)
target_compile_features(proxnlp PUBLIC cxx_std_17)
target_include_directories(proxnlp
  PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>
  PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(proxnlp PUBLIC Ceres::ceres Eigen3::Eigen)
# CHOLMOD (SuiteSparse) for the SPARSE_CHOLESKY linear solver. Debian puts
# its headers under include/suitesparse.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
target_include_directories(proxnlp PRIVATE ${CHOLMOD_INCLUDE_DIR})
# LAPACK and BLAS (the ones CHOLMOD uses) for the supernodal numeric
# factorisation in src/supernodal_cholesky.cc.
find_library(LAPACK_LIBRARY lapack REQUIRED)
find_library(BLAS_LIBRARY blas REQUIRED)
target_link_libraries(proxnlp PRIVATE ${CHOLMOD_LIBRARY} ${LAPACK_LIBRARY}
  ${BLAS_LIBRARY})
set_target_properties(proxnlp PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Sanitizers: every target linking proxnlp (tests, examples, benchmarks, the
# packaging consumer through the exported target) is instrumented too, since
# an instrumented library must be linked with the sanitizer runtimes. Any
# report aborts the program (-fno-sanitize-recover), so a test cannot pass
# with an undefined-behaviour warning in its log.
if(PROXNLP_SANITIZE)
  set(PROXNLP_SANITIZER_FLAGS
    -fsanitize=address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  target_compile_options(proxnlp PUBLIC ${PROXNLP_SANITIZER_FLAGS})
  # Eigen stops trusting malloc's 16-byte alignment under ASan and frees with
  # its own scheme, while the uninstrumented libceres allocates with plain
  # malloc: an Eigen matrix made inside Ceres and destroyed here (e.g.
  # ceres::GradientChecker::ProbeResults) would be freed wrongly. glibc and
  # ASan both align malloc to 16 bytes on x86-64, so keep Ceres's choice.
  target_compile_definitions(proxnlp PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
  target_link_options(proxnlp PUBLIC ${PROXNLP_SANITIZER_FLAGS})
endif()

if(PROXNLP_BUILD_TESTS OR PROXNLP_BUILD_EXAMPLES)
  enable_testing()
endif()

if(PROXNLP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB PROXNLP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_test.cc)
  foreach(test_source ${PROXNLP_TESTS})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source})
    target_link_libraries(${test_name} PRIVATE proxnlp GTest::gtest_main GTest::gmock)
    target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
      ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks ${CHOLMOD_INCLUDE_DIR})
    target_compile_definitions(${test_name} PRIVATE
      PROXNLP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
  endforeach()
  # The BAL reader is benchmark code; its test compiles it in.
  target_sources(bal_reader_test PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/bundle_adjustment/bal_reader.cc)
  # The tests `scripts/test-sanitize --ci-subset` builds and runs: the units
  # most exposed to memory and arithmetic errors. One target, so that make
  # builds them in parallel (CMake's top-level Makefile is .NOTPARALLEL
  # across targets named on the command line).
  add_custom_target(sanitize_ci_subset)
  add_dependencies(sanitize_ci_subset
    kkt_solver_test kkt_solver_base_test dense_ldlt_kkt_solver_test
    dense_ldlt_test all_finite_test
    sparse_ldlt_kkt_solver_test condensed_kkt_solver_test
    cholmod_cholesky_test iterative_refinement_test pivot_inertia_test
    constraint_set_test
    constraint_projector_test second_order_cone_set_test l1_penalty_set_test
    line_search_test line_search_interpolation_test block_sparse_pattern_test
    problem_test program_test misuse_test fault_injection_test
    infeasibility_test infeasibility_detector_test stress_test
    determinism_test preconditioned_gmres_test supernodal_cholesky_test)
endif()

if(PROXNLP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(PROXNLP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# --- Installation and the exported CMake package ------------------------------
# `find_package(proxnlp CONFIG)` then `target_link_libraries(app PRIVATE
# proxnlp::proxnlp)` from another project; tests/packaging checks that it works.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PROXNLP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/proxnlp)

set_target_properties(proxnlp PROPERTIES EXPORT_NAME proxnlp)
install(TARGETS proxnlp
  EXPORT proxnlpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Public headers only (include/proxnlp and include/proxnlp/internal); src/
# stays private.
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/proxnlp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(EXPORT proxnlpTargets
  NAMESPACE proxnlp::
  FILE proxnlpTargets.cmake
  DESTINATION ${PROXNLP_INSTALL_CMAKEDIR})

configure_package_config_file(
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/proxnlpConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/proxnlpConfig.cmake
  INSTALL_DESTINATION ${PROXNLP_INSTALL_CMAKEDIR})
# 0.x releases may break the API between minor versions.
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/proxnlpConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/proxnlpConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/proxnlpConfigVersion.cmake
  DESTINATION ${PROXNLP_INSTALL_CMAKEDIR})

# Packaging test: installs this build tree into a prefix inside the build
# directory, then configures, builds and runs tests/packaging against it.
if(PROXNLP_BUILD_TESTS)
  add_test(NAME packaging
    COMMAND ${CMAKE_COMMAND}
      -DPROXNLP_BINARY_DIR=${CMAKE_BINARY_DIR}
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/tests/packaging
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging_test
      -DCONFIG=$<CONFIG>
      -DGENERATOR=${CMAKE_GENERATOR}
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/packaging/run_packaging_test.cmake)
  # A high cost makes ctest -j start it first, alongside the unit tests,
  # instead of last on its own.
  set_tests_properties(packaging PROPERTIES TIMEOUT 600 COST 1000)
endif()
