# The `clyde` Python module over the session and the native blocks
# (docs/python.md). Importable from the build tree: PYTHONPATH=BUILD/python.
clyde_room(clyde_python_session interpreter/python SOURCES python_session.cpp
           PUBLIC clyde_session PRIVATE clyde_text)
pybind11_add_module(clyde_python module.cpp)
set_target_properties(clyde_python PROPERTIES OUTPUT_NAME clyde
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(clyde_python PRIVATE clyde_python_session clyde_blocks)
