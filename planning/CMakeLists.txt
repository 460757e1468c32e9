# One library, in the parts of the robot model and the paper (docs/robot-model.md):
#   model/        the robot model, the structure robots stand on, stances and moves, the plan
#   site/         the scenario and its site: endpoints, depot pacing, loading, hand-off, crane stances
#   search/       pose spaces, reservations, Multi-Label A*, reachability (§II)
#   construction/ team assignment, order policies, the builder, bounds, sweeps (§III.C, §IV)
#   deliveries/   the stand-alone delivery mode
#   verify/       the independent plan verifier
voxplan_add_library(planning
  SOURCES src/model/structure.cpp src/model/pose_graph.cpp src/model/plan.cpp
          src/site/scenario.cpp src/site/site.cpp src/site/lattice_distance.cpp
          src/search/reservation_table.cpp
          src/construction/orders.cpp src/construction/figures.cpp src/construction/team_assignment.cpp
          src/construction/order_policy.cpp src/construction/builder.cpp src/construction/construction.cpp
          src/construction/sweep.cpp
          src/deliveries/deliveries.cpp
          src/verify/plan_verifier.cpp
  DEPENDS voxplan::graphs)
