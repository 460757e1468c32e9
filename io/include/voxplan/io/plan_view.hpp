// The plan view: a plan in the compact form the viewer page reads (docs/formats.md, "Plan view"),
// and the self-contained HTML page that shows it (docs/viewer.md).
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "voxplan/graphs/build_order.hpp"
#include "voxplan/planning/construction/figures.hpp"
#include "voxplan/planning/model/plan.hpp"
#include "voxplan/planning/site/scenario.hpp"

namespace voxplan::io {

/// What the viewer's panel shows beside the plan that the plan itself does not hold: figures only
/// the planner knows. Every field may be absent (a view of a plan file read back).
struct PlanViewFigures {
  /// The paper's baseline (one team in the sorted order, divided by the team count).
  std::optional<double> baseline;
  /// The lower bound on the build time the planner printed.
  std::optional<planning::BuildTimeBounds> bounds;
  /// The order the teams followed ("paper", "sorted"), if known.
  std::string order;
};

/// Pose changes (runs, over all robots) a plan view holds at most: about 30 bytes each, so ~45 MB.
/// A plan with more (the 10^5-voxel block: 1.36 million steps, 24 robots) has its robots sampled
/// every k-th step, the smallest k that fits; voxels and carrying stay exact at every step.
inline constexpr std::size_t kMaxPlanViewPoseRuns = 1'500'000;

/// Writes the plan view JSON of `plan`, made for `target` (the site the plan was built on: its
/// voxels, base and depots): every target voxel with the step it is placed at, its team and its
/// node of G_C in `build_order` (when given; the order of `target.target`), sorted by that step;
/// every robot's poses as runs — a pose is written only at the steps where it changes (sampled
/// every `pose_stride` steps when there would be more than `max_pose_runs`) — and the
/// steps at which it carries a voxel; the figures (build time, makespan, role usage from
/// planning::role_usage, and `figures`). Strings are escaped so that the text can sit inside an
/// HTML <script> element. O(robots · makespan + n log n).
void write_plan_view_json(std::ostream& out, const planning::Scenario& target,
                          const planning::Plan& plan, const graphs::BuildOrder* build_order,
                          const PlanViewFigures& figures,
                          std::size_t max_pose_runs = kMaxPlanViewPoseRuns);

/// The marker in the built viewer page (viewer/index.html) that write_plan_view_html replaces with
/// the plan view JSON.
inline constexpr std::string_view kViewerDataMarker = "/*VOXPLAN_PLAN_VIEW*/null";

/// Writes `viewer_page` (the built viewer: one HTML file with its script inlined) with the plan
/// view JSON of `plan` in place of kViewerDataMarker: one file that opens from disk with no server
/// and no network. @throws FormatError naming `viewer_source` if the page holds no marker (not a
/// voxplan viewer build). O(page + plan view).
void write_plan_view_html(std::ostream& out, std::string_view viewer_page,
                          const std::string& viewer_source, const planning::Scenario& target,
                          const planning::Plan& plan, const graphs::BuildOrder* build_order,
                          const PlanViewFigures& figures,
                          std::size_t max_pose_runs = kMaxPlanViewPoseRuns);

}  // namespace voxplan::io
