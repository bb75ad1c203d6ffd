# The Python module: the extension sensepath._sensepath and the package files beside it in
# build/python/sensepath, so that PYTHONPATH=build/python finds `import sensepath` without an
# install step. Built for the Debian interpreter that python3-pybind11 and python3-pandas serve.
set(SENSEPATH_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter the module is built for and its tests run with")
set(Python_EXECUTABLE ${SENSEPATH_PYTHON})
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(SENSEPATH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "PYTHONPATH of the built module")
pybind11_add_module(sensepath_python MODULE NO_EXTRAS
  src/module.cc src/convert.cc src/scenario.cc src/plan.cc src/studies.cc)
target_link_libraries(sensepath_python PRIVATE sensepath::experiments)
set_target_properties(sensepath_python PROPERTIES OUTPUT_NAME _sensepath
  LIBRARY_OUTPUT_DIRECTORY ${SENSEPATH_PYTHON_DIR}/sensepath)

# The pure-Python part of the package and its type stubs (copied again whenever they change).
foreach(file __init__.py _sensepath.pyi py.typed)
  configure_file(sensepath/${file} ${SENSEPATH_PYTHON_DIR}/sensepath/${file} COPYONLY)
endforeach()
