# clyde_blocks_arm: rigid-arm dynamics over Denavit-Hartenberg chains (Newton-
# Euler, CRBA, ABA), arm tables and the thesis arm. Depends on nothing of ours.
clyde_room(clyde_blocks_arm blocks/arm
  SOURCES arm/chain.cpp arm/dynamics.cpp arm/dh_table.cpp arm/thesis.cpp
  PUBLIC Eigen3::Eigen PRIVATE clyde_text)

# clyde_blocks_linear: linear blocks written by their transfer function or
# state-space matrices (tf, ss).
clyde_room(clyde_blocks_linear blocks/linear
  SOURCES linear/state_space_block.cpp linear/matrix_text.cpp linear/transfer_function.cpp
          linear/state_space.cpp
  PUBLIC clyde_system Eigen3::Eigen)

# clyde_blocks: the native blocks (arm, mq3, springbeam, import, tf, ss) and their
# registration; they see only the interpreter's block interface.
clyde_room(clyde_blocks blocks
  SOURCES arm_block.cpp mq3_block.cpp spring_beam.cpp import_block.cpp registry.cpp
  PUBLIC clyde_blocks_arm clyde_blocks_linear clyde_system)

# update_block_tables docs/blocks.md: regenerates the doc's block tables from
# the declarations (build/update_block_tables, beside build/clyde).
add_executable(update_block_tables update_block_tables.cpp)
target_link_libraries(update_block_tables PRIVATE clyde_blocks)
set_target_properties(update_block_tables PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
