voxplan_add_library(geometry
  SOURCES src/lattice.cpp src/configuration.cpp src/connectivity.cpp src/shape_analysis.cpp
          src/solid_voxelizer.cpp src/reference_voxelizer.cpp src/mesh_transform.cpp)
# CGAL is used inside geometry's .cpp files only (exact voxelisation); headers stay CGAL-free.
target_link_libraries(voxplan_geometry PRIVATE CGAL::CGAL Eigen3::Eigen PUBLIC Threads::Threads)
