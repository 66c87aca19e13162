# clyde_blocks_arm: rigid-arm dynamics over Denavit-Hartenberg chains (Newton-
# Euler, CRBA, ABA, their exact Jacobians), arm tables and the thesis arm.
# Sees the number formatter and the dual numbers (interpreter/ops/dual.hpp,
# header only) privately.
clyde_room(clyde_blocks_arm blocks/arm
  SOURCES arm/chain.cpp arm/dynamics.cpp arm/dynamics_jacobian.cpp arm/table_lines.cpp
          arm/dh_table.cpp arm/thesis.cpp
  PUBLIC Eigen3::Eigen PRIVATE clyde_text clyde_ops)

# clyde_blocks_beam: thesis chapter 4's one-link flexible arm (beam_exact,
# beam_modal, beam_ritz, beam_springs), the beam math they share and the
# spring chain that springbeam shares; sees the arm room, the block
# interface, the number formatter and the dual numbers (interpreter/ops/
# dual.hpp, header only: the blocks' exact Jacobians).
clyde_room(clyde_blocks_beam blocks/beam
  SOURCES beam/block_arguments.cpp beam/spring_chain.cpp beam/ritz_model.cpp beam/beam_ritz.cpp
          beam/beam_springs.cpp
          beam/frequency_equations.cpp beam/cantilever_modes.cpp beam/exact_response.cpp
          beam/exact_analysis.cpp beam/off_axis_zeros.cpp beam/beam_block_base.cpp
          beam/beam_exact_block.cpp beam/beam_modal_block.cpp
  PUBLIC clyde_blocks_arm clyde_system Eigen3::Eigen Boost::headers PRIVATE clyde_text clyde_ops)

# clyde_blocks_linear: linear blocks written by their transfer function or
# state-space matrices (tf, ss).
clyde_room(clyde_blocks_linear blocks/linear
  SOURCES linear/state_space_block.cpp linear/matrix_text.cpp linear/transfer_function.cpp
          linear/state_space.cpp
  PUBLIC clyde_system Eigen3::Eigen)

# clyde_blocks_motor: thesis chapter 6's DC motor with Coulomb friction and
# real sticking (dcmotor), on the block interface's events.
clyde_room(clyde_blocks_motor blocks/motor
  SOURCES motor/dc_motor.cpp
  PUBLIC clyde_system)

# clyde_blocks_sources: signal sources (step, ramp, sine, square, pulse, prbs, noise,
# table), the maximal-length LFSR behind prbs, and the CSV reading and sample
# holds that table shares with import.
clyde_room(clyde_blocks_sources blocks/sources
  SOURCES sources/edges.cpp sources/lfsr.cpp sources/csv_columns.cpp sources/sample_hold.cpp
          sources/step.cpp sources/ramp.cpp sources/sine.cpp sources/square.cpp sources/pulse.cpp
          sources/prbs.cpp sources/noise.cpp sources/table.cpp
  PUBLIC clyde_system PRIVATE clyde_text)

# clyde_blocks_control: sampled controllers (pid, and dsc1, the Quin DSC-1 of
# thesis chapter 6).
clyde_room(clyde_blocks_control blocks/control
  SOURCES control/pid_block.cpp control/dsc1.cpp
  PUBLIC clyde_system PRIVATE clyde_text)

# clyde_blocks_dyngen: symbolic arm dynamics with GiNaC (issue 12): symbolic
# arm tables, Newton-Euler and Lagrange-Euler derivations, the multiple-angle
# form and the writers; it shares the arm room's table grammar
# (blocks/arm/table_expression.hpp). GiNaC is included here and nowhere else; few
# translation units, since its headers are heavy.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
clyde_room(clyde_blocks_dyngen blocks/arm/symbolic
  SOURCES arm/symbolic/symbolic_table.cpp arm/symbolic/derive.cpp arm/symbolic/trig_form.cpp
          arm/symbolic/coefficient_factor.cpp arm/symbolic/multiple_angles.cpp arm/symbolic/sparse_poly.cpp
          arm/symbolic/emit.cpp arm/symbolic/emit_cpp.cpp arm/symbolic/ritz_derive.cpp
          arm/symbolic/ritz_emit.cpp
          arm/symbolic/dyngen_tool.cpp
  PUBLIC PkgConfig::GINAC clyde_blocks_arm clyde_system)

# clyde_blocks: the native blocks (arm, mq3, springbeam, import, tf, ss, the
# beams, dcmotor, the sources, the controllers) and their registration; they
# see only the interpreter's block interface.
clyde_room(clyde_blocks blocks
  SOURCES arm_block.cpp mq3_block.cpp spring_beam.cpp import_block.cpp registry.cpp
  PUBLIC clyde_blocks_arm clyde_blocks_beam clyde_blocks_linear clyde_blocks_motor
         clyde_blocks_sources clyde_blocks_control clyde_blocks_dyngen clyde_system)

# update_block_tables docs/blocks.md: regenerates the doc's block tables from
# the declarations (build/update_block_tables, beside build/clyde).
add_executable(update_block_tables update_block_tables.cpp)
target_link_libraries(update_block_tables PRIVATE clyde_blocks)
set_target_properties(update_block_tables PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
