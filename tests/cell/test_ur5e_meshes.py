"""The UR5e's geometry is UR's: airo-models' visual meshes, and collision hulls that
contain airo-models' convex parts by at most 2 mm."""

import re
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from twin.station import airo_models_dir

URDF = Path("models/ur5e/ur5e.urdf")
ARMS = Path(airo_models_dir()) / "arms" / "ur5e"


def _vertices(path: Path) -> np.ndarray:
    rows = [line.split()[1:4] for line in path.read_text().splitlines() if line.startswith("v ")]
    return np.array(rows, dtype=float)


def test_visuals_are_urs_meshes_and_collisions_the_hulls_of_airos_parts():
    text = URDF.read_text()
    visuals = re.findall(r"package://airo_models/arms/ur5e/(visual/\w+\.obj)", text)
    parts = re.findall(r"package://twin_models/ur5e/collision/(\w+\.obj)", text)
    assert len(visuals) == 7 and len(parts) == 11
    assert all((ARMS / v).exists() for v in visuals)
    assert sum(p.startswith("upper_arm_link_part") for p in parts) == 3


@pytest.mark.parametrize(
    "part", sorted(p.name for p in Path("models/ur5e/collision").glob("*.obj"))
)
def test_each_collision_hull_contains_its_part_and_is_at_most_2_mm_larger(part):
    ours = _vertices(Path("models/ur5e/collision") / part)
    theirs = _vertices(ARMS / "collision" / part)
    hull = ConvexHull(ours)
    # Every vertex of airo's part lies inside ours ...
    assert (theirs @ hull.equations[:, :3].T + hull.equations[:, 3]).max() <= 1e-6
    # ... and none of ours lies more than 2 mm outside airo's.
    part_hull = ConvexHull(theirs)
    assert (ours @ part_hull.equations[:, :3].T + part_hull.equations[:, 3]).max() <= 0.002
    assert len(ours) < len(theirs) or len(theirs) < 100


def test_the_arm_collides_as_its_parts_in_the_station():
    from twin.scene import Scene, Workspace
    from twin.station import ARM_LINKS, build_station

    station = build_station(Scene(name="empty", workspace=Workspace(), objects=()))
    plant = station.plant
    counts = {
        n: len(plant.GetCollisionGeometriesForBody(plant.GetBodyByName(n, station.arm)))
        for n in ARM_LINKS
    }
    assert counts == {n: 3 if n in ("upper_arm_link", "forearm_link") else 1 for n in ARM_LINKS}
