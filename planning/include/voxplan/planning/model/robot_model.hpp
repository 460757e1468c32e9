// The robot model as data (docs/robot-model.md): what the two robot kinds can do and how long it
// takes. The defaults describe ARMADAS' SOLL-E and MMIC-I as the paper uses them.
#pragma once

#include <cstdint>

namespace voxplan::planning {

/// A robot's id, unique in a plan; also the owner of its reservations.
using RobotId = std::uint32_t;

/// Durations in steps.
struct Timings {
  int move = 1;     ///< one SOLL-E foot swing or one MMIC-I crawl
  int load = 2;     ///< loading a voxel into a SOLL-E's backpack at the depot
  int handoff = 1;  ///< the crane taking the voxel from the cargo robot's backpack
  int bolt = 2;     ///< the MMIC-I bolting a placed voxel
};

/// Which edge-adjacent foothold pairs a SOLL-E can stand on and swing between.
struct SolleModel {
  bool flat = true;     ///< both feet in one plane
  bool convex = true;   ///< around a convex edge of one cell
  bool concave = true;  ///< across a concave corner
};

/// The whole model.
struct RobotModel {
  Timings timings;
  SolleModel soll_e;
};

}  // namespace voxplan::planning
