"""The collision model motion planning checks against: Drake's SceneGraphCollisionChecker.

The checker needs a ``RobotDiagram``, so this module assembles one from the station's
own parts (``twin.station``'s parser, object bodies and self-collision filters): the
UR5e, RG2 and D435 are the robot; the table and the objects (free bodies) are the
environment. ``configure`` sets what the next checks see: where the objects stand, the
finger opening, an object the gripper straddles (excluded), or an object carried, which
is attached to the RG2 housing as an extra robot shape (so that it collides with the
table and the other objects) while its own body is parked far below the table.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from pydrake.math import RigidTransform

from twin.motion.paths import interpolate
from twin.objects import object_pose, object_shape, set_object_poses
from twin.scene import ObjectState, Scene
from twin.station import add_cell_models, filter_self_collisions, make_robot_diagram_builder

# Robot-environment padding of every check, metres (the arm keeps this far from things).
ENV_PADDING_M = 0.002
# Distances beyond this are not computed for clearance figures, metres.
INFLUENCE_DISTANCE_M = 0.10
# Where a carried object's own body is parked (its shape rides on the gripper instead).
_PARKED = RigidTransform([0.0, 0.0, -10.0])
_CARRIED_GROUP = "carried"


def _build_robot_diagram(scene: Scene, cell):

    rdb = make_robot_diagram_builder(time_step=0.0)
    plant, scene_graph = rdb.plant(), rdb.scene_graph()
    models = add_cell_models(plant, scene, cell=cell)
    for obj in scene.objects:
        # Unturned defaults: Drake's checker aborts (a C++ assertion) when interpolating
        # the default configuration does not give back a default quaternion bit for bit,
        # which happens for some yaws; configure() sets the real poses before any check.
        body = plant.GetBodyByName(obj.id, models.objects[obj.id])
        plant.SetDefaultFloatingBaseBodyPose(
            body, RigidTransform(object_pose(scene, obj).translation())
        )
    plant.Finalize()
    filter_self_collisions(plant, scene_graph, models)
    return rdb.Build(), models


class CollisionModel:
    """Collision and clearance checks of arm configurations against one scene's twin.

    Args:
        station: The station (its cell and the set of objects are used).
        padding_m: Robot-environment padding of every check.
    """

    def __init__(self, station, *, padding_m: float = ENV_PADDING_M):
        from pydrake.planning import SceneGraphCollisionChecker

        self.cell = station.cell
        self.padding_m = padding_m
        diagram, models = _build_robot_diagram(station.scene, self.cell)
        arm, gripper, cam = models.robot
        self.table, self.arm, self.gripper, self.objects = (
            models.table,
            arm,
            gripper,
            models.objects,
        )
        self.checker = SceneGraphCollisionChecker(
            model=diagram,
            robot_model_instances=[arm, gripper, cam],
            env_collision_padding=padding_m,
            self_collision_padding=0.0,
            edge_step_size=math.radians(1.0),
        )
        self.plant = self.checker.plant()
        n = self.plant.num_positions()
        self.arm_indices = np.array(self.plant.GetPositionsFromArray(arm, np.arange(n)), dtype=int)
        self.gripper_indices = np.array(
            self.plant.GetPositionsFromArray(gripper, np.arange(n)), dtype=int
        )
        self._fk_context = self.plant.CreateDefaultContext()
        self._q = self.plant.GetPositions(self._fk_context).copy()
        self._housing = self.plant.GetBodyByName("rg2_base_link", gripper)
        self._tcp = self.plant.GetFrameByName("rg2_tcp", gripper)
        self._housing_ignored: list = []
        self._object_indices = np.setdiff1d(
            np.arange(n), np.concatenate([self.arm_indices, self.gripper_indices])
        )
        self._carried: ObjectState | None = None
        self._carry_X_GO: RigidTransform | None = None
        self.acceleration = float(min(self.cell.acceleration_limits))
        lower = self.plant.GetPositionLowerLimits()[self.arm_indices]
        upper = self.plant.GetPositionUpperLimits()[self.arm_indices]
        self._limits = (lower, upper)
        # Checks made so far (for benchmarks).
        self.checks = 0

    def joint_limits(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper UR5e joint limits, radians."""
        return self._limits

    def configure(
        self,
        scene: Scene,
        *,
        opening: float,
        ignore: str | None = None,
        carry: tuple[ObjectState, RigidTransform] | None = None,
        resting_on: str | None = None,
    ) -> None:
        """Set what the next checks see.

        Args:
            scene: Where every object stands.
            opening: Finger opening, metres.
            ignore: An object the robot may touch (the one grasped or just released).
            carry: (object, X_GO) of an object held by the gripper, G the TCP frame.
            resting_on: While carrying: the support (an object id, or "table") the carried
                object touches at one end of the move (lift, lower); the RG2 housing, which
                holds the carried shape, is not checked against it. The fingers still are.
        """
        q = self._q
        set_object_poses(self.plant, self._fk_context, self.objects, scene)
        # The object carried rides on the gripper as an added shape; the one straddled may
        # be touched: both bodies are parked out of the way (cheaper than filtering every
        # robot body against them, and the same for every check).
        for oid in {carry[0].id if carry is not None else None, ignore} - {None}:
            body = self.plant.GetBodyByName(oid, self.objects[oid])
            self.plant.SetFreeBodyPose(self._fk_context, body, _PARKED)
        q_objects = self.plant.GetPositions(self._fk_context)
        q[self._object_indices] = q_objects[self._object_indices]
        q[self.gripper_indices] = opening / 2.0
        wanted: list = []
        if carry is not None and resting_on is not None:
            for below in self._under_the_carried(scene, resting_on):
                if below == "table":
                    wanted += [
                        self.plant.get_body(i) for i in self.plant.GetBodyIndices(self.table)
                    ]
                else:
                    wanted.append(self.plant.GetBodyByName(below, self.objects[below]))
        # Only the filters that change are set (each call updates every checker context).
        now = {b.index(): b for b in self._housing_ignored}
        want = {b.index(): b for b in wanted}
        for i in now.keys() - want.keys():
            self.checker.SetCollisionFilteredBetween(self._housing, now[i], False)
        for i in want.keys() - now.keys():
            self.checker.SetCollisionFilteredBetween(self._housing, want[i], True)
        self._housing_ignored = wanted
        same = (
            carry is not None
            and self._carried is not None
            and carry[0] == self._carried
            and np.allclose(carry[1].GetAsMatrix4(), self._carry_X_GO.GetAsMatrix4())
        )
        if not same:
            self._remove_carried()
            if carry is not None:
                self._add_carried(*carry)

    def _under_the_carried(self, scene, resting_on: str) -> list[str]:
        """The support the carried object touches, and what lies within the padding under it:
        an object lifted off a sheet of paper (1 mm) is that close to the table too."""
        out = [resting_on]
        depth = 0.0
        while out[-1] != "table" and scene.has(out[-1]):
            support = scene.get(out[-1])
            depth += support.height
            if depth > self.padding_m + 1e-9:
                break
            out.append(support.on or "table")
        return out

    def _remove_carried(self) -> None:
        self.checker.RemoveAllAddedCollisionShapes(_CARRIED_GROUP)
        self._carried, self._carry_X_GO = None, None

    def _add_carried(self, obj: ObjectState, X_GO: RigidTransform) -> None:
        X_HG = self.plant.CalcRelativeTransform(
            self._fk_context, self._housing.body_frame(), self._tcp
        )
        self.checker.AddCollisionShapeToBody(
            _CARRIED_GROUP, self._housing, object_shape(obj), X_HG @ X_GO
        )
        self._carried, self._carry_X_GO = obj, X_GO

    def full_q(self, q_arm: np.ndarray) -> np.ndarray:
        q = self._q.copy()
        q[self.arm_indices] = q_arm
        return q

    def is_free(self, q_arm: np.ndarray) -> bool:
        """Whether the arm at q_arm (with what it carries) is clear of everything."""
        self.checks += 1
        return bool(self.checker.CheckConfigCollisionFree(self.full_q(q_arm)))

    def clearance(self, q_arm: np.ndarray) -> float:
        """Least robot-environment distance at q_arm (capped at
        INFLUENCE_DISTANCE_M); the carried object counts as robot, an ignored one not."""
        from pydrake.planning import RobotCollisionType

        c = self.checker.CalcRobotClearance(self.full_q(q_arm), INFLUENCE_DISTANCE_M)
        env = [
            float(d)
            for d, kind in zip(c.distances(), c.collision_types(), strict=True)
            if kind != RobotCollisionType.kSelfCollision
        ]
        # The checker reports distances less the padding; the figure is the true gap.
        return min([INFLUENCE_DISTANCE_M, *(d + self.padding_m for d in env)])

    def min_clearance(self, waypoints, *, step: float = math.radians(1.0)) -> float:
        """Least clearance along a polyline, sampled every `step` of joint motion."""

        best = INFLUENCE_DISTANCE_M
        for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
            for q in interpolate(np.asarray(a), np.asarray(b), step=step):
                best = min(best, self.clearance(q))
        return best

    def neighbour_gap(self, q_arm: np.ndarray, exempt) -> NeighbourGap:
        """The least distance at q_arm (as configured) between the robot and an object not
        in ``exempt`` (the one moved, what it rests on, what rests on it): how close the
        fingers, housing, camera and arm come to a neighbour. The table and a straddled
        (parked) object do not count; configure without ``carry`` (a carried shape rides on
        the housing: its gaps to neighbours are the geometry check's)."""
        from pydrake.planning import RobotCollisionType

        c = self.checker.CalcRobotClearance(self.full_q(q_arm), INFLUENCE_DISTANCE_M)
        best = NeighbourGap(INFLUENCE_DISTANCE_M, None, None)
        for r, o, kind, d in zip(
            c.robot_indices(), c.other_indices(), c.collision_types(), c.distances(), strict=True
        ):
            if kind == RobotCollisionType.kSelfCollision:
                continue
            robot, other = self.plant.get_body(r), self.plant.get_body(o)
            name = self.part_name(other)
            if name not in self.objects or name in exempt:
                continue
            gap = float(d) + self.padding_m
            if gap < best.distance_m:
                best = NeighbourGap(gap, self.part_name(robot), name)
        return best

    # --- what collides --------------------------------------------------------------------

    def part_name(self, body) -> str:
        """A body's name in words the user knows: an object id, "table", "arm:<link>",
        "gripper:<link>" or "camera"."""
        instance = body.model_instance()
        if instance == self.table:
            return "table"
        if instance == self.arm:
            return f"arm:{body.name()}"
        if instance == self.gripper:
            return f"gripper:{body.name()}"
        for oid, inst in self.objects.items():
            if inst == instance:
                return oid
        return "camera"

    def contacts(self, q_arm: np.ndarray) -> list[Contact]:
        """What is in collision at q_arm as configured (padding included), closest first.

        From Drake's own clearance query, so it names exactly what ``is_free`` saw. While
        carrying, a contact of the housing is told apart from one of the carried object by
        checking again without the carried shape.
        """
        from pydrake.planning import RobotCollisionType

        full = self.full_q(q_arm)
        c = self.checker.CalcRobotClearance(full, INFLUENCE_DISTANCE_M)
        found: list[Contact] = []
        for r, o, kind, d in zip(
            c.robot_indices(), c.other_indices(), c.collision_types(), c.distances(), strict=True
        ):
            if d > 0.0:
                continue
            robot, other = self.plant.get_body(r), self.plant.get_body(o)
            part = self.part_name(robot)
            if self._carried is not None and robot.index() == self._housing.index():
                if not self._housing_alone_hits(full, other):
                    part = f"carried:{self._carried.id}"
            found.append(
                Contact(
                    robot_part=part,
                    obstacle=self.part_name(other),
                    distance_m=float(d),
                    self_collision=kind == RobotCollisionType.kSelfCollision,
                )
            )
        found.sort(key=lambda x: x.distance_m)
        return found

    def _housing_alone_hits(self, full_q: np.ndarray, other) -> bool:
        # The housing's own geometry (no carried shape) against `other`.
        obj, X_GO = self._carried, self._carry_X_GO
        self._remove_carried()
        try:
            c = self.checker.CalcRobotClearance(full_q, INFLUENCE_DISTANCE_M)
            return any(
                r == self._housing.index() and o == other.index() and d <= 0.0
                for r, o, d in zip(c.robot_indices(), c.other_indices(), c.distances(), strict=True)
            )
        finally:
            self._add_carried(obj, X_GO)


@dataclass(frozen=True)
class Contact:
    """One collision the checker found: which part of the robot hits what."""

    # "arm:<link>", "gripper:<link>", "camera", or "carried:<id>" (the object held).
    robot_part: str
    # An object id, "table", or a robot part (a self-collision).
    obstacle: str
    # Signed distance less the padding, metres (<= 0).
    distance_m: float
    # Whether the robot hits itself (obstacle is then a robot part).
    self_collision: bool = False


@dataclass(frozen=True)
class NeighbourGap:
    """How close the robot comes to a neighbour (``CollisionModel.neighbour_gap``)."""

    # The least distance, metres (INFLUENCE_DISTANCE_M when nothing is nearer).
    distance_m: float
    # The robot part ("gripper:<link>", "arm:<link>", "camera") and the object, or None.
    robot_part: str | None
    obstacle: str | None


def exempt_from_margin(scene: Scene, object_id: str) -> frozenset[str]:
    """The objects a pick or place of object_id may come near: itself, what it rests on
    (down to the table) and what rests on it."""
    obj = scene.get(object_id)
    below = {o.id for o in scene.chain_below(obj)}
    above = {o.id for o in scene.resting_on(object_id)}
    return frozenset({object_id, *below, *above})
