# Packaging test, run by ctest as `cmake -P` (see the top-level CMakeLists.txt):
#
#   1. installs the proxnlp build tree into ${WORK_DIR}/prefix,
#   2. configures tests/packaging against that prefix only,
#   3. builds it and runs the consumer, which must exit with 0.
#
# Inputs (-D): PROXNLP_BINARY_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, and
# optionally CONFIG, GENERATOR and CXX_COMPILER to match the main build.

foreach(var PROXNLP_BINARY_DIR CONSUMER_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_packaging_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer)

# Runs a command, failing the test with its output if it fails.
function(run_step name)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE result
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "packaging test: ${name} failed (${result}):\n${output}")
  endif()
  message(STATUS "packaging test: ${name}: ok")
endfunction()

# Start from nothing, so that files left by an older install cannot make the
# test pass.
file(REMOVE_RECURSE ${prefix} ${consumer_build})

run_step("install"
  ${CMAKE_COMMAND} --install ${PROXNLP_BINARY_DIR} --prefix ${prefix}
    --config ${CONFIG})

set(configure_args
  -S ${CONSUMER_SOURCE_DIR} -B ${consumer_build}
  -DCMAKE_BUILD_TYPE=${CONFIG}
  -DCMAKE_PREFIX_PATH=${prefix}
  # Only the install prefix may provide proxnlp: not the user package
  # registry, which could point back at a build tree.
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
if(GENERATOR)
  list(APPEND configure_args -G ${GENERATOR})
endif()
if(CXX_COMPILER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run_step("configure consumer" ${CMAKE_COMMAND} ${configure_args})

# The package must have come from the prefix just installed.
file(STRINGS ${consumer_build}/CMakeCache.txt proxnlp_dir_line
  REGEX "^proxnlp_DIR:")
string(REGEX REPLACE "^proxnlp_DIR:[A-Z]+=" "" proxnlp_dir
  "${proxnlp_dir_line}")
get_filename_component(real_prefix ${prefix} REALPATH)
get_filename_component(real_proxnlp_dir "${proxnlp_dir}" REALPATH)
string(FIND "${real_proxnlp_dir}" "${real_prefix}/" position)
if(NOT position EQUAL 0)
  message(FATAL_ERROR "packaging test: proxnlp was found in "
    "'${proxnlp_dir}', not under the install prefix '${prefix}'")
endif()

run_step("build consumer"
  ${CMAKE_COMMAND} --build ${consumer_build} --config ${CONFIG})

set(consumer ${consumer_build}/proxnlp_consumer)
if(NOT EXISTS ${consumer} AND EXISTS ${consumer_build}/${CONFIG}/proxnlp_consumer)
  set(consumer ${consumer_build}/${CONFIG}/proxnlp_consumer)
endif()
execute_process(COMMAND ${consumer}
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)
message("${output}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "packaging test: the consumer failed (${result})")
endif()
message(STATUS "packaging test: consumer: ok")
