# Unit tests (GoogleTest, one executable per folder of the code under test),
# end-to-end script tests through the clyde binary, benchmarks and fuzzers.
find_package(GTest REQUIRED)
# Test code includes its own helpers as "tests/...": a view of this folder
# (the project root itself is on no include path).
clyde_room(clyde_test_tree tests)
add_subdirectory(support)
include(GoogleTest)

# Each folder's *_test.cpp files form one test executable, NAME_tests.
function(clyde_test_folder name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/support/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name}_tests ${sources})
  target_link_libraries(${name}_tests PRIVATE ${ARGN} clyde_test_tree GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name}_tests PRIVATE
    CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${name})
endfunction()

# The tests mirror the rooms of the code (docs/architecture.md).
clyde_test_folder(lang lang clyde_lang)
clyde_test_folder(text interpreter/text clyde_text)
clyde_test_folder(system interpreter/system clyde_session)
clyde_test_folder(check interpreter/check clyde_session)
clyde_test_folder(compile interpreter/compile clyde_session)
clyde_test_folder(jit interpreter/jit clyde_session clyde_blocks)
clyde_test_folder(solvers interpreter/solvers clyde_solvers sundials_serial)
clyde_test_folder(run interpreter/run clyde_session clyde_blocks)
clyde_test_folder(plot interpreter/plot clyde_plot)
clyde_test_folder(analysis interpreter/analysis clyde_session clyde_analysis clyde_blocks)
clyde_test_folder(session interpreter/session clyde_session clyde_blocks)
clyde_test_folder(ident interpreter/ident clyde_ident clyde_session clyde_blocks)
clyde_test_folder(model model clyde_test_support)
clyde_test_folder(thesis thesis clyde_session clyde_analysis clyde_blocks clyde_test_support)

# End-to-end: every case in e2e/cases with a golden file runs through the
# clyde binary.
add_executable(golden_runner e2e/golden_runner.cpp)
file(GLOB e2e_goldens CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cases/*.golden)
foreach(golden IN LISTS e2e_goldens)
  get_filename_component(name ${golden} NAME_WE)
  add_test(NAME e2e.${name}
           COMMAND golden_runner $<TARGET_FILE:clyde> ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cases ${name})
  set_tests_properties(e2e.${name} PROPERTIES LABELS e2e)
  # Again with every tape compiled by the JIT at its first run: the same
  # golden output, bit for bit.
  add_test(NAME e2e_jit.${name}
           COMMAND golden_runner $<TARGET_FILE:clyde> ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cases ${name})
  set_tests_properties(e2e_jit.${name} PROPERTIES LABELS e2e ENVIRONMENT CLYDE_JIT=now)
endforeach()
# Linear analysis against scipy.signal (Debian's python3-scipy); skipped
# with a message when scipy cannot be imported.
add_test(NAME scipy.linear_analysis
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scipy/check_against_scipy.py
                 $<TARGET_FILE:clyde> ${CMAKE_CURRENT_SOURCE_DIR}/scipy)
set_tests_properties(scipy.linear_analysis PROPERTIES LABELS e2e SKIP_RETURN_CODE 77)
# Every example in docs/*.md runs as a test.
add_executable(doc_runner e2e/doc_runner.cpp)
file(GLOB docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(doc IN LISTS docs)
  get_filename_component(name ${doc} NAME_WE)
  file(STRINGS ${doc} has_examples REGEX "^```session")
  if(has_examples)
    add_test(NAME doc.${name} COMMAND doc_runner $<TARGET_FILE:clyde> ${doc})
    set_tests_properties(doc.${name} PROPERTIES LABELS doc)
  endif()
endforeach()
if(TARGET thesis_tests)
  target_compile_definitions(thesis_tests PRIVATE CLYDE_BINARY="$<TARGET_FILE:clyde>")
  add_dependencies(thesis_tests clyde)
endif()

if(CLYDE_BENCH)
  find_package(benchmark REQUIRED)
  # dyngen's system for the chapter 3 figures (scripts/thesis/three_link_sym.dh,
  # `motion`), written at build time by the clyde binary for three_link_bench.
  set(dyngen_systems_dir ${CMAKE_CURRENT_BINARY_DIR}/dyngen_systems)
  add_custom_command(OUTPUT ${dyngen_systems_dir}/ThreeLinkGen.t
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dyngen_systems_dir}
    COMMAND $<TARGET_FILE:clyde> dyngen ${PROJECT_SOURCE_DIR}/scripts/thesis/three_link_sym.dh
            motion ${dyngen_systems_dir}/ThreeLinkGen.t
    DEPENDS clyde ${PROJECT_SOURCE_DIR}/scripts/thesis/three_link_sym.dh
    COMMENT "dyngen scripts/thesis/three_link_sym.dh motion"
    VERBATIM)
  add_custom_target(dyngen_systems DEPENDS ${dyngen_systems_dir}/ThreeLinkGen.t)
  add_executable(three_link_bench bench/three_link_bench.cpp)
  target_link_libraries(three_link_bench PRIVATE clyde_session clyde_test_support benchmark::benchmark)
  target_compile_definitions(three_link_bench PRIVATE CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             CLYDE_DYNGEN_SYSTEMS="${dyngen_systems_dir}")
  add_dependencies(three_link_bench dyngen_systems)
  # A short run in the test suite keeps the benchmark working; the figures
  # come from running it alone.
  add_test(NAME bench.three_link COMMAND three_link_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.three_link PROPERTIES LABELS bench)
  # dyngen's generation time and expression size, NE against LE, 2..6 links.
  add_executable(dyngen_bench bench/dyngen_bench.cpp)
  target_link_libraries(dyngen_bench PRIVATE clyde_blocks_dyngen benchmark::benchmark)
  target_compile_definitions(dyngen_bench PRIVATE CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # dyngen ritz N's generation time and expression size, n = 2..8.
  add_executable(ritz_bench bench/ritz_bench.cpp)
  target_link_libraries(ritz_bench PRIVATE clyde_blocks_dyngen benchmark::benchmark)
  add_test(NAME bench.ritz COMMAND ritz_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.ritz PROPERTIES LABELS bench)
  # dyngen against SymPy's KanesMethod on the same arms, 2..6 links
  # (docs/reproduction.md's table) (Debian's python3-sympy; skipped with a
  # message without it): times, ratios, and SymPy's M and Q against
  # dyngen's at a random state. 120 s a size for SymPy; fails when dyngen is
  # less than 10 times faster than SymPy's raw (unexpanded) derivation, or
  # when the numbers disagree. The expanded times (reported, not checked)
  # only up to 5 links: SymPy's expansion of six takes it over half a minute.
  add_test(NAME bench.dyngen_sympy
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sympy/dyngen_against_sympy.py
                   $<TARGET_FILE:clyde> $<TARGET_FILE:dyngen_bench> 120 10 6 5)
  set_tests_properties(bench.dyngen_sympy PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 1500)
  # dyngen's generated C++ against the arm block's CRBA + RNEA and ABA.
  add_executable(dyngen_cpp_bench bench/dyngen_cpp_bench.cpp blocks/support/random_chain.cpp)
  target_link_libraries(dyngen_cpp_bench PRIVATE clyde_dyngen_generated clyde_blocks_dyngen
                        clyde_test_tree benchmark::benchmark)
  target_compile_definitions(dyngen_cpp_bench PRIVATE CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME bench.dyngen_cpp COMMAND dyngen_cpp_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.dyngen_cpp PROPERTIES LABELS bench)
  add_executable(arm_bench bench/arm_bench.cpp blocks/support/random_chain.cpp)
  target_link_libraries(arm_bench PRIVATE clyde_blocks_arm clyde_test_tree benchmark::benchmark)
  add_test(NAME bench.arm COMMAND arm_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.arm PROPERTIES LABELS bench)
  add_executable(beam_bench bench/beam_bench.cpp)
  target_link_libraries(beam_bench PRIVATE clyde_session clyde_blocks benchmark::benchmark)
  add_test(NAME bench.beam COMMAND beam_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.beam PROPERTIES LABELS bench)
  # The arm's right-hand side against the parsed closed form (n = 3) and
  # with mq against without (n = 128): times here, instructions per call
  # (callgrind) in bench.rhs_instructions, which fails above 2.3 (the listings
  # got 1.47 times faster with the tape's threaded dispatch, and again with
  # direct threading and more fused pairs, to 1511 instructions against the
  # block's 3215, 2.13; the block did not change) and 1.05. The tape
  # interpreted (CLYDE_JIT=off): the JIT's figures are in
  # bench.three_link_instructions.
  add_executable(arm_rhs_bench bench/arm_rhs_bench.cpp blocks/support/random_chain.cpp)
  target_link_libraries(arm_rhs_bench PRIVATE clyde_session clyde_blocks clyde_test_tree
                        benchmark::benchmark)
  target_compile_definitions(arm_rhs_bench PRIVATE CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME bench.arm_rhs COMMAND arm_rhs_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.arm_rhs PROPERTIES LABELS bench)
  add_test(NAME bench.rhs_instructions
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench/rhs_instructions.sh
                   $<TARGET_FILE:arm_rhs_bench> 2.3 1.05)
  set_tests_properties(bench.rhs_instructions PROPERTIES LABELS bench SKIP_RETURN_CODE 77
                       ENVIRONMENT CLYDE_JIT=off)
  # ident's least squares on 2048 and 8192 samples against the QR alone.
  add_executable(ident_bench bench/ident_bench.cpp)
  target_link_libraries(ident_bench PRIVATE clyde_ident clyde_test_tree benchmark::benchmark)
  add_test(NAME bench.ident COMMAND ident_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.ident PROPERTIES LABELS bench)
  # ident oe's fit of the motor's five parameters on 8 s of 256 Hz data.
  add_executable(ident_oe_bench bench/ident_oe_bench.cpp)
  target_link_libraries(ident_oe_bench PRIVATE clyde_session clyde_ident clyde_blocks benchmark::benchmark)
  add_test(NAME bench.ident_oe COMMAND ident_oe_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.ident_oe PROPERTIES LABELS bench)
  # ident oe by CVODES sensitivities against by differences of simulations.
  add_executable(ident_oe_sens_bench bench/ident_oe_sens_bench.cpp)
  target_link_libraries(ident_oe_sens_bench PRIVATE clyde_session clyde_blocks benchmark::benchmark)
  add_test(NAME bench.ident_oe_sens COMMAND ident_oe_sens_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.ident_oe_sens PROPERTIES LABELS bench)
  # The exact beam's Bode, poles and zeros (blocks/beam).
  add_executable(beam_exact_bench bench/beam_exact_bench.cpp)
  target_link_libraries(beam_exact_bench PRIVATE clyde_blocks_beam benchmark::benchmark)
  add_test(NAME bench.beam_exact COMMAND beam_exact_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.beam_exact PROPERTIES LABELS bench)
  # Whole BDF runs with the tapes' Jacobian against difference quotients and
  # the hand-coded arm, in instructions (callgrind); fails above 1.25 (arm
  # against hand-coded) and 1.1 (beam against difference quotients).
  add_test(NAME bench.jacobian_instructions
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench/jacobian_instructions.sh
                   $<TARGET_FILE:three_link_bench> $<TARGET_FILE:beam_bench> 1.25 1.1 0.5)
  set_tests_properties(bench.jacobian_instructions PROPERTIES LABELS bench SKIP_RETURN_CODE 77
                       ENVIRONMENT CLYDE_JIT=off)
  # The parsed three-link arm against the hand-coded one, per right-hand side
  # and per whole BDF run, in instructions (callgrind); fails above 1.0
  # (whole runs: issue 10's target), with the parsed tape compiled by the
  # JIT (and reported interpreted too).
  add_test(NAME bench.three_link_instructions
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench/three_link_instructions.sh
                   $<TARGET_FILE:three_link_bench> 1.0)
  set_tests_properties(bench.three_link_instructions PROPERTIES LABELS bench SKIP_RETURN_CODE 77)
  # dyngen's ThreeLinkGen against the listings on Fig. 3.5, in instructions
  # (callgrind): per right-hand side, per BDF run and per run at the
  # figures' settings; fails when a run takes more than the listings' (1.0).
  add_test(NAME bench.dyngen_three_link
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench/dyngen_three_link.sh
                   $<TARGET_FILE:three_link_bench> 1.0)
  set_tests_properties(bench.dyngen_three_link PROPERTIES LABELS bench SKIP_RETURN_CODE 77
                       ENVIRONMENT CLYDE_JIT=off)
  # A 300-point Bode of a linearised model of order 200 against a fresh LU
  # a frequency.
  add_executable(bode_bench bench/bode_bench.cpp)
  target_link_libraries(bode_bench PRIVATE clyde_session clyde_analysis benchmark::benchmark)
  add_test(NAME bench.bode COMMAND bode_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.bode PROPERTIES LABELS bench)
  # `linearize` of the 64-part spring beam against a difference Jacobian.
  add_executable(linearize_bench bench/linearize_bench.cpp)
  target_link_libraries(linearize_bench PRIVATE clyde_session clyde_analysis clyde_blocks benchmark::benchmark)
  add_test(NAME bench.linearize COMMAND linearize_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.linearize PROPERTIES LABELS bench)
  # Sweeps: 1000 runs of the three-link arm on 2 threads against 1, and the
  # per-run overhead of a sweep beyond the simulations (a trivial model).
  add_executable(sweep_bench bench/sweep_bench.cpp)
  target_link_libraries(sweep_bench PRIVATE clyde_session benchmark::benchmark)
  target_compile_definitions(sweep_bench PRIVATE CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME bench.sweep COMMAND sweep_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.sweep PROPERTIES LABELS bench)
  # Fails when set-up or disp grows faster than linearly in the model.
  add_executable(model_size_bench bench/model_size_bench.cpp blocks/support/random_chain.cpp)
  target_link_libraries(model_size_bench PRIVATE clyde_session clyde_blocks clyde_test_tree
                        benchmark::benchmark)
  add_test(NAME bench.model_size COMMAND model_size_bench --benchmark_min_time=0.01)
  set_tests_properties(bench.model_size PROPERTIES LABELS bench)
endif()

# The fuzz harnesses (fuzz/*_harness.cpp) run in two ways: under libFuzzer
# (clang, CLYDE_FUZZ; tests/fuzz/run), and in every build as fuzz_tests,
# which replays each input the fuzzers once failed on (fuzz/regressions).
add_library(clyde_fuzz_harness STATIC fuzz/parse_harness.cpp fuzz/session_harness.cpp)
target_link_libraries(clyde_fuzz_harness PUBLIC clyde_session clyde_blocks clyde_test_tree)
add_executable(fuzz_tests fuzz/replay_test.cpp)
target_link_libraries(fuzz_tests PRIVATE clyde_fuzz_harness GTest::gtest GTest::gtest_main)
target_compile_definitions(fuzz_tests PRIVATE CLYDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fuzz_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fuzz)
if(CLYDE_FUZZ)
  foreach(target IN ITEMS parse_fuzz session_fuzz)
    add_executable(${target} fuzz/${target}.cpp)
    target_link_libraries(${target} PRIVATE clyde_fuzz_harness)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

clyde_test_folder(blocks blocks clyde_blocks clyde_test_support clyde_session)

# dyngen's C++ output (dyngen FILE cpp FILE.cpp), written at build time by
# the clyde binary for the three-link arm, the PUMA 560 and slide3 of blocks/arms,
# compiled into the blocks tests (against RNEA and CRBA) and into
# dyngen_cpp_bench (against them and ABA).
set(dyngen_cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/dyngen_cpp)
set(dyngen_cpp_sources)
foreach(arm IN ITEMS three_link puma560 slide3)
  set(out ${dyngen_cpp_dir}/${arm}.cpp)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dyngen_cpp_dir}
    COMMAND $<TARGET_FILE:clyde> dyngen ${CMAKE_CURRENT_SOURCE_DIR}/blocks/arms/${arm}.dh cpp ${out}
    DEPENDS clyde ${CMAKE_CURRENT_SOURCE_DIR}/blocks/arms/${arm}.dh
    COMMENT "dyngen blocks/arms/${arm}.dh cpp"
    VERBATIM)
  list(APPEND dyngen_cpp_sources ${out})
endforeach()
# The symbolic three-link table too, for its native block's parameters.
set(out ${dyngen_cpp_dir}/three_link_sym.cpp)
add_custom_command(OUTPUT ${out}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${dyngen_cpp_dir}
  COMMAND $<TARGET_FILE:clyde> dyngen ${PROJECT_SOURCE_DIR}/scripts/thesis/three_link_sym.dh cpp ${out}
  DEPENDS clyde ${PROJECT_SOURCE_DIR}/scripts/thesis/three_link_sym.dh
  COMMENT "dyngen scripts/thesis/three_link_sym.dh cpp"
  VERBATIM)
list(APPEND dyngen_cpp_sources ${out})
add_library(clyde_dyngen_generated STATIC ${dyngen_cpp_sources})
# The generated files hold native blocks too: they include the block interface.
target_link_libraries(clyde_dyngen_generated PUBLIC clyde_system)
target_link_libraries(blocks_tests PRIVATE clyde_dyngen_generated)

# The prompt's line editing, typed at through a pseudo-terminal (forkpty:
# libutil): line_reader_demo reads lines with LineReader and echoes them.
add_executable(line_reader_demo interpreter/repl/line_reader_demo.cpp)
target_link_libraries(line_reader_demo PRIVATE clyde_repl)
clyde_test_folder(repl interpreter/repl clyde_repl clyde_blocks util)
if(TARGET repl_tests)
  target_compile_definitions(repl_tests PRIVATE
    CLYDE_BINARY="$<TARGET_FILE:clyde>"
    LINE_READER_DEMO="$<TARGET_FILE:line_reader_demo>")
  add_dependencies(repl_tests clyde line_reader_demo)
endif()

# The rooms' walls (cmake/clyde_room.cmake): with the include path of the
# compile room, its own and its dependencies' headers compile, and an
# include of the session, which depends on it, does not.
set(compile_room_includes "$<TARGET_PROPERTY:clyde_compile,INTERFACE_INCLUDE_DIRECTORIES>")
foreach(probe IN ITEMS compile_sees_its_own compile_cannot_see_session)
  add_test(NAME layering.${probe}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
                   "-I$<JOIN:${compile_room_includes},;-I>"
                   ${CMAKE_CURRENT_SOURCE_DIR}/layering/${probe}.cpp
           COMMAND_EXPAND_LISTS)
  set_tests_properties(layering.${probe} PROPERTIES LABELS layering)
endforeach()
set_tests_properties(layering.compile_cannot_see_session PROPERTIES
  # GCC's words, then Clang's (the sanitised build)
  PASS_REGULAR_EXPRESSION "interpreter/session/session.hpp: No such file;interpreter/session/session.hpp' file not found")

# The Python package against Debian's Python (docs/python.md): the session
# by unittest, docs/python.md's examples by doctest, and the sweeps on a
# Dask LocalCluster (python.dask and the docs' Dask section: skipped, with
# a message, when Dask cannot be imported).
if(TARGET clyde_python)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CLYDE_PATH=${CMAKE_CURRENT_SOURCE_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/e2e/cases")
  add_test(NAME python.session
           COMMAND /usr/bin/python3 -m unittest -v test_session
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.docs
           COMMAND /usr/bin/python3 doctest_doc.py ${PROJECT_SOURCE_DIR}/docs/python.md
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.docs.dask
           COMMAND /usr/bin/python3 doctest_doc.py ${PROJECT_SOURCE_DIR}/docs/python.md --dask
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python.dask
           COMMAND /usr/bin/python3 test_dask.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.session python.docs python.docs.dask python.dask PROPERTIES
                       LABELS python ENVIRONMENT "${python_env}" SKIP_RETURN_CODE 77)
  # A short run keeps the sweep benchmark working; its figures are read
  # from full runs (docs/python.md, "Choosing the batch size").
  add_test(NAME bench.python_dask
           COMMAND /usr/bin/python3 bench_dask.py --points 32 --batches 4,16 --models decay
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(bench.python_dask PROPERTIES LABELS bench
                       ENVIRONMENT "${python_env}" SKIP_RETURN_CODE 77)
  # Session.clone() against loading the model again (docs/python.md, "Clones").
  add_test(NAME bench.python_clone
           COMMAND /usr/bin/python3 bench_clone.py --repeat 5
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(bench.python_clone PROPERTIES LABELS bench ENVIRONMENT "${python_env}")
endif()
