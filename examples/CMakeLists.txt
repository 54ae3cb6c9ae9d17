# Each example is one file; ctest runs each with a small input.
foreach(example hello_constraint hs071 pose_graph_sphere)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cc)
    add_executable(${example} ${example}.cc)
    target_link_libraries(${example} PRIVATE proxnlp)
  endif()
endforeach()

add_test(NAME example_hello_constraint COMMAND hello_constraint)
add_test(NAME example_hs071 COMMAND hs071)

# pose_graph_sphere: gflags for its command line; ctest runs a small synthetic
# graph (the default graph has 1000 poses).
if(TARGET pose_graph_sphere)
  find_package(gflags REQUIRED)
  target_link_libraries(pose_graph_sphere PRIVATE gflags)
  add_test(NAME example_pose_graph_sphere
    COMMAND pose_graph_sphere --max_poses=300)
endif()

# The same example on the first 300 poses of the real sphere2500 dataset, when
# the shared datasets sit beside the repository (as ../shared/data/g2o).
set(PROXNLP_G2O_DIR ${PROJECT_SOURCE_DIR}/../shared/data/g2o)
if(TARGET pose_graph_sphere AND EXISTS ${PROXNLP_G2O_DIR}/sphere2500.g2o)
  add_test(NAME example_pose_graph_sphere_g2o
    COMMAND pose_graph_sphere --g2o=${PROXNLP_G2O_DIR}/sphere2500.g2o
            --max_poses=300)
endif()

# double_pendulum: the swing-up model of the trajectory benchmark (its
# headers in benchmarks/trajectory/), solved to the paper's tolerance with
# the Gauss–Newton Hessian; ctest runs the documented setting (N = 60), a
# solve of a few hundredths of a second.
find_package(gflags REQUIRED)
add_executable(double_pendulum double_pendulum.cc)
target_include_directories(double_pendulum PRIVATE
  ${PROJECT_SOURCE_DIR}/benchmarks)
target_link_libraries(double_pendulum PRIVATE proxnlp gflags)
add_test(NAME example_double_pendulum COMMAND double_pendulum)

# se2_barycenter: three poses on proxnlp::SE2Manifold, free and in a disc.
add_executable(se2_barycenter se2_barycenter.cc)
target_link_libraries(se2_barycenter PRIVATE proxnlp gflags)
add_test(NAME example_se2_barycenter COMMAND se2_barycenter)

# ur10_reach: a UR10-like arm reaching waypoints around cylinders (paper
# fig. 3); ctest runs a coarse trajectory (the documented setting of
# scripts/example-plots has 60 intervals).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ur10_reach.cc)
  find_package(gflags REQUIRED)
  add_executable(ur10_reach ur10_reach.cc)
  target_link_libraries(ur10_reach PRIVATE proxnlp gflags)
  add_test(NAME example_ur10_reach COMMAND ur10_reach --num_intervals=15)
endif()
