# The interpreter's rooms, lowest first. Each room is one library that sees
# only the rooms it links (cmake/clyde_room.cmake); docs/architecture.md
# draws the map.
set(I interpreter)

# Messages: suggestions for misspelt names, lists, numbers as text.
clyde_room(clyde_text ${I}/text SOURCES text/suggest.cpp text/number_format.cpp
           text/terminal_markdown.cpp PRIVATE clyde_lang)

# The native-block interface: all that blocks/ may see of the interpreter.
clyde_room(clyde_system ${I}/system
           SOURCES system/block.cpp system/block_registry.cpp system/parameter_range.cpp
                   system/block_doc.cpp system/doc_tables.cpp system/tool_registry.cpp
           PUBLIC Eigen3::Eigen PRIVATE clyde_text)

# Expression semantics: the tape's operations, the built-in functions, and
# constant evaluation of expressions (the same arithmetic as the tape).
clyde_room(clyde_ops ${I}/ops SOURCES ops/ops.cpp ops/builtins.cpp ops/const_eval.cpp
           PUBLIC clyde_lang PRIVATE clyde_text)

# Parsed systems -> checked systems: names, roles, sections, loops within a system.
clyde_room(clyde_check ${I}/check SOURCES check/variable_role.cpp check/checked_system.cpp
           PUBLIC clyde_lang clyde_ops clyde_system PRIVATE clyde_text)

# Native code for tapes: LLVM compiles a tape that has run often enough. LLVM
# is in a module of its own, loaded by the first compilation, so a process
# that compiles nothing does not map LLVM's 100 MB library (about 20 ms).
find_path(CLYDE_LLVM_INCLUDE llvm-c/LLJIT.h PATHS /usr/lib/llvm-14/include NO_DEFAULT_PATH)
find_library(CLYDE_LLVM_LIBRARY NAMES LLVM-14 PATHS /usr/lib/llvm-14/lib NO_DEFAULT_PATH)
clyde_room(clyde_jit ${I}/jit SOURCES jit/native_code.cpp PUBLIC clyde_ops PRIVATE ${CMAKE_DL_LIBS})
if(CLYDE_LLVM_INCLUDE AND CLYDE_LLVM_LIBRARY)
  add_library(clyde_jit_llvm MODULE jit/llvm_module.cpp)
  target_include_directories(clyde_jit_llvm SYSTEM PRIVATE ${CLYDE_LLVM_INCLUDE})
  target_include_directories(clyde_jit_llvm PRIVATE
                             $<TARGET_PROPERTY:clyde_jit,INTERFACE_INCLUDE_DIRECTORIES>
                             $<TARGET_PROPERTY:clyde_ops,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(clyde_jit_llvm PRIVATE ${CLYDE_LLVM_LIBRARY})
  set_target_properties(clyde_jit_llvm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  add_dependencies(clyde_jit clyde_jit_llvm)
  target_compile_definitions(clyde_jit PRIVATE CLYDE_JIT_MODULE="$<TARGET_FILE:clyde_jit_llvm>")
else()
  message(STATUS "LLVM 14 (llvm-14-dev) not found: tapes are only interpreted")
  target_compile_definitions(clyde_jit PRIVATE CLYDE_JIT_MODULE="")
endif()

# Checked systems -> one model: wiring, global sorting, tapes.
clyde_room(clyde_compile ${I}/compile
           SOURCES compile/tape.cpp compile/compiler.cpp compile/sorter.cpp compile/model.cpp
                   compile/model_builder.cpp compile/slots.cpp compile/statements.cpp
                   compile/wiring.cpp compile/inputs.cpp compile/schedule.cpp
                   compile/rhs_marking.cpp compile/tapes.cpp compile/whens.cpp
                   compile/model_io.cpp compile/dual_tape.cpp compile/block_events.cpp
                   compile/model_clone.cpp
           PUBLIC clyde_check clyde_ops clyde_system clyde_jit PRIVATE clyde_text)

# ODE solvers behind one interface: SUNDIALS (CVODES, ARKODE), fixed-step RK;
# CVODES' forward sensitivities.
# Nothing of ours; SUNDIALS' headers stay inside the room.
clyde_room(clyde_solvers ${I}/solvers
           SOURCES solvers/integrator.cpp solvers/sundials_integrator.cpp
                   solvers/cvode_integrator.cpp solvers/arkode_integrator.cpp
                   solvers/eigen_dense_solver.cpp solvers/second_order_lu.cpp
                   solvers/cvodes_sensitivity.cpp
           PUBLIC Eigen3::Eigen PRIVATE sundials_serial clyde_text)

# A model run over time: the simulator, discrete events, results.
clyde_room(clyde_run ${I}/run SOURCES run/simulator.cpp run/results.cpp run/non_finite.cpp run/jacobian.cpp
                   run/tape_jacobian.cpp run/model_ode.cpp run/block_events.cpp run/sweep.cpp
                   run/sensitivity_check.cpp run/sensitivity_rhs.cpp run/sensitivity_run.cpp
           PUBLIC clyde_compile clyde_solvers clyde_lang clyde_text)

# Analysis of results and models: the dominant frequency of a signal, and
# linear analysis (linearisation, poles, zeros, frequency and time responses).
clyde_room(clyde_analysis ${I}/analysis
           SOURCES analysis/frequency.cpp analysis/complex_list.cpp analysis/poles.cpp
                   analysis/zeros.cpp analysis/bode.cpp analysis/time_response.cpp
                   analysis/linearise.cpp analysis/response_results.cpp
           PUBLIC clyde_run Eigen3::Eigen PRIVATE clyde_text)

# Identification from sampled data: state-variable filters, least squares
# by column-pivoting QR, the model structures (the DC motor of thesis ch. 6).
clyde_room(clyde_ident ${I}/ident
           SOURCES ident/state_variable_filter.cpp ident/least_squares.cpp
                   ident/dcmotor_structure.cpp ident/fit_results.cpp
                   ident/dcmotor_simulation.cpp ident/output_error.cpp
           PUBLIC clyde_run Eigen3::Eigen PRIVATE clyde_analysis clyde_text)

# The operating system: child processes, temporary files.
clyde_room(clyde_os ${I}/os SOURCES os/child_process.cpp os/temp_file.cpp)

# Figures and gnuplot.
clyde_room(clyde_plot ${I}/plot SOURCES plot/gnuplot.cpp plot/gnuplot_script.cpp plot/panel_layout.cpp
           plot/plot_state.cpp
           PUBLIC clyde_run PRIVATE clyde_os clyde_text)

# `help` prints docs/commands.md's sections: the file is compiled in.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/commands.md)
file(READ ${PROJECT_SOURCE_DIR}/docs/commands.md CLYDE_COMMANDS_MD)
configure_file(session/help_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/help_text_data.cpp @ONLY)

# The session: loaded systems, settings, runs, macros, and the commands.
clyde_room(clyde_session ${I}/session
           SOURCES session/session.cpp session/control_flow.cpp session/macros.cpp
                   session/command_table.cpp session/command_runner.cpp session/search_path.cpp
                   session/commands/system_commands.cpp session/commands/setting_commands.cpp
                   session/commands/parameter_files.cpp session/commands/run_commands.cpp
                   session/commands/result_commands.cpp session/commands/plot_commands.cpp
                   session/commands/macro_commands.cpp session/commands/help_commands.cpp
                   session/commands/analysis_commands.cpp session/commands/ident_commands.cpp
                   session/commands/ident_oe_commands.cpp
                   session/commands/dyngen_commands.cpp session/commands/sweep_commands.cpp
                   session/sweep.cpp session/session_clone.cpp
                   session/help_text.cpp session/progress_bar.cpp
                   ${CMAKE_CURRENT_BINARY_DIR}/help_text_data.cpp
           PUBLIC clyde_run clyde_plot clyde_lang
           PRIVATE clyde_analysis clyde_ident clyde_text)

# The prompt: line editing (libedit, BSD licence), completion.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
clyde_room(clyde_repl ${I}/repl SOURCES repl/line_reader.cpp repl/completion.cpp
           PUBLIC clyde_session PRIVATE PkgConfig::LIBEDIT)

add_executable(clyde repl/main.cpp)
target_link_libraries(clyde PRIVATE clyde_repl clyde_blocks)
target_compile_definitions(clyde PRIVATE CLYDE_VERSION="${PROJECT_VERSION}")
# build/clyde, where scripts/clyde and the documentation expect it.
set_target_properties(clyde PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
