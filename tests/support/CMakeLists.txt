# clyde_test_support: physics oracles shared by tests and benchmarks (the
# thesis three-link arm by Newton-Euler and by the repaired listing).
add_library(clyde_test_support STATIC three_link.cpp)
target_link_libraries(clyde_test_support PUBLIC clyde_test_tree)
target_link_libraries(clyde_test_support PUBLIC Eigen3::Eigen)
