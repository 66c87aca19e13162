# clyde_room(TARGET FOLDER SOURCES ... [PUBLIC deps ...] [PRIVATE deps ...])
#
# One folder of the source tree ("a room") as one library target. The project
# root is on no target's include path: each room's headers are reachable
# only through a view (build/views/TARGET/FOLDER -> the folder) that is the
# room's own PUBLIC include directory. A target therefore sees the headers of
# its own room and of the rooms it links, and nothing else, so an include
# against the dependency direction fails to compile ("No such file").
function(clyde_room target folder)
  cmake_parse_arguments(PARSE_ARGV 2 R "" "" "SOURCES;PUBLIC;PRIVATE")
  set(view ${PROJECT_BINARY_DIR}/views/${target})
  get_filename_component(parent ${view}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${view}/${folder})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${view}/${folder} SYMBOLIC)
  endif()
  if(R_SOURCES)
    add_library(${target} STATIC ${R_SOURCES})
    target_include_directories(${target} PUBLIC ${view})
    target_link_libraries(${target} PUBLIC ${R_PUBLIC} PRIVATE ${R_PRIVATE})
  else()
    # A room of headers only.
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${view})
    target_link_libraries(${target} INTERFACE ${R_PUBLIC})
  endif()
endfunction()
