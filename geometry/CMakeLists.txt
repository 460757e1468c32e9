voxplan_add_library(geometry
  SOURCES src/lattice.cpp src/configuration.cpp src/connectivity.cpp src/shape_analysis.cpp)
