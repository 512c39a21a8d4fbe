"""Inverse kinematics of the RG2's TCP, and the keyframes of a pick-and-place.

``solve_tcp_pose`` is Drake's ``InverseKinematics`` on the cell's plant: TCP position
(0.2 mm) and orientation (0.5 deg), joint limits, every other position of the plant (the
gripper, the objects' free bodies, when a context is given) held at its value, and a
cost on the distance from the seed so that the arm stays in the seed's branch (elbow up,
wrist away from the table). Without a context it solves on the cell without objects
(the same kinematics, half the variables): about 10 ms with SNOPT. Verification uses
``keyframes_for`` as its reachability check.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import replace

import numpy as np
from pydrake.math import RigidTransform
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import Solve

from twin.geometry import point_in_polygon
from twin.motion.grasp import MIN_RELEASE_GAP_M, grasp_candidates, pad_footprints, release_drop
from twin.motion.model import ENV_PADDING_M
from twin.motion.types import Grasp, Keyframe
from twin.objects import object_pose
from twin.relations import inside_inner
from twin.scene import ObjectState, Pose2, Scene, Workspace
from twin.station import build_station

# TCP tolerances of a solved keyframe.
POSITION_TOLERANCE_M = 2e-4
ORIENTATION_TOLERANCE_RAD = math.radians(0.5)
# Pre-grasp / pre-place / retreat: this far above the grasp and place poses.
APPROACH_HEIGHT_M = 0.10
# The lift and pre-place poses are at most this far above the grasp and place poses.
MAX_LIFT_M = 0.25
# The object is released this far above where it rests (it drops onto its support).
PLACE_DROP_M = 0.003
# An IK answer whose shoulder-lift, elbow or wrist-1/2 angle is farther than this from the
# seed counts as a branch flip (the base and the last wrist joint may turn freely).
MAX_SEED_JUMP_RAD = math.radians(120)
_BRANCH_JOINTS = [1, 2, 3, 4]
# The TCP's straight line of a vertical move (``straight_via``) is followed through an IK
# answer every this many metres.
STRAIGHT_STEP_M = 0.02


class _IkState:
    def __init__(self, station):
        plant = station.plant
        self.diagram_context = station.create_default_context()
        self.plant_context = plant.GetMyContextFromRoot(self.diagram_context)
        self.arm_indices = np.array(
            plant.GetPositionsFromArray(station.arm, np.arange(plant.num_positions())), dtype=int
        )


# Per-station IK state (plant context, arm position indices), dropped with the station;
# keyed by identity (a Station compares and hashes by identity).
_cache: dict[int, tuple[weakref.ref, _IkState]] = {}


def _state(station) -> _IkState:
    key = id(station)
    hit = _cache.get(key)
    if hit is not None and hit[0]() is station:
        return hit[1]
    st = _IkState(station)
    _cache[key] = (weakref.ref(station, lambda _, key=key: _cache.pop(key, None)), st)
    return st


# Kinematic twins (the cell without objects) per cell configuration: IK of the TCP does
# not depend on the objects, and without their free bodies SNOPT solves about twice as
# fast. Keyed by the configuration's value (few cells are ever used).
_kinematic: dict[str, object] = {}


def _kinematic_station(station):

    if not station.objects:
        return station
    key = repr(station.cell)
    kin = _kinematic.get(key)
    if kin is None:
        if len(_kinematic) >= 4:
            _kinematic.clear()
        kin = build_station(Scene("kinematics", Workspace(), ()), cell=station.cell)
        _kinematic[key] = kin
    return kin


def tcp_pose(station, q: np.ndarray, *, context=None) -> RigidTransform:
    """Forward kinematics: pose X_TG of the TCP in T for arm configuration q."""
    st = _state(station)
    plant = station.plant
    ctx = st.plant_context if context is None else plant.GetMyContextFromRoot(context)
    plant.SetPositions(ctx, station.arm, np.asarray(q, float))
    return station.tcp_frame.CalcPoseInWorld(ctx)


def solve_tcp_pose(
    station, X_TG: RigidTransform, *, q_seed: np.ndarray, context=None
) -> np.ndarray | None:
    """Arm joint angles that put the TCP at X_TG, near q_seed; None when unreachable.

    Args:
        station: The Drake station (its plant, arm instance and TCP frame).
        X_TG: Desired TCP pose in the table frame.
        q_seed: The six joint angles to start from (and to stay close to).
        context: A station context whose other positions (gripper, objects) are kept;
            None uses a cached default context.

    Returns:
        The six joint angles, or None when IK fails (out of reach, limits).
    """
    if context is None:
        station = _kinematic_station(station)
    st = _state(station)
    plant = station.plant
    if context is None:
        plant_context = st.plant_context
    else:
        plant_context = plant.GetMyContextFromRoot(context)
    q_seed = np.asarray(q_seed, float)
    q_all = plant.GetPositions(plant_context).copy()
    q_all[st.arm_indices] = q_seed
    ik = InverseKinematics(plant, plant_context, with_joint_limits=True)
    q = ik.q()
    prog = ik.get_mutable_prog()
    others = np.setdiff1d(np.arange(plant.num_positions()), st.arm_indices)
    if len(others):
        prog.AddBoundingBoxConstraint(q_all[others], q_all[others], q[others])
    p = X_TG.translation()
    tol = np.full(3, POSITION_TOLERANCE_M)
    ik.AddPositionConstraint(
        frameB=station.tcp_frame,
        p_BQ=np.zeros(3),
        frameA=plant.world_frame(),
        p_AQ_lower=p - tol,
        p_AQ_upper=p + tol,
    )
    ik.AddOrientationConstraint(
        frameAbar=plant.world_frame(),
        R_AbarA=X_TG.rotation(),
        frameBbar=station.tcp_frame,
        R_BbarB=RigidTransform().rotation(),
        theta_bound=ORIENTATION_TOLERANCE_RAD,
    )
    arm_q = q[st.arm_indices]
    prog.AddQuadraticErrorCost(np.eye(len(arm_q)), q_seed, arm_q)
    result = Solve(prog, q_all)
    if not result.is_success():
        return None
    q_arm = result.GetSolution(arm_q)
    if float(np.max(np.abs(q_arm - q_seed)[_BRANCH_JOINTS])) > MAX_SEED_JUMP_RAD:
        return None
    # Check the answer by forward kinematics (the solver's tolerance is not ours).
    plant.SetPositions(plant_context, station.arm, q_arm)
    X = station.tcp_frame.CalcPoseInWorld(plant_context)
    if np.linalg.norm(X.translation() - p) > 2 * POSITION_TOLERANCE_M:
        return None
    return q_arm


def straight_via(
    station, X_a: RigidTransform, X_b: RigidTransform, q_a: np.ndarray, *, context=None
) -> tuple[np.ndarray, ...] | None:
    """Arm configurations with the TCP on the straight line from X_a to X_b (both ends
    excluded), one every STRAIGHT_STEP_M, each seeded by the one before; None where one is
    out of reach. A straight line in joint space between two keyframes a vertical move
    apart swings the TCP sideways (up to 1.5 cm over 25 cm); through these it stays on the
    line within the IK's tolerance."""
    pa, pb = X_a.translation(), X_b.translation()
    n = math.ceil(float(np.linalg.norm(pb - pa)) / STRAIGHT_STEP_M)
    out: list[np.ndarray] = []
    q_prev = np.asarray(q_a, float)
    for i in range(1, n):
        X = RigidTransform(X_b.rotation(), pa + (pb - pa) * (i / n))
        q = solve_tcp_pose(station, X, q_seed=q_prev, context=context)
        if q is None:
            return None
        out.append(q)
        q_prev = q
    return tuple(out)


def infer_support(scene: Scene, obj: ObjectState, goal: Pose2) -> str | None:
    """The support under goal's centre (other than obj), or None for the table."""

    for o in scene.objects:
        if o.id != obj.id and o.support and o.on != obj.id:
            if point_in_polygon(np.array([goal.x, goal.y]), o.footprint()):
                return o.id
    return None


def _raised(X: RigidTransform, dz: float) -> RigidTransform:
    return RigidTransform(X.rotation(), X.translation() + [0.0, 0.0, dz])


def keyframe_poses(
    scene: Scene, obj: ObjectState, goal_pose: Pose2, *, grasp: Grasp, on: str | None
) -> tuple[list[tuple[str, RigidTransform]], RigidTransform]:
    """The TCP poses pre_grasp ... retreat and the object's goal pose X_TO."""
    X_TO_start = object_pose(scene, obj)
    after = scene.replaced(obj.moved(goal_pose, on=on))
    X_TO_goal = object_pose(after, after.get(obj.id))
    X_TO_goal = _raised(X_TO_goal, PLACE_DROP_M)
    X_TG_grasp = X_TO_start @ grasp.X_OG
    X_TG_place = X_TO_goal @ grasp.X_OG
    drop = _release_drop(after, after.get(obj.id), grasp, X_TG_place)
    if drop > 0.0:
        # The open fingers do not fit inside the container's walls: let go from above the
        # rim (the object settles on the floor).
        X_TO_goal = _raised(X_TO_goal, drop)
        X_TG_place = _raised(X_TG_place, drop)
    # Lift high enough that the object's bottom clears everything else by 4 cm
    tallest = max(
        (scene.base_height(o) + o.height for o in scene.objects if o.id != obj.id), default=0.0
    )
    bottom = X_TO_start.translation()[2] - obj.height / 2
    # (at most MAX_LIFT_M: taller obstacles are for the path planner to go around).
    lift = min(max(APPROACH_HEIGHT_M, tallest + 0.04 - bottom), MAX_LIFT_M)
    bottom_goal = X_TO_goal.translation()[2] - obj.height / 2
    drop = min(max(APPROACH_HEIGHT_M, tallest + 0.04 - bottom_goal), MAX_LIFT_M)
    poses = [
        ("pre_grasp", _raised(X_TG_grasp, APPROACH_HEIGHT_M)),
        ("grasp", X_TG_grasp),
        ("lift", _raised(X_TG_grasp, lift)),
        ("pre_place", _raised(X_TG_place, drop)),
        ("place", X_TG_place),
        ("release", X_TG_place),
        ("retreat", _raised(X_TG_place, APPROACH_HEIGHT_M)),
    ]
    return poses, X_TO_goal


def release_drop_of(
    scene: Scene, obj: ObjectState, goal_pose: Pose2, *, grasp: Grasp, on: str | None
) -> float:
    """How far above a container's floor the object is let go with this grasp (0: at the
    floor, its open fingers fit inside the walls; or no container)."""
    after = scene.replaced(obj.moved(goal_pose, on=on))
    moved = after.get(obj.id)
    X_TG = _raised(object_pose(after, moved), PLACE_DROP_M) @ grasp.X_OG
    return _release_drop(after, moved, grasp, X_TG)


def _release_drop(after: Scene, obj: ObjectState, grasp: Grasp, X_TG_place) -> float:
    # How far to raise the release in a container so that the open fingers clear its rim
    # (0: they fit inside its walls, or it is no container).
    if obj.on is None or not after.has(obj.on) or not after.get(obj.on).container:
        return 0.0
    box = after.get(obj.on)
    # The narrowest release opening motion may use there (choice, planner._opening).
    opening = min(grasp.closing_width_m + MIN_RELEASE_GAP_M, grasp.open_width_m)
    pads = pad_footprints(X_TG_place, opening)
    # Inside the walls by the collision checker's padding, as it will judge them.
    padded = replace(box, wall=box.wall + ENV_PADDING_M)
    if all(inside_inner(fp, padded) for fp in pads):
        return 0.0
    tcp = X_TG_place.translation()[2] - obj.z
    return release_drop(obj, box, tcp)


def solve_chain(station, poses, q_start, context) -> list[Keyframe] | str:
    """IK of each named TCP pose in turn, each seeded by the last (release keeps place's q):
    the keyframes, or the name of the first pose out of reach."""
    out: list[Keyframe] = []
    q_prev = q_start
    for name, X in poses:
        if out and name == "release":
            q = out[-1].q
        else:
            q = solve_tcp_pose(station, X, q_seed=q_prev, context=context)
        if q is None:
            return name
        out.append(Keyframe(name=name, X_TG=X, q=q))
        q_prev = q
    return out


def grasp_of(keyframes: list[Keyframe], scene: Scene, obj: ObjectState) -> Grasp:
    """The grasp the keyframes use: the candidate whose TCP pose in O matches the grasp
    keyframe's."""
    X_TO = object_pose(scene, obj)
    X_OG = X_TO.inverse() @ next(k for k in keyframes if k.name == "grasp").X_TG

    def mismatch(g: Grasp) -> float:
        R = (g.X_OG.rotation().inverse() @ X_OG.rotation()).matrix()
        return float(np.linalg.norm(g.X_OG.translation() - X_OG.translation())) + float(
            np.linalg.norm(R - np.eye(3))
        )

    return min(grasp_candidates(obj), key=mismatch)
