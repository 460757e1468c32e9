voxplan_add_library(planning
  SOURCES src/scenario.cpp src/team_assignment.cpp
  DEPENDS voxplan::graphs)
