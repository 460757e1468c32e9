voxplan_add_library(graphs
  SOURCES src/slice_graph.cpp src/ground_reachability.cpp src/pillar_contraction.cpp
          src/node_order.cpp src/workload.cpp src/topological_order.cpp src/build_order.cpp
          src/order_verifier.cpp
  DEPENDS voxplan::geometry Boost::headers)
