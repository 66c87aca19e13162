# clyde_lang: text -> syntax tree. Depends on nothing else of ours.
# Threads: deeply nested input is parsed on a thread with a large stack.
find_package(Threads REQUIRED)
clyde_room(clyde_lang lang
  SOURCES source.cpp diagnostics.cpp edit_distance.cpp ast.cpp grammar_common.cpp x3_ast.cpp
          expression_grammar.cpp system_grammar.cpp command_grammar.cpp
          command_forms_grammar.cpp argument_grammar.cpp number_table.cpp
  PUBLIC Boost::headers PRIVATE Threads::Threads)
