# The `clyde` Python package over the session and the native blocks
# (docs/python.md): the pybind11 extension clyde._clyde and the pure-Python
# parts beside it (clyde/: __init__.py re-exports the extension, dask.py runs
# sweeps on a Dask cluster). Importable from the build tree:
# PYTHONPATH=BUILD/python.
clyde_room(clyde_python_session interpreter/python SOURCES python_session.cpp
           PUBLIC clyde_session PRIVATE clyde_text)
pybind11_add_module(clyde_python module.cpp)
set_target_properties(clyde_python PROPERTIES OUTPUT_NAME _clyde
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/clyde)
target_link_libraries(clyde_python PRIVATE clyde_python_session clyde_blocks)

# The package's Python files, copied into the build tree (configure_file
# makes CMake re-copy one whenever it changes).
foreach(file __init__.py dask.py)
  configure_file(clyde/${file} ${PROJECT_BINARY_DIR}/python/clyde/${file} COPYONLY)
endforeach()
