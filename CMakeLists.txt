cmake_minimum_required(VERSION 3.25)
project(voxplan VERSION 0.1.0 DESCRIPTION "Assembly order planning for voxel structures built by robot teams"
        LANGUAGES CXX)

option(VOXPLAN_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(VOXPLAN_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(VOXPLAN_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(VOXPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VOXPLAN_BUILD_SHARED "Build the libraries as shared objects" OFF)
# libFuzzer harnesses (fuzz/, docs/fuzzing.md): clang only; the whole build is instrumented for
# coverage and runs under ASan + UBSan.
option(VOXPLAN_BUILD_FUZZERS "Build the libFuzzer harnesses (clang)" OFF)
# The Python module and the C API (bindings/); not under the sanitizers, whose runtime a Python
# interpreter does not load.
if(VOXPLAN_SANITIZE OR VOXPLAN_BUILD_FUZZERS)
  set(bindings_default OFF)
else()
  set(bindings_default ON)
endif()
option(VOXPLAN_BUILD_PYTHON "Build the Python module (needs pybind11)" ${bindings_default})
option(VOXPLAN_BUILD_C_API "Build the C API (libvoxplan_c.so, voxplan.h)" ON)

set(BUILD_SHARED_LIBS ${VOXPLAN_BUILD_SHARED})
# Static or shared, the libraries are position-independent, so they can be linked into a shared
# object (a Python module, a C API).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()
if(VOXPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VOXPLAN_BUILD_FUZZERS needs clang (libFuzzer): CXX=clang++ cmake ...")
  endif()
  set(VOXPLAN_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# Which sanitizers VOXPLAN_SANITIZE (and so the fuzzers) builds with: ASan + UBSan by default; a
# long fuzzing campaign may choose "undefined" alone, several times faster (docs/fuzzing.md).
set(VOXPLAN_SANITIZERS "address,undefined" CACHE STRING "The -fsanitize= list of VOXPLAN_SANITIZE")
if(VOXPLAN_SANITIZE)
  add_compile_options(-fsanitize=${VOXPLAN_SANITIZERS} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${VOXPLAN_SANITIZERS})
endif()

find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Before the libraries: their install interface names CMAKE_INSTALL_INCLUDEDIR.
include(GNUInstallDirs)
include(cmake/VoxplanHelpers.cmake)
# An installed CLI finds the installed shared libraries (VOXPLAN_BUILD_SHARED).
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Libraries, in dependency order: geometry <- graphs <- planning, io on top, apps last.
add_subdirectory(geometry)
add_subdirectory(graphs)
add_subdirectory(planning)
add_subdirectory(io)
# The viewer page the CLI fills with a plan; the CLI looks for it installed, then here.
set(VOXPLAN_VIEWER_PAGE ${CMAKE_BINARY_DIR}/viewer/index.html)
add_subdirectory(viewer)
add_subdirectory(apps)
if(VOXPLAN_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()
if(VOXPLAN_BUILD_C_API)
  add_subdirectory(bindings/c)
endif()

if(VOXPLAN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(VOXPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(VOXPLAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(VOXPLAN_BUILD_TESTS OR VOXPLAN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Installation: headers, libraries and a package config so `find_package(voxplan)` works.
include(CMakePackageConfigHelpers)
install(TARGETS voxplan_geometry voxplan_graphs voxplan_planning voxplan_io
        EXPORT voxplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS voxplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Headers, but not geometry's CGAL kernel header: it is for the .cpp files of geometry/ and io/ only.
foreach(part geometry graphs planning io)
  install(DIRECTORY ${part}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN cgal EXCLUDE)
endforeach()
install(EXPORT voxplanTargets NAMESPACE voxplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/voxplan)
configure_package_config_file(cmake/voxplanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/voxplanConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/voxplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/voxplanConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/voxplanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/voxplanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/voxplan)
