"""The collision model: built for any scene, and what configure() makes it see."""

import math
import subprocess
import sys

import numpy as np
from pydrake.math import RigidTransform

from twin.motion.grasp import R_top_down
from twin.scene import load_scene

SCENE = "examples/scenes/eggplant_and_plate.yaml"


def test_a_yaw_that_aborts_drakes_checker_builds():
    # SceneGraphCollisionChecker aborts the process (a C++ assertion) when the default
    # quaternion does not survive interpolation bit for bit, as for this yaw; the model
    # must build regardless (in a child process, so that a regression fails here).
    code = (
        "from twin.scene import ObjectState, Pose2, Scene, Workspace\n"
        "from twin.station import build_station\n"
        "from twin.motion.model import CollisionModel\n"
        "tray = ObjectState('tray', 'tray', 'box', (0.26, 0.18, 0.02), "
        "Pose2(-0.0226, 0.0571, -0.8726065511383346), support=True)\n"
        "s = Scene('t', Workspace(0.70, 0.50), (tray,))\n"
        "m = CollisionModel(build_station(s))\n"
        "m.configure(s, opening=0.1)\n"
        "print('built', m.is_free(m.cell.look()))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0 and "built True" in out.stdout, out.stderr[-500:]


def test_ignore_lets_the_fingers_straddle_and_is_undone():
    from twin.motion.ik import solve_tcp_pose
    from twin.motion.model import CollisionModel
    from twin.station import build_station

    scene = load_scene(SCENE)
    station = build_station(scene)
    model = CollisionModel(station)
    egg = scene.get("eggplant")
    # TCP at the eggplant's centre, fingers closing along its length: they cut into it.
    X = RigidTransform(R_top_down(egg.pose.yaw), [egg.pose.x, egg.pose.y, 0.03])
    q = solve_tcp_pose(station, X, q_seed=np.asarray(station.cell.look_q, float))
    assert q is not None
    model.configure(scene, opening=0.06)
    assert not model.is_free(q)
    model.configure(scene, opening=0.06, ignore="eggplant")
    assert model.is_free(q)
    model.configure(scene, opening=0.06)
    assert not model.is_free(q)
    # Where nothing stands, the clearance is positive and at most the influence range.
    model.configure(scene, opening=0.10)
    look = np.asarray(station.cell.look_q, float)
    assert 0.0 < model.clearance(look) <= 0.10
    assert math.isfinite(model.min_clearance([look, look + 0.05]))
