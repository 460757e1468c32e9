voxplan_add_library(planning
  SOURCES src/scenario.cpp src/team_assignment.cpp src/structure.cpp src/pose_graph.cpp
  DEPENDS voxplan::graphs)
