# Each example is one file; ctest runs each with a small input (or its
# documented setting when that takes well under a second). The robotics
# examples share plotting.h (and, for the legged robots, kinematic_tree.h);
# scripts/example-plots runs them with --plot_dir to draw their pictures.
find_package(gflags REQUIRED)

foreach(example hello_constraint hs071)
  add_executable(${example} ${example}.cc)
  target_link_libraries(${example} PRIVATE proxnlp)
  add_test(NAME example_${example} COMMAND ${example})
endforeach()

foreach(example pose_graph_sphere se2_barycenter double_pendulum ur10_reach
                humanoid_pose quadruped_contact mpc_unicycle
                bundle_adjustment_rig)
  add_executable(${example} ${example}.cc)
  target_link_libraries(${example} PRIVATE proxnlp gflags)
endforeach()
# double_pendulum reuses the swing-up model of the trajectory benchmark.
target_include_directories(double_pendulum PRIVATE
  ${PROJECT_SOURCE_DIR}/benchmarks)
# mpc_unicycle reuses the model and the problem of the MPC benchmark
# (benchmarks/mpc/unicycle_model.h, unicycle_mpc_problem.h).
target_include_directories(mpc_unicycle PRIVATE
  ${PROJECT_SOURCE_DIR}/benchmarks)

# pose_graph_sphere: a synthetic graph of 300 poses (the default has 1000).
add_test(NAME example_pose_graph_sphere
  COMMAND pose_graph_sphere --max_poses=300)
# The same on the first 300 poses of the real sphere2500 dataset, when the
# shared datasets sit beside the repository (as ../shared/data/g2o).
set(PROXNLP_G2O_DIR ${PROJECT_SOURCE_DIR}/../shared/data/g2o)
if(EXISTS ${PROXNLP_G2O_DIR}/sphere2500.g2o)
  add_test(NAME example_pose_graph_sphere_g2o
    COMMAND pose_graph_sphere --g2o=${PROXNLP_G2O_DIR}/sphere2500.g2o
            --max_poses=300)
endif()

# The paper's examples, in their documented settings (N = 60 knots for the
# swing-up), except the UR10 reach: a coarse trajectory of 15 intervals
# instead of the documented 60.
add_test(NAME example_se2_barycenter COMMAND se2_barycenter)
add_test(NAME example_double_pendulum COMMAND double_pendulum)
add_test(NAME example_ur10_reach COMMAND ur10_reach --num_intervals=15)
add_test(NAME example_humanoid_pose COMMAND humanoid_pose)
add_test(NAME example_quadruped_contact COMMAND quadruped_contact)
# On slippery ground (friction 0.2) two friction cones are active at the
# solution and the solve needs some 300 iterations
# (docs/example_quadruped_contact.md): a regression case for the solver.
add_test(NAME example_quadruped_contact_slippery
  COMMAND quadruped_contact --friction=0.2 --max_num_iterations=1000)

# The unicycle MPC: 100 warm-started re-solves in closed loop, checked
# (docs/example_mpc_unicycle.md).
add_test(NAME example_mpc_unicycle COMMAND mpc_unicycle --quiet)

# The stereo-rig bundle adjustment on a short sequence (12 frames, 400
# points; the page uses 20 frames and 800 points), checked against
# its ground truth (docs/example_bundle_adjustment_rig.md).
add_test(NAME example_bundle_adjustment_rig
  COMMAND bundle_adjustment_rig --num_frames=12 --num_points=400)
