# blocks/beam: the flexible one-link arm of thesis chapter 4 (and the spring
# chain chapter 5's springbeam shares). Its files compile into clyde_blocks,
# whose room (blocks/) they belong to: beam_springs and springbeam build on
# the arm room like the other blocks.
target_sources(clyde_blocks PRIVATE
  block_arguments.cpp
  spring_chain.cpp
  ritz_model.cpp beam_ritz.cpp
  beam_springs.cpp)
