"""Predicting protective stops before anything is sent: speeds, accelerations, torques.

The UR5e stops itself (a protective stop) when a joint is driven past what it can do.
Before a motion plan goes to the arm, every sample of every move, at the speed it will
really be sent (``speed_fraction`` stretches time: speeds scale by f, accelerations by
f^2), is checked against the cell's joint velocity and acceleration limits, and the
joint torques the twin's dynamics need there (Drake inverse dynamics of the UR5e with
the RG2 and D435 on its flange and the carried object, of its estimated mass, in the
grasp) against the cell's torque limits (``models/cell.yaml``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

JOINT_NAMES = ("shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3")
# Accelerations are estimated by differences of the samples: this much over a limit is
# sampling noise, not a violation.
ACCELERATION_TOLERANCE = 0.02


@dataclass(frozen=True)
class LimitViolation:
    """The first sample of a plan that would break a joint limit."""

    # "velocity", "acceleration" or "torque".
    kind: str
    # Index (0-5) and name of the joint.
    joint: int
    joint_name: str
    # The move (segment name) and the time into it, seconds (at the speed sent).
    segment: str
    time_s: float
    # What it would reach and the limit (rad/s, rad/s^2 or N m, in magnitude).
    value: float
    limit: float

    def message(self) -> str:
        unit = {"velocity": "rad/s", "acceleration": "rad/s^2", "torque": "N m"}[self.kind]
        return (
            f"the '{self.segment}' move would need a {self.kind} of {self.value:.2f} {unit} "
            f"at joint {self.joint_name} ({self.time_s:.2f} s in), over the UR5e's "
            f"{self.limit:.2f} {unit}: the arm would protective-stop; nothing was sent"
        )


@dataclass(frozen=True)
class DynamicsReport:
    """The peaks over a whole plan, as fractions of the limits (<= 1 passes)."""

    # Largest |v| / limit, |a| / limit, |tau| / limit over every sample and joint.
    velocity: float
    acceleration: float
    torque: float
    # Samples checked.
    samples: int
    # The first violation, or None.
    violation: LimitViolation | None = None


class ArmDynamics:
    """Inverse dynamics of the UR5e with its tools and an optional payload in the grasp.

    Args:
        cell: The cell (mount, gripper, camera; the limits are read by ``check_plan``).
    """

    def __init__(self, cell) -> None:
        from pydrake.math import RigidTransform, RollPitchYaw
        from pydrake.multibody.plant import MultibodyPlant
        from pydrake.multibody.tree import SpatialInertia, UnitInertia

        # Imported here for start-up time: it loads shapely, yaml.
        from twin.station import _camera_transform, make_parser

        self.cell = cell
        plant = MultibodyPlant(0.0)
        parser = make_parser(plant)
        (arm,) = parser.AddModelsFromUrl("package://twin_models/ur5e/ur5e.urdf")
        (gripper,) = parser.AddModelsFromUrl("package://twin_models/rg2/rg2.urdf")
        (cam,) = parser.AddModelsFromUrl("package://twin_models/d435/d435.sdf")
        X_TB = RigidTransform(
            RollPitchYaw(0.0, 0.0, math.radians(cell.base.yaw_deg)), list(cell.base.xyz)
        )
        plant.WeldFrames(plant.world_frame(), plant.GetFrameByName("base_link", arm), X_TB)
        tool0 = plant.GetFrameByName("tool0", arm)
        plant.WeldFrames(tool0, plant.GetFrameByName("rg2_base_link", gripper), RigidTransform())
        plant.WeldFrames(tool0, plant.GetFrameByName("d435", cam), _camera_transform(cell))
        # The payload: a body welded at the TCP whose inertia is set per carried object.
        payload = plant.AddRigidBody(
            "payload",
            arm,
            SpatialInertia(1e-9, np.zeros(3), UnitInertia(1e-9, 1e-9, 1e-9)),
        )
        plant.WeldFrames(
            plant.GetFrameByName("rg2_tcp", gripper), payload.body_frame(), RigidTransform()
        )
        plant.Finalize()
        self.plant = plant
        self.context = plant.CreateDefaultContext()
        self._payload = payload
        n = plant.num_velocities()
        self.arm_v = np.array(plant.GetVelocitiesFromArray(arm, np.arange(n)), dtype=int)
        self.arm_q = np.array(plant.GetPositionsFromArray(arm, np.arange(plant.num_positions())))
        self.arm_q = self.arm_q.astype(int)
        self._carrying: str | None = "?"

    def set_payload(self, obj=None, X_GO=None) -> None:
        """The object held (its estimated mass, in the grasp X_GO), or None for none."""
        from pydrake.multibody.tree import SpatialInertia, UnitInertia

        # Imported here for start-up time: it loads shapely, yaml.
        from twin.objects import object_inertia

        key = None if obj is None else obj.id
        if key == self._carrying:
            return
        if obj is None:
            M = SpatialInertia(1e-9, np.zeros(3), UnitInertia(1e-9, 1e-9, 1e-9))
        else:
            M_O = object_inertia(obj)  # about O's origin, in O
            M_G = M_O.ReExpress(X_GO.rotation()).Shift(-X_GO.translation())
            M = M_G
        self._payload.SetSpatialInertiaInBodyFrame(self.context, M)
        self._carrying = key

    def torques(self, q: np.ndarray, v: np.ndarray, a: np.ndarray) -> np.ndarray:
        """Joint torques (N x 6) the arm needs along samples q, v, a (N x 6), N m."""
        plant, ctx = self.plant, self.context
        nq, nv = plant.num_positions(), plant.num_velocities()
        qf, vf, af = np.zeros(nq), np.zeros(nv), np.zeros(nv)
        from pydrake.multibody.tree import MultibodyForces

        forces = MultibodyForces(plant)
        out = np.empty((len(q), len(self.arm_v)))
        for i in range(len(q)):
            qf[self.arm_q], vf[self.arm_v], af[self.arm_v] = q[i], v[i], a[i]
            plant.SetPositions(ctx, qf)
            plant.SetVelocities(ctx, vf)
            plant.CalcForceElementsContribution(ctx, forces)
            tau = plant.CalcInverseDynamics(ctx, af, forces)
            out[i] = tau[self.arm_v]
        return out


def _accelerations(seg) -> np.ndarray:
    t, v = np.asarray(seg.times), np.asarray(seg.velocities)
    if len(t) < 2:
        return np.zeros_like(v)
    return np.gradient(v, t, axis=0)


def check_plan(
    motion_plan, cell, *, speed_fraction: float = 1.0, dynamics: ArmDynamics | None = None
) -> DynamicsReport:
    """Every sample of every move at ``speed_fraction`` against the cell's limits.

    Returns the peaks and the first violation (None when nothing would break a limit).
    """
    # Imported here for start-up time: it loads pydrake, shapely, yaml.
    from twin.motion.types import MoveCommand

    f = float(speed_fraction)
    v_lim = np.asarray(cell.velocity_limits, float)
    a_lim = np.asarray(cell.acceleration_limits, float)
    tau_lim = np.asarray(cell.torque_limits, float)
    dyn = dynamics or ArmDynamics(cell)
    peaks = np.zeros(3)
    first: LimitViolation | None = None
    samples = 0
    for pick in motion_plan.picks:
        held = None
        for cmd in pick.commands:
            if not isinstance(cmd, MoveCommand):
                held = cmd.object_id if cmd.holds else None
                continue
            seg = cmd.segment
            if len(seg.times) < 2:
                continue
            grasp = getattr(pick, "grasp", None)
            obj = _carried_object(motion_plan, pick) if held and grasp is not None else None
            dyn.set_payload(obj, grasp.X_OG.inverse() if obj is not None else None)
            v = np.asarray(seg.velocities) * f
            a = _accelerations(seg) * f * f
            tau = dyn.torques(np.asarray(seg.positions), v, a)
            samples += len(seg.times)
            for kind, value, lim, slack in (
                ("velocity", np.abs(v), v_lim, 1e-6),
                ("acceleration", np.abs(a), a_lim, ACCELERATION_TOLERANCE),
                ("torque", np.abs(tau), tau_lim, 1e-6),
            ):
                ratio = value / lim
                k = ("velocity", "acceleration", "torque").index(kind)
                peaks[k] = max(peaks[k], float(ratio.max()))
                if first is None and float(ratio.max()) > 1.0 + slack:
                    i, j = np.unravel_index(int(np.argmax(ratio)), ratio.shape)
                    first = LimitViolation(
                        kind=kind,
                        joint=int(j),
                        joint_name=JOINT_NAMES[int(j)],
                        segment=seg.name,
                        time_s=float(seg.times[i]) / f,
                        value=float(value[i, j]),
                        limit=float(lim[j]),
                    )
    return DynamicsReport(*peaks, samples=samples, violation=first)


def _carried_object(motion_plan, pick):
    scene = motion_plan.plan_result.initial
    if scene is None or not scene.has(pick.object_id):
        return None
    return scene.get(pick.object_id)
