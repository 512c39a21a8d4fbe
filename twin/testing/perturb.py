"""A perturbed twin standing in for the real cell: the errors between what the twin
believes and what is (``benchmarks/robustness.py``).

The task's scene is the truth; ``worlds`` gives the truth (with its objects' friction and
mass spread, which the simulator's friction grasps feel) and what the twin believes
after its errors (the scene's own, or its labels', friction and mass):

- perception pose and size errors per object (``perception_noise``);
- hand-eye and joint errors seen through the camera (``camera_error_transform``: depth
  points are measured from the true camera pose and mapped with the believed one, so the
  whole table is seen moved by one rigid transform E);
- objects placed off where the scene file says (``placed_off``), for runs without a look.

``offset_plan`` is a motion plan as an arm whose joints read off by dq runs it.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass, replace

import numpy as np

from twin.errors import ConfigError
from twin.motion.types import MoveCommand
from twin.scene import Pose2, Scene, Workspace
from twin.station import build_station

# Friction and mass spread of the truth's objects (the budget: level 1). At level
# L the friction range is L times as wide about its middle (never under MIN_FRICTION) and
# masses are off by up to L * MASS_SPREAD.
FRICTION_RANGE = (0.3, 0.8)
MASS_SPREAD = 0.3
MIN_FRICTION = 0.05


@dataclass(frozen=True)
class Errors:
    """What differs between the twin and the cell in one run."""

    pose_mm: float = 0.0
    yaw_deg: float = 0.0
    size_mm: float = 0.0
    hand_eye_mm: float = 0.0
    hand_eye_deg: float = 0.0
    joint_deg: float = 0.0
    placed_mm: float = 0.0
    # Scale of the truth's friction and mass spread (0: none, 1: the budget).
    friction: float = 0.0
    mass: float = 0.0


# The kinds of error errors_for knows.
KINDS = ("pose", "size", "hand_eye", "joint", "placed", "friction", "mass", "target")
# The target budget.
TARGET = {"pose_mm": 3.0, "yaw_deg": 3.0, "size_mm": 3.0, "hand_eye_mm": 2.0, "hand_eye_deg": 0.3}


def errors_for(kind: str, level: float) -> Errors:
    """The errors of one kind at one size (mm; deg for joint; hand_eye: mm and mm/10 deg)."""
    if kind == "pose":
        return Errors(pose_mm=level, yaw_deg=level)
    if kind == "size":
        return Errors(size_mm=level)
    if kind == "hand_eye":
        return Errors(hand_eye_mm=level, hand_eye_deg=level / 10.0)
    if kind == "joint":
        return Errors(joint_deg=level)
    if kind == "placed":
        return Errors(placed_mm=level)
    if kind == "friction":
        return Errors(friction=level)
    if kind == "mass":
        return Errors(mass=level)
    if kind == "target":
        return Errors(**TARGET, friction=level, mass=level)

    raise ConfigError(f"unknown error kind '{kind}'; use {', '.join(KINDS)}")


def rng_for(*parts) -> np.random.Generator:
    h = hashlib.sha256("/".join(str(p) for p in parts).encode()).digest()
    return np.random.default_rng(int.from_bytes(h[:8], "little"))


def _unit(rng) -> np.ndarray:
    a = rng.uniform(0, 2 * math.pi)
    return np.array([math.cos(a), math.sin(a)])


# --- the perturbed worlds -----------------------------------------------------------------


def stack_of(scene, obj_id) -> list[str]:
    out, todo = [], [obj_id]
    while todo:
        cur = todo.pop()
        out.append(cur)
        todo.extend(o.id for o in scene.resting_on(cur) if o.id not in out)
    return out


def moved_by(scene, ids, dxy, dyaw=0.0, centre=None):

    objs = []
    for oid in ids:
        o = scene.get(oid)
        p = np.array([o.pose.x, o.pose.y])
        if centre is not None and dyaw:
            c, s = math.cos(dyaw), math.sin(dyaw)
            p = centre + np.array([[c, -s], [s, c]]) @ (p - centre)
        p = p + dxy
        objs.append(replace(o, pose=Pose2(float(p[0]), float(p[1]), o.pose.yaw + dyaw)))
    return scene.replaced(*objs)


def placed_off(scene, mm: float, rng):
    """Each stack on the table moved mm in a random direction."""
    for base in [o for o in scene.objects if o.on is None]:
        scene = moved_by(scene, stack_of(scene, base.id), _unit(rng) * mm / 1000.0)
    return scene


def camera_error_transform(cell, errors: Errors, rng) -> tuple[np.ndarray, np.ndarray]:
    """E (4x4): where the twin sees a true table point, from hand-eye and joint errors.

    Depth points are measured in the camera frame and mapped with the camera pose the
    twin believes (X_TC_twin), while they were taken from the true one (X_TC_true):
    p_seen = X_TC_twin @ inv(X_TC_true) @ p_true. Returns (E, the joint offset dq in rad).
    """
    from pydrake.math import RigidTransform

    look = np.asarray(cell.look_q, float)
    q_true = look + np.radians(errors.joint_deg) * rng.choice([-1.0, 1.0], 6)
    w = rng.normal(size=3)
    w *= math.radians(errors.hand_eye_deg) / (np.linalg.norm(w) or 1.0)
    d = rng.normal(size=3)
    d *= errors.hand_eye_mm / 1000.0 / (np.linalg.norm(d) or 1.0)
    station = build_station(Scene("e", Workspace(), ()), cell=cell)
    context = station.create_default_context()
    pc = station.plant_context(context)
    X_FC = station.camera_frame.CalcPose(pc, station.tool0_frame)
    import cv2

    dR = cv2.Rodrigues(w.reshape(3, 1))[0]
    X_FC_true = RigidTransform(X_FC.rotation() @ _rotation(dR), X_FC.translation() + d)
    station.set_arm_q(context, look)
    X_TF_twin = station.tool0_frame.CalcPoseInWorld(pc)
    station.set_arm_q(context, q_true)
    X_TF_true = station.tool0_frame.CalcPoseInWorld(pc)
    E = (X_TF_twin @ X_FC) @ (X_TF_true @ X_FC_true).inverse()
    return E.GetAsMatrix4(), q_true - look


def _rotation(R):
    from pydrake.math import RotationMatrix

    return RotationMatrix(R)


def seen_through(scene, E: np.ndarray):
    """The scene as a camera with error E reports it (each object's centre moved by E)."""

    yaw = math.atan2(E[1, 0], E[0, 0])
    objs = []
    for o in scene.objects:
        c = np.array([o.pose.x, o.pose.y, o.z + o.height / 2, 1.0])
        p = E @ c
        objs.append(replace(o, pose=Pose2(float(p[0]), float(p[1]), o.pose.yaw + yaw)))
    return scene.replaced(*objs)


def perception_noise(scene, errors: Errors, rng):
    """Per-object pose and size errors (footprints; heights only of what nothing rests on)."""

    objs = []
    for o in scene.objects:
        pose = o.pose
        if errors.pose_mm or errors.yaw_deg:
            dxy = _unit(rng) * errors.pose_mm / 1000.0
            dyaw = math.radians(errors.yaw_deg) * rng.choice([-1.0, 1.0])
            pose = Pose2(pose.x + float(dxy[0]), pose.y + float(dxy[1]), pose.yaw + dyaw)
        size = o.size
        if errors.size_mm:
            ds = errors.size_mm / 1000.0 * rng.choice([-1.0, 1.0], 3)  # each dimension
            if scene.resting_on(o.id):
                ds[2] = 0.0
            size = tuple(float(max(0.005, s + e)) for s, e in zip(o.size, ds, strict=True))
        objs.append(replace(o, pose=pose, size=size))
    return scene.replaced(*objs)


def friction_range(level: float) -> tuple[float, float]:
    """The range the truth's friction coefficients are drawn from at a spread's level."""
    mid = (FRICTION_RANGE[0] + FRICTION_RANGE[1]) / 2
    half = level * (FRICTION_RANGE[1] - FRICTION_RANGE[0]) / 2
    return max(MIN_FRICTION, mid - half), mid + half


def physical_spread(scene, errors: Errors, rng):
    """The truth's friction (0.3-0.8 at level 1) and mass (+-30 % at level 1)."""

    objs = []
    for o in scene.objects:
        kw = {}
        if errors.friction:
            kw["friction"] = float(rng.uniform(*friction_range(errors.friction)))
        if errors.mass:
            spread = min(0.95, errors.mass * MASS_SPREAD)
            kw["mass"] = o.estimated_mass() * float(rng.uniform(1 - spread, 1 + spread))
        objs.append(replace(o, **kw))
    return scene.replaced(*objs)


def worlds(task, errors: Errors, cell, seed: int):
    """(truth, what the twin believes, joint offset dq in rad) of one run of a task
    (its ``id`` and ``scene``), drawn from the task, the seed and the errors."""
    rng = rng_for(task.id, seed, errors)
    truth = physical_spread(task.scene, errors, rng)
    dq = np.zeros(6)
    if errors.placed_mm:
        return placed_off(truth, errors.placed_mm, rng), task.scene, dq
    belief = task.scene
    if errors.hand_eye_mm or errors.hand_eye_deg or errors.joint_deg:
        E, dq = camera_error_transform(cell, errors, rng)
        belief = seen_through(belief, E)
    belief = perception_noise(belief, errors, rng)
    return truth, belief, dq


def offset_plan(motion_plan, dq: np.ndarray):
    """The plan as the true arm runs it: every commanded joint angle plus the offset dq."""
    if not np.any(dq):
        return motion_plan

    picks = []
    for pick in motion_plan.picks:
        commands = tuple(
            MoveCommand(replace(c.segment, positions=c.segment.positions + dq[None, :]))
            if isinstance(c, MoveCommand)
            else c
            for c in pick.commands
        )
        picks.append(replace(pick, commands=commands))
    return replace(motion_plan, start_q=motion_plan.start_q + dq, picks=tuple(picks))
