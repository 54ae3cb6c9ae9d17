# Bundle adjustment: proxnlp vs ceres::Solve on synthetic BAL-shaped problems
# (or a BAL file) with a Huber loss, unconstrained and with rig, plane and
# height constraints; each solve in a forked child for its peak memory.
add_executable(bundle_adjustment_benchmark bundle_adjustment_benchmark.cc
  bal_reader.cc)
target_link_libraries(bundle_adjustment_benchmark PRIVATE
  proxnlp_benchmark_common)
