# Bundle adjustment: proxnlp vs ceres::Solve on synthetic BAL-shaped problems
# with a Huber loss (one translation unit: autodiff of one reprojection
# residual and one baseline constraint).
add_executable(bundle_adjustment_benchmark bundle_adjustment_benchmark.cc)
target_link_libraries(bundle_adjustment_benchmark PRIVATE proxnlp gflags)
