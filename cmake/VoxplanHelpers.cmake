# The libraries' install interface names CMAKE_INSTALL_INCLUDEDIR, so GNUInstallDirs comes first.
include(GNUInstallDirs)

# voxplan_add_library(<part> SOURCES ... [DEPENDS ...])
# One library per folder: target voxplan_<part>, alias voxplan::<part>, headers in <part>/include.
function(voxplan_add_library part)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(voxplan_${part} ${ARG_SOURCES})
  add_library(voxplan::${part} ALIAS voxplan_${part})
  set_target_properties(voxplan_${part} PROPERTIES EXPORT_NAME ${part} OUTPUT_NAME voxplan_${part})
  target_include_directories(voxplan_${part} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(voxplan_${part} PUBLIC cxx_std_20)
  voxplan_warnings(voxplan_${part})
  if(ARG_DEPENDS)
    target_link_libraries(voxplan_${part} PUBLIC ${ARG_DEPENDS})
  endif()
endfunction()

# Warnings for our own targets only (never PUBLIC).
function(voxplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()
