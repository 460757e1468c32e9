voxplan_add_library(io
  SOURCES src/format_error.cpp src/json_cells.cpp src/scenario_json.cpp src/order_json.cpp src/graphviz.cpp
          src/voxel_formats.cpp src/target.cpp src/mesh_io.cpp src/ply_check.cpp src/plan_json.cpp src/robot_model_json.cpp src/faults_json.cpp
          src/sweep_csv.cpp src/plan_view.cpp src/voxel_mesh.cpp
  DEPENDS voxplan::planning voxplan::graphs)
target_link_libraries(voxplan_io PRIVATE nlohmann_json::nlohmann_json CGAL::CGAL)
# GCC 12 reports false -Wmaybe-uninitialized inside boost::write_graphviz's edge iterators.
set_source_files_properties(src/graphviz.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
