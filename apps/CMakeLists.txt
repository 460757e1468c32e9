find_package(CLI11 2.1 REQUIRED CONFIG)
add_executable(voxplan voxplan/main.cpp)
target_link_libraries(voxplan PRIVATE voxplan::io voxplan::planning voxplan::graphs voxplan::geometry
                                      CLI11::CLI11)
target_compile_definitions(voxplan PRIVATE VOXPLAN_VERSION="${PROJECT_VERSION}"
                                          VOXPLAN_VIEWER_BUILD_PAGE="${VOXPLAN_VIEWER_PAGE}")
voxplan_warnings(voxplan)
