add_executable(voxplan voxplan/main.cpp)
target_link_libraries(voxplan PRIVATE voxplan::io voxplan::graphs voxplan::geometry)
voxplan_warnings(voxplan)
