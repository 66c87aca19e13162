# clyde_lang: text -> syntax tree. Depends on nothing else of ours.
add_library(clyde_lang
  source.cpp
  diagnostics.cpp
  ast.cpp
  grammar_common.cpp
  x3_ast.cpp
  expression_grammar.cpp
  system_grammar.cpp
  command_grammar.cpp
)
target_include_directories(clyde_lang PUBLIC ${PROJECT_SOURCE_DIR})
# Threads: deeply nested input is parsed on a thread with a large stack.
find_package(Threads REQUIRED)
target_link_libraries(clyde_lang PUBLIC Boost::headers PRIVATE Threads::Threads)
