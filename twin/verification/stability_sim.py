"""The physics half of the stability check: a proposed stack left to settle in Drake.

Only the stack's own objects and the table are simulated (no arm: the gripper has let
go), with the same solids, inertias, friction and point contact as the station, so a
few stacked blocks settle in well under a second of wall time.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from twin.cell import CellConfig
from twin.objects import (
    REST_SPHERE_RADIUS,
    object_geometries,
    object_inertia,
    object_pose,
    rest_points,
)
from twin.scene import Scene
from twin.station import CONTACT_APPROXIMATION

# The physics check: the stack is left to settle this long...
SETTLE_S = 1.0
# ...and each object must stay this close to its planned pose.
SETTLE_TOLERANCE_M = 0.005
SETTLE_TOLERANCE_DEG = 2.0
# The simulated plant's time step, seconds (the station's).
TIME_STEP = 1e-3
# Table slab thickness, metres.
_TABLE_M = 0.05
# Hunt-Crossley dissipation of the contacts, s/m (the station's objects).
_DISSIPATION = 3.0


@dataclass(frozen=True)
class Settled:
    """How far each object of a simulated stack moved from its planned pose."""

    # Object id -> (distance moved, metres; turn, degrees).
    drift: dict[str, tuple[float, float]]

    def worst(self) -> tuple[str, float, float] | None:
        if not self.drift:
            return None
        oid = max(
            self.drift,
            key=lambda k: (
                self.drift[k][0] / SETTLE_TOLERANCE_M + self.drift[k][1] / SETTLE_TOLERANCE_DEG
            ),
        )
        return oid, *self.drift[oid]


def _yaw(R: np.ndarray) -> float:
    return math.atan2(R[1, 0], R[0, 0])


def settle_stacks(
    scene: Scene, ids: Sequence[str], *, seconds: float = 1.0, friction: float | None = None
) -> Settled:
    """Simulate the objects ``ids`` of scene (at their planned poses, at rest) on the table
    for ``seconds``; how far each moved and turned.

    Args:
        scene: The proposed state.
        ids: The objects of the stacks to judge (with everything under them).
        seconds: Simulated settling time.
        friction: Coulomb friction (None: the cell's default).
    """
    from pydrake.geometry import AddContactMaterial, Box, ProximityProperties, Sphere
    from pydrake.math import RigidTransform
    from pydrake.multibody.plant import (
        AddMultibodyPlant,
        CoulombFriction,
        MultibodyPlantConfig,
    )
    from pydrake.systems.analysis import Simulator
    from pydrake.systems.framework import DiagramBuilder

    if friction is None:
        friction = CellConfig().friction
    builder = DiagramBuilder()
    # The station's plant: discrete, its contact solver, rigid point contact.
    config = MultibodyPlantConfig(
        time_step=TIME_STEP, discrete_contact_approximation=CONTACT_APPROXIMATION
    )
    plant, _ = AddMultibodyPlant(config, builder)

    def material() -> ProximityProperties:
        props = ProximityProperties()
        AddContactMaterial(
            dissipation=_DISSIPATION,
            friction=CoulombFriction(friction, friction),
            properties=props,
        )
        return props

    half = max(scene.workspace.size_x, scene.workspace.size_y) + 0.5
    plant.RegisterCollisionGeometry(
        plant.world_body(),
        RigidTransform([0.0, 0.0, -_TABLE_M / 2]),
        Box(2 * half, 2 * half, _TABLE_M),
        "table",
        material(),
    )
    bodies = {}
    for oid in dict.fromkeys(ids):
        obj = scene.get(oid)
        instance = plant.AddModelInstance(f"stack_{oid}")
        body = plant.AddRigidBody(oid, instance, object_inertia(obj))
        for suffix, X_OS, shape in object_geometries(obj):
            plant.RegisterCollisionGeometry(
                body, X_OS, shape, f"{oid}_collision{suffix}", material()
            )
        for k, p_OS in enumerate(rest_points(obj)):
            plant.RegisterCollisionGeometry(
                body, RigidTransform(p_OS), Sphere(REST_SPHERE_RADIUS), f"{oid}_rest{k}", material()
            )
        bodies[oid] = body
    plant.Finalize()
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    pc = plant.GetMyMutableContextFromRoot(context)
    planned = {}
    for oid, body in bodies.items():
        X = object_pose(scene, scene.get(oid))
        planned[oid] = X
        plant.SetFreeBodyPose(pc, body, X)
    simulator = Simulator(diagram, context)
    simulator.AdvanceTo(seconds)
    drift = {}
    for oid, body in bodies.items():
        X = plant.EvalBodyPoseInWorld(pc, body)
        X0 = planned[oid]
        d = float(np.linalg.norm(X.translation() - X0.translation()))
        # The turn of the whole body (a tilt counts as much as a yaw).
        R = X0.rotation().inverse() @ X.rotation()
        turn = math.degrees(R.ToAngleAxis().angle())
        drift[oid] = (d, abs(turn))
    return Settled(drift=drift)
