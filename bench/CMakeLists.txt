add_executable(bench_build_order bench_build_order.cpp)
target_link_libraries(bench_build_order PRIVATE voxplan::graphs voxplan::io)
voxplan_warnings(bench_build_order)
