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

# The legged-robot examples of the paper (issue 5): one file each, sharing the
# forward kinematics of kinematic_tree.h; ctest runs each in its documented
# setting (a few seconds), without plots.
find_package(gflags REQUIRED)
foreach(example humanoid_pose quadruped_contact)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cc)
    add_executable(${example} ${example}.cc)
    target_link_libraries(${example} PRIVATE proxnlp gflags)
    add_test(NAME example_${example} COMMAND ${example})
  endif()
endforeach()
# On slippery ground (mu = 0.2) two friction cones are active at the solution
# and the solve needs ~320 iterations (see docs/example_quadruped_contact.md).
if(TARGET quadruped_contact)
  add_test(NAME example_quadruped_contact_slippery
    COMMAND quadruped_contact --friction=0.2 --max_num_iterations=1000)
endif()
