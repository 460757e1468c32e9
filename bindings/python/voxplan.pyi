"""voxplan: the order in which teams of robots assemble a voxel structure, and their paths.

Voxels are (n, 3) int32 arrays of lattice cells, z >= 1 (the base is z = 0). Long calls release
the GIL and take `progress(phase: str, fraction: float) -> bool | None`; returning False cancels
the call with Cancelled, as does Ctrl-C (raised as KeyboardInterrupt).
"""
from typing import Callable, Optional, Sequence

import numpy as np
import numpy.typing as npt

__version__: str

Progress = Callable[[str, float], Optional[bool]]

class Error(ValueError):
    """Input voxplan refuses or work it cannot finish; the message is one line."""

class Cancelled(Error):
    """A long call stopped because its progress callback returned False."""

class VoxelizeResult:
    @property
    def cells(self) -> npt.NDArray[np.int32]: ...
    @property
    def pitch(self) -> float: ...
    @property
    def origin(self) -> tuple[float, float, float]: ...
    @property
    def offset(self) -> tuple[int, int, int]:
        """Cell c is grid cell c - offset, centred at origin + (c - offset + 1/2) * pitch."""
    @property
    def repairs(self) -> list[str]: ...
    @property
    def notes(self) -> list[str]: ...
    @property
    def floating_voxels(self) -> int: ...
    @property
    def dropped_voxels(self) -> int: ...
    def write_mesh(self, path: str, colour: str = "none", plan_json: Optional[str] = None) -> None:
        """The voxels' surface as .obj (+ .mtl), .ply or .stl, in the mesh's units and frame."""

def voxelize_mesh(vertices: npt.ArrayLike, triangles: npt.ArrayLike, *, resolution: Optional[float] = None,
                  pitch: Optional[float] = None, up: str = "z", repair: bool = False,
                  keep_grounded: bool = False, progress: Optional[Progress] = None) -> VoxelizeResult:
    """Voxelises a closed mesh ((n, 3) float vertices, (m, 3) int triangles or wider polygons)
    exactly as `voxplan voxelize` does a file: the same checks, repairs and grid."""

def voxelize(vertices: npt.ArrayLike, triangles: npt.ArrayLike, *, resolution: Optional[float] = None,
             pitch: Optional[float] = None, up: str = "z", repair: bool = False,
             keep_grounded: bool = False, progress: Optional[Progress] = None) -> npt.NDArray[np.int32]:
    """The cells of voxelize_mesh."""

def voxelize_file(path: str, *, resolution: Optional[float] = None, pitch: Optional[float] = None,
                  up: str = "z", repair: bool = False, keep_grounded: bool = False,
                  progress: Optional[Progress] = None) -> npt.NDArray[np.int32]:
    """voxelize() for a mesh file (.off, .obj, .stl, .ply)."""

def read_voxels(path: str) -> npt.NDArray[np.int32]:
    """The voxels of a scenario JSON or a voxel file (.txt Goxel, .binvox, .vox)."""

def write_voxels(voxels: npt.ArrayLike, path: str, name: str = "voxplan") -> None:
    """Writes a scenario JSON or a voxel file, by the extension."""

def write_mesh(voxels: npt.ArrayLike, path: str, *, colour: str = "none", plan_json: Optional[str] = None) -> None:
    """The voxels' surface as .obj (+ .mtl, a material per group), .ply (vertex colours) or .stl,
    coloured by "node", "level", "team" or "step" (the last two of plan_json), in cell units."""

class BuildOrder:
    @property
    def order(self) -> npt.NDArray[np.int32]:
        """(n, 3): the voxels in build order."""
    @property
    def node_of(self) -> npt.NDArray[np.int32]:
        """(n,): the G_C node of each row of .order."""
    @property
    def levels(self) -> npt.NDArray[np.int32]:
        """(nodes,): the level of each node of G_C."""
    @property
    def nodes(self) -> int: ...
    def to_json(self) -> str:
        """The order JSON of `voxplan order --json`."""

def build_order(voxels: npt.ArrayLike) -> BuildOrder:
    """G_C and a build order (paper §III.A-B)."""

class Plan:
    @property
    def makespan(self) -> int: ...
    @property
    def build_time(self) -> int: ...
    @property
    def lower_bound(self) -> int: ...
    @property
    def moves(self) -> dict[str, int]:
        """Each role's changes of pose over the plan ('cargo', 'crane', 'bolter'), as the CLI's
        moves line."""
    @property
    def teams(self) -> int: ...
    @property
    def teams_held_back(self) -> str: ...
    @property
    def robots(self) -> list[dict]:
        """id, kind, role, team, poses: (steps, 2, 4) int32 (foothold cell, normal index) per foot
        of a SOLL-E, (steps, 3) cells of an MMIC-I."""
    @property
    def events(self) -> list[dict]: ...
    def to_json(self) -> str:
        """The plan JSON of `voxplan plan --plan`, byte-identical for the same input and seed."""
    def to_html(self, viewer_page: str) -> str:
        """The viewer page for this plan (docs/viewer.md)."""

def plan(voxels: npt.ArrayLike, *, teams: int, order: str = "paper", seed: int = 1, depots: int = 0,
         all_teams: bool = False, depot_lead: int = 8, claim_ahead: int = 0, relay_moves: int = 0,
         claim_spacing: Optional[int] = None, way_home: str = "auto", yield_hold: int = 4,
         progress: Optional[Progress] = None, name: str = "voxels") -> Plan:
    """Builds the voxels with `teams` teams as `voxplan plan` does (on the default site; `name`
    is the plan's scenario name). `depot_lead`, `claim_ahead`, `relay_moves`, `claim_spacing`,
    `way_home` and `yield_hold` are `--depot-lead`, `--claim-ahead`, `--relay-moves`,
    `--claim-spacing`, `--way-home` and `--yield-hold` (docs/robot-model.md):
    24 and 48 give shorter builds for more planning time; `relay_moves=8` shortens builds with
    few teams; `claim_spacing=None` is automatic."""

def plan_file(path: str, *, teams: int, order: str = "paper", seed: int = 1, depots: int = 0,
              all_teams: bool = False, depot_lead: int = 8, claim_ahead: int = 0,
              relay_moves: int = 0, claim_spacing: Optional[int] = None, way_home: str = "auto", yield_hold: int = 4,
              progress: Optional[Progress] = None) -> Plan:
    """plan() for a scenario JSON or a voxel file."""

def sweep(paths: Sequence[str], *, teams: tuple[int, int] = (1, 16), orders: Sequence[str] = ("paper", "sorted"),
          seeds: Sequence[int] = (1,), depots: Sequence[int] = (0,), jobs: int = 0,
          progress: Optional[Progress] = None) -> str:
    """Builds every scenario for teams first..last in each order, seed and depot count, as
    `voxplan sweep` does; returns its CSV (docs/formats.md). jobs 0: one per core."""

def verify_plan(scenario_json_text: str, plan_json_text: str, *, deliveries: bool = False) -> tuple[bool, str]:
    """Checks a plan with the independent verifier."""
