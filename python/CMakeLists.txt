# The Python module `syncopt` (pybind11 from Debian's pybind11-dev), built when pybind11 is found
# and installed into the Debian Python path (lib/python3/dist-packages) under the prefix.
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "syncopt: pybind11 or the Python headers not found; the Python module is not built")
  return()
endif()

# The package syncopt: the API in Python (syncopt/__init__.py) over the compiled core
# syncopt._syncopt; in the build tree as in the install, so PYTHONPATH=<build>/python imports it.
pybind11_add_module(syncopt_python MODULE syncopt_module.cpp)
set_target_properties(syncopt_python PROPERTIES OUTPUT_NAME _syncopt LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/syncopt)
set(SYNCOPT_PYTHON_SOURCES syncopt/__init__.py syncopt/plot.py syncopt/py.typed)
foreach(file IN LISTS SYNCOPT_PYTHON_SOURCES)
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/${file} COPYONLY)
endforeach()
target_compile_definitions(syncopt_python PRIVATE SYNCOPT_PYTHON_VERSION="${PROJECT_VERSION}")
target_link_libraries(syncopt_python PRIVATE syncopt_report syncopt_commands syncopt_calibration syncopt_design syncopt_cases syncopt_model $<BUILD_INTERFACE:syncopt_warnings>)
# Debian's path for modules of any Python 3 (not the multiarch library directory).
set(SYNCOPT_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "where the module syncopt is installed, under the prefix")
install(TARGETS syncopt_python LIBRARY DESTINATION ${SYNCOPT_PYTHON_INSTALL_DIR}/syncopt COMPONENT python)
install(FILES ${SYNCOPT_PYTHON_SOURCES} DESTINATION ${SYNCOPT_PYTHON_INSTALL_DIR}/syncopt COMPONENT python)
set(SYNCOPT_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
