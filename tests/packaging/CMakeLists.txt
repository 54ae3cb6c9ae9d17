# A project outside proxnlp's build that uses the installed package the way a
# user would. Built and run by run_packaging_test.cmake.
cmake_minimum_required(VERSION 3.16)
project(proxnlp_consumer LANGUAGES CXX)

find_package(proxnlp CONFIG REQUIRED)

add_executable(proxnlp_consumer main.cc)
# C++17, include directories, Ceres and Eigen all come with the target.
target_link_libraries(proxnlp_consumer PRIVATE proxnlp::proxnlp)
