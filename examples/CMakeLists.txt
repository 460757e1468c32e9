add_executable(print_order print_order.cpp)
target_link_libraries(print_order PRIVATE voxplan::io voxplan::graphs)
target_compile_definitions(print_order PRIVATE VOXPLAN_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
voxplan_warnings(print_order)
