voxplan_add_library(planning
  SOURCES src/scenario.cpp src/team_assignment.cpp src/structure.cpp src/pose_graph.cpp src/reservation_table.cpp
  DEPENDS voxplan::graphs)
