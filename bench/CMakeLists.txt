add_executable(bench_build_order bench_build_order.cpp)
target_link_libraries(bench_build_order PRIVATE voxplan::graphs voxplan::io)
voxplan_warnings(bench_build_order)

add_executable(search_unbuildable search_unbuildable.cpp)
target_link_libraries(search_unbuildable PRIVATE voxplan::graphs)
target_include_directories(search_unbuildable PRIVATE ${PROJECT_SOURCE_DIR}/tests)
voxplan_warnings(search_unbuildable)
