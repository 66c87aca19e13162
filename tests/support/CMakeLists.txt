# clyde_test_support: physics oracles shared by tests and benchmarks (the
# thesis three-link arm by Newton-Euler and by the repaired listing).
add_library(clyde_test_support STATIC three_link.cpp)
target_include_directories(clyde_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clyde_test_support PUBLIC Eigen3::Eigen)
