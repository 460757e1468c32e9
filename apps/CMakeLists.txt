add_executable(voxplan voxplan/main.cpp)
target_link_libraries(voxplan PRIVATE voxplan::io voxplan::planning voxplan::graphs voxplan::geometry)
voxplan_warnings(voxplan)
