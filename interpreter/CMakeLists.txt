# clyde_interp: syntax tree -> running model: checking, sorting, compiling to
# a tape, model assembly, solvers, results, session and commands.
file(GLOB interp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM interp_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
                                ${CMAKE_CURRENT_SOURCE_DIR}/block.cpp)

# The native-block interface alone: what blocks/ links, so that blocks depend
# on nothing else of the interpreter.
add_library(clyde_block_api block.cpp)
target_include_directories(clyde_block_api PUBLIC ${PROJECT_SOURCE_DIR})

# `help` prints docs/commands.md's sections: the file is compiled in.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/commands.md)
file(READ ${PROJECT_SOURCE_DIR}/docs/commands.md CLYDE_COMMANDS_MD)
configure_file(help_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/help_text_data.cpp @ONLY)
list(APPEND interp_sources ${CMAKE_CURRENT_BINARY_DIR}/help_text_data.cpp)

add_library(clyde_interp ${interp_sources})
target_include_directories(clyde_interp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clyde_interp PUBLIC clyde_lang clyde_block_api Eigen3::Eigen
                                   PRIVATE sundials_serial)
# libedit (BSD licence) for the prompt's line editing (line_reader.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)
target_link_libraries(clyde_interp PRIVATE PkgConfig::LIBEDIT)
