# clyde_interp: syntax tree -> running model: checking, sorting, compiling to
# a tape, model assembly, solvers, results, session and commands.
file(GLOB interp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM interp_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(clyde_interp ${interp_sources})
target_include_directories(clyde_interp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clyde_interp PUBLIC clyde_lang Eigen3::Eigen PRIVATE sundials_serial)
