# The Python module `voxplan` (pybind11 from Debian; tests in tests/python run with Debian's
# /usr/bin/python3, which has numpy and pytest). Installed into PREFIX/lib/python3.X/dist-packages,
# which Debian's python3 searches for PREFIX = /usr/local.
if(EXISTS /usr/bin/python3 AND NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "voxplan: no Python module (pybind11 not found: apt install pybind11-dev python3-dev)")
  set(VOXPLAN_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
pybind11_add_module(voxplan_python MODULE module.cpp)
set_target_properties(voxplan_python PROPERTIES OUTPUT_NAME voxplan
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(voxplan_python PRIVATE voxplan::io voxplan::planning voxplan::graphs voxplan::geometry)
target_compile_definitions(voxplan_python PRIVATE VOXPLAN_VERSION="${PROJECT_VERSION}")
# The stub beside the module, so editors complete it in the build tree too.
configure_file(voxplan.pyi ${CMAKE_BINARY_DIR}/python/voxplan.pyi COPYONLY)
set(VOXPLAN_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the Python module, under the prefix")
install(TARGETS voxplan_python LIBRARY DESTINATION ${VOXPLAN_PYTHON_INSTALL_DIR})
install(FILES voxplan.pyi DESTINATION ${VOXPLAN_PYTHON_INSTALL_DIR})
set(VOXPLAN_PYTHON_BUILT ON PARENT_SCOPE)
set(VOXPLAN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
