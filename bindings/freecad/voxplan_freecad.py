"""voxplan in FreeCAD: voxelise a mesh object of the document, plan its build with teams of robots,
and add the voxels to the document — one Part object per node of G_C (the paper's build order),
coloured, in the mesh's own units, so they lie on the model — with the plan's figures.

As a macro (FreeCAD 0.20, Macro > Macros...): select a mesh object and run it; the module `voxplan`
must be importable (README, "Python": cmake --install puts it where Debian's python3 looks).
From Python (and headless, `freecadcmd`):

    import voxplan_freecad
    group = voxplan_freecad.build_voxels(doc, doc.getObject("Mesh"), resolution=16, teams=4)
"""
import colorsys

import FreeCAD
import Part
import numpy as np

import voxplan


def node_colour(node):
    """A colour per G_C node, golden-angle hues: (r, g, b) in [0, 1]."""
    return colorsys.hls_to_rgb((node * 0.618034) % 1.0, 0.55, 0.55)


def mesh_arrays(mesh_object):
    """A FreeCAD mesh feature's vertices ((n, 3) float64) and triangles ((m, 3) int32)."""
    mesh = mesh_object.Mesh
    vertices = np.array([[p.x, p.y, p.z] for p in mesh.Points], dtype=np.float64)
    triangles = np.array([f.PointIndices for f in mesh.Facets], dtype=np.int32)
    return vertices, triangles


def cell_corners(result, cells, up):
    """The minimum corners of the cells' cubes in the mesh's coordinates: cell c is grid cell
    c - offset, whose cube starts at origin + (c - offset) * pitch in the frame voxplan voxelised
    in (y-up meshes were turned to z-up: (x, y, z) -> (x, -z, y); this turns them back)."""
    offset = np.array(result.offset)
    corners = np.array(result.origin) + (cells - offset) * result.pitch
    if up == "y":  # (x', y', z') = (x, -z, y): the cube [c, c + p] maps to x, y = z', z = -y' - p
        corners = np.column_stack([corners[:, 0], corners[:, 2], -corners[:, 1] - result.pitch])
    return corners


def build_voxels(doc, mesh_object, *, resolution=None, pitch=None, up="z", teams=4, seed=1,
                 repair=False, progress=None):
    """Voxelises `mesh_object` (a Mesh::Feature), plans the build and adds, in a group named
    "<label>_voxplan", one Part::Feature per node of G_C (a compound of its voxels' cubes), with
    the node's colour (ViewObject when the GUI is up, and a VoxplanColour property always) and the
    plan's figures as properties of the group. Returns the group."""
    vertices, triangles = mesh_arrays(mesh_object)
    result = voxplan.voxelize_mesh(vertices, triangles, resolution=resolution, pitch=pitch, up=up,
                                   repair=repair, keep_grounded=True, progress=progress)
    cells = result.cells
    order = voxplan.build_order(cells)
    plan = voxplan.plan(cells, teams=teams, seed=seed, progress=progress, name=mesh_object.Label)

    group = doc.addObject("App::DocumentObjectGroup", mesh_object.Label + "_voxplan")
    for name, kind, value, doc_text in [
            ("Voxels", "App::PropertyInteger", len(cells), "voxels in the target"),
            ("Pitch", "App::PropertyFloat", result.pitch, "cell size, in the mesh's units"),
            ("Teams", "App::PropertyInteger", plan.teams, "teams of three robots that build it"),
            ("Nodes", "App::PropertyInteger", order.nodes, "nodes of G_C"),
            ("BuildTime", "App::PropertyInteger", plan.build_time, "steps until the last voxel is placed"),
            ("Makespan", "App::PropertyInteger", plan.makespan, "steps until every robot is home"),
            ("LowerBound", "App::PropertyInteger", plan.lower_bound, "no plan builds it faster")]:
        group.addProperty(kind, name, "voxplan", doc_text)
        setattr(group, name, value)

    corners = cell_corners(result, order.order, up)
    p = result.pitch
    for node in range(order.nodes):
        rows = np.nonzero(order.node_of == node)[0]
        boxes = [Part.makeBox(p, p, p, FreeCAD.Vector(*corners[i])) for i in rows]
        feature = doc.addObject("Part::Feature", f"{mesh_object.Label}_node{node}")
        feature.Shape = Part.makeCompound(boxes)
        colour = node_colour(node)
        feature.addProperty("App::PropertyColor", "VoxplanColour", "voxplan", "the node's colour")
        feature.VoxplanColour = colour
        feature.addProperty("App::PropertyInteger", "Node", "voxplan", "the node of G_C")
        feature.Node = node
        if FreeCAD.GuiUp:
            feature.ViewObject.ShapeColor = colour
        group.addObject(feature)
    doc.recompute()
    return group


if __name__ == "__main__" and FreeCAD.GuiUp:  # run as a macro on the selected mesh
    import FreeCADGui
    for selected in FreeCADGui.Selection.getSelection():
        if selected.isDerivedFrom("Mesh::Feature"):
            build_voxels(FreeCAD.ActiveDocument, selected, resolution=16, teams=4)
