# The flat C API: libvoxplan_c.so with voxplan.h, only the voxplan_* symbols exported.
add_library(voxplan_c SHARED voxplan_c.cpp)
target_include_directories(voxplan_c PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(voxplan_c PRIVATE voxplan::io voxplan::planning voxplan::graphs voxplan::geometry)
target_compile_definitions(voxplan_c PRIVATE VOXPLAN_VERSION="${PROJECT_VERSION}")
set_target_properties(voxplan_c PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                           VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
voxplan_warnings(voxplan_c)
install(TARGETS voxplan_c LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES voxplan.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
target_link_options(voxplan_c PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/voxplan_c.map")
set_property(TARGET voxplan_c APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxplan_c.map)
