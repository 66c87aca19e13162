# clyde_blocks_arm: rigid-arm dynamics over Denavit-Hartenberg chains (Newton-
# Euler, CRBA, ABA), arm tables and the thesis arm. Depends on nothing of ours.
add_library(clyde_blocks_arm STATIC
  arm/chain.cpp
  arm/dynamics.cpp
  arm/dh_table.cpp
  arm/thesis.cpp
)
target_include_directories(clyde_blocks_arm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clyde_blocks_arm PUBLIC Eigen3::Eigen)

# clyde_blocks: the native blocks (arm, mq3, springbeam) and their
# registration; they see only the interpreter's block interface.
add_library(clyde_blocks STATIC
  arm_block.cpp
  mq3_block.cpp
  spring_beam.cpp
  registry.cpp
)
target_include_directories(clyde_blocks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clyde_blocks PUBLIC clyde_blocks_arm clyde_block_api)
