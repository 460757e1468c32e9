// The only place that names CGAL kernels. Include it from .cpp files that need CGAL only — never
// from a widely included header: CGAL headers cost tens of seconds per translation unit.
#pragma once

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace voxplan::geometry::cgal {

/// Exact predicates, double constructions: mesh reading, validation, repair.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
/// Exact predicates and constructions: the exact reference voxeliser.
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;

using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;

}  // namespace voxplan::geometry::cgal
