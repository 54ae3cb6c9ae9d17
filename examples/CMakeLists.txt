# Each example is one file; ctest runs each with a small input.
foreach(example hello_constraint hs071 pose_graph_sphere)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${example}.cc)
    add_executable(${example} ${example}.cc)
    target_link_libraries(${example} PRIVATE proxnlp)
  endif()
endforeach()
