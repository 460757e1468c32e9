voxplan_add_library(planning
  SOURCES src/scenario.cpp src/team_assignment.cpp src/structure.cpp src/pose_graph.cpp src/reservation_table.cpp src/deliveries.cpp
          src/plan_verifier.cpp src/construction.cpp src/sweep.cpp
  DEPENDS voxplan::graphs)
