add_executable(pose_graph_benchmark pose_graph_benchmark.cc g2o_reader.cc
  noisy_start.cc)
target_link_libraries(pose_graph_benchmark PRIVATE proxnlp_benchmark_common)
target_compile_definitions(pose_graph_benchmark PRIVATE
  PROXNLP_G2O_DIR="${PROJECT_SOURCE_DIR}/../shared/data/g2o")
