# Out-of-tree example: a downstream project that uses the installed package exactly as a user would.
cmake_minimum_required(VERSION 3.16)
project(ompl_portfolio_drop_in LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_portfolio REQUIRED)
add_executable(drop_in main.cpp)
target_link_libraries(drop_in PRIVATE ompl_portfolio::ompl_portfolio)
