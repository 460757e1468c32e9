# Runs inside `freecadcmd` (FreeCAD's own Python): imports the bunny as a FreeCAD mesh object,
# builds its voxels with the macro, saves and reopens the document, and writes what the document
# holds to the JSON file named by $VOXPLAN_FREECAD_OUT.
import json
import os
import sys

sys.path.insert(0, os.environ["VOXPLAN_MODULE_DIR"])
sys.path.insert(0, os.environ["VOXPLAN_MACRO_DIR"])
import FreeCAD
import Mesh

import voxplan
import voxplan_freecad

mesh_path = os.environ["VOXPLAN_MESH"]
doc = FreeCAD.newDocument("voxplan_test")
mesh = doc.addObject("Mesh::Feature", "Bunny")
mesh.Mesh = Mesh.Mesh(mesh_path)
group = voxplan_freecad.build_voxels(doc, mesh, resolution=14, up="y", teams=3)
saved = os.path.join(os.environ["VOXPLAN_FREECAD_WORK"], "voxplan_test.FCStd")
doc.saveAs(saved)
FreeCAD.closeDocument(doc.Name)

doc = FreeCAD.openDocument(saved)
group = doc.getObject("Bunny_voxplan")
nodes = [o for o in group.Group]
cubes = sum(len(o.Shape.Solids) for o in nodes)
box = nodes[0].Shape.BoundBox
for o in nodes[1:]:
    box.add(o.Shape.BoundBox)
mesh_box = doc.getObject("Bunny").Mesh.BoundBox
expected = voxplan.voxelize_file(mesh_path, resolution=14, up="y", keep_grounded=True)
json.dump({
    "voxels": group.Voxels, "cubes": cubes, "expected_voxels": len(expected), "nodes": len(nodes),
    "node_property": group.Nodes, "teams": group.Teams, "build_time": group.BuildTime,
    "makespan": group.Makespan, "lower_bound": group.LowerBound, "pitch": group.Pitch,
    "colours": [list(o.VoxplanColour)[:3] for o in nodes],
    "voxel_box": [box.XMin, box.YMin, box.ZMin, box.XMax, box.YMax, box.ZMax],
    "mesh_box": [mesh_box.XMin, mesh_box.YMin, mesh_box.ZMin, mesh_box.XMax, mesh_box.YMax, mesh_box.ZMax],
}, open(os.environ["VOXPLAN_FREECAD_OUT"], "w"))
