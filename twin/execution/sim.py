"""Running a MotionPlan in a Drake Simulator: the twin's own pick-and-place.

The station is built discrete (``time_step`` 1 ms, SAP contact). The arm's and fingers'
position-controlled actuators (the station's PD gains) track the plan: a
``TrajectorySource`` of the whole plan's joint trajectory (and another of the finger
opening) feeds the plant's desired-state inputs, and Drake's ``InverseDynamics`` in
gravity-compensation mode feeds the actuation input, so the PD only corrects errors.

Grasping is a documented kinematic attachment: when the fingers have closed, the pose of
the object in the TCP frame is read from the simulated state and, until the release,
the object's free body is set to follow the TCP every 5 ms, with the TCP's velocity;
meanwhile the gripper's geometry does not collide with it (the pads would only fight
the attachment) until the gripper has retreated. At the release the object is let go at
rest and falls the last few millimetres onto its support under contact and gravity; the final poses are read from the simulated plant
after it has settled, not copied from the plan. Objects at rest sleep (their floating
joints locked) until grasped or touched: see SETTLE_S. A released object wakes what lies
under it, so that a stack carries it under real contact; after the last release, a scene
with a stack is left awake for STACK_HOLD_S before it is read back, so a tower must stand. Every 5 ms the contact results are
checked for any contact between the robot and anything but the grasped object, and the
robot's clearance to the rest of the scene is measured every 20 ms.
"""

from __future__ import annotations

import math
import time

import numpy as np

from twin.cell import cell_config
from twin.errors import ExecutionError
from twin.execution.base import ExecutionResult, LogEntry
from twin.execution.timeline import Timeline, Window, build_timeline
from twin.geometry import point_in_polygon
from twin.motion.types import GripCommand, MotionPlan
from twin.objects import object_pose
from twin.scene import Pose2, Scene
from twin.station import build_station
from twin.verification.stability import stacked_ids
from twin.viz import start_recording, stop_and_save

# Simulation time step, seconds.
TIME_STEP = 1e-3
# Period of the attachment update and contact check, seconds.
CONTROL_DT = 5e-3
# Period of the clearance measurement, seconds.
CLEARANCE_DT = 2e-2
# A released (or pushed) object is left to settle this long, then sleeps once it moves
# slower than REST_SPEED (m/s) and REST_ANGULAR_SPEED (rad/s): its floating joint is
# locked until the gripper takes it again or the robot touches it. Point contact gives a
# resting ellipsoid no torsional friction, so without sleeping a released vegetable keeps
# creeping about its vertical axis (about 0.2 deg/s) for the rest of the run.
SETTLE_S = 0.3
REST_SPEED = 0.005
REST_ANGULAR_SPEED = 0.05
# Distances beyond this are not measured for the clearance figure, metres.
CLEARANCE_RANGE_M = 0.10
# After the last release, stacks (anything resting on another object) are left awake under
# real contact this long, then read back: a tower must still stand.
STACK_HOLD_S = 2.0
# A released object wakes the objects whose centres lie this close to its own (horizontally),
# so that the stack under it carries it under contact rather than as locked bodies.
WAKE_RADIUS_M = 0.12
# An object rests on another when its bottom is within this of the other's top, metres.
REST_GAP_M = 0.01


def _floating_joint(plant, instance):
    for j in plant.GetJointIndices(instance):
        joint = plant.get_joint(j)
        if joint.num_positions() == 7:
            return joint
    raise ExecutionError("an object of the twin has no floating joint; rebuild the station")


def _at_rest(plant, plant_context, body) -> bool:
    V = plant.EvalBodySpatialVelocityInWorld(plant_context, body)
    return (
        float(np.linalg.norm(V.translational())) < REST_SPEED
        and float(np.linalg.norm(V.rotational())) < REST_ANGULAR_SPEED
    )


def _zero_velocity():
    from pydrake.multibody.math import SpatialVelocity

    return SpatialVelocity(np.zeros(3), np.zeros(3))


def _set_object_poses(station, plant_context, scene: Scene) -> None:

    for obj in scene.objects:
        body = station.object_body(obj.id)
        station.plant.SetFreeBodyPose(plant_context, body, object_pose(scene, obj))
        station.plant.SetFreeBodySpatialVelocity(plant_context, body, _zero_velocity())


def _yaw(R: np.ndarray) -> float:
    return math.atan2(R[1, 0], R[0, 0])


def read_scene(station, context, scene: Scene) -> Scene:
    """The scene as the simulated plant holds it: each object's x, y, yaw, `z` and support.

    An object rests on a support or a stackable object when its centre lies over that one's
    footprint and its bottom is within REST_GAP_M of that one's top (the highest such); its
    `z` is its bottom's measured height.
    """
    from dataclasses import replace

    poses = {}
    for obj in scene.objects:
        X = station.object_pose(context, obj.id)
        p = X.translation()
        poses[obj.id] = (Pose2(float(p[0]), float(p[1]), _yaw(X.rotation().matrix())), float(p[2]))
    moved = []
    for obj in scene.objects:
        pose, z = poses[obj.id]
        bottom = z - obj.height / 2
        on, best_top = None, -1.0
        for sup in scene.objects:
            if sup.id == obj.id or not sup.is_stackable:
                continue
            s_pose, s_z = poses[sup.id]
            # What rests on it stands at its top, or on a container's floor (SPEC `wall`).
            top = s_z - sup.height / 2 + sup.rest_height
            fp = sup.moved(s_pose).footprint()
            if (
                point_in_polygon(np.array([pose.x, pose.y]), fp)
                and abs(bottom - top) <= REST_GAP_M
                # It stands under the object (a bowl on a bowl's floor carries nothing; a
                # 1 mm sheet under a box does).
                and s_z - sup.height / 2 < bottom - 2e-5
                and top > best_top
            ):
                on, best_top = sup.id, top
        moved.append(replace(obj.moved(pose, on=on), z=max(bottom, 0.0)))
    # The measured heights, not the chain's: `on` then checks them (SPEC, within 5 mm).
    return replace(scene, objects=tuple(moved))


class SimExecutor:
    """Runs motion plans on the Drake twin.

    Args:
        cell: The cell configuration (None: the default models/cell.yaml).
        meshcat: Draw (and record) the run in this Meshcat; see ``html``.
        html: Write the recorded run as a static HTML page here (needs meshcat).
        time_step: The plant's time step, seconds.
        slip: Id of an object whose grasp slips (a disturbance, to test recovery).
    """

    def __init__(
        self,
        cell=None,
        *,
        meshcat=None,
        html=None,
        time_step: float = TIME_STEP,
        slip: str | None = None,
    ):
        self.cell = cell
        self.meshcat = meshcat
        self.html = html
        self.time_step = time_step
        # A disturbance: the grasp of this object slips as it is lifted.
        self.slip = slip

    def _build(self, scene: Scene, timeline: Timeline):
        from pydrake.systems.controllers import InverseDynamics
        from pydrake.systems.primitives import MatrixGain, TrajectorySource
        from pydrake.trajectories import PiecewisePolynomial

        arm_traj = PiecewisePolynomial.CubicHermite(
            timeline.arm_times, timeline.arm_q.T.copy(), timeline.arm_v.T.copy()
        )
        half = (timeline.grip_width / 2.0)[None, :].repeat(2, axis=0)
        grip_traj = PiecewisePolynomial.FirstOrderHold(timeline.grip_times, half)

        def extend(parts) -> None:
            # The station sets the actuators' PD gains; this adds what drives them.
            b, plant = parts.builder, parts.plant
            arm_src = b.AddSystem(TrajectorySource(arm_traj, output_derivative_order=1))
            arm_src.set_name("arm_trajectory")
            b.Connect(arm_src.get_output_port(), plant.get_desired_state_input_port(parts.arm))
            grip_src = b.AddSystem(TrajectorySource(grip_traj, output_derivative_order=1))
            grip_src.set_name("gripper_trajectory")
            b.Connect(grip_src.get_output_port(), plant.get_desired_state_input_port(parts.gripper))
            gravity = b.AddSystem(
                InverseDynamics(plant, InverseDynamics.InverseDynamicsMode.kGravityCompensation)
            )
            gravity.set_name("gravity_compensation")
            b.Connect(plant.get_state_output_port(), gravity.get_input_port_estimated_state())
            # Generalized forces -> actuator efforts (the actuated joints' entries).
            select = b.AddSystem(MatrixGain(plant.MakeActuationMatrix().T))
            b.Connect(gravity.get_output_port_generalized_force(), select.get_input_port())
            b.Connect(select.get_output_port(), plant.get_actuation_input_port())

        return build_station(
            scene, cell=self.cell, time_step=self.time_step, meshcat=self.meshcat, extend=extend
        )

    def execute(self, motion_plan: MotionPlan, *, scene: Scene) -> ExecutionResult:
        """Simulate the plan from scene; the final scene is read from the plant.

        Raises:
            ExecutionError: the simulation failed (the message says where).
        """
        from pydrake.systems.analysis import Simulator

        wall0 = time.perf_counter()
        first_open = next(
            (c.command.width_m for c in motion_plan.commands() if isinstance(c, GripCommand)),
            (self.cell or cell_config()).gripper.max_opening_m,
        )
        tl = build_timeline(motion_plan, initial_width=first_open, slip=self.slip)
        station = self._build(scene, tl)
        context = station.diagram.CreateDefaultContext()
        station.set_arm_q(context, motion_plan.start_q)
        station.set_gripper_opening(context, first_open)
        _set_object_poses(station, station.plant.GetMyMutableContextFromRoot(context), scene)
        simulator = Simulator(station.diagram, context)
        simulator.set_target_realtime_rate(0.0)
        drawing = self.meshcat is not None and station.visualizer is not None
        if drawing:
            start_recording(station)
        run = _SimRun(station, context, tl)
        t = 0.0
        try:
            simulator.Initialize()
            while t < tl.end - 1e-9:
                t = min(t + CONTROL_DT, tl.end)
                simulator.AdvanceTo(t)
                run.tick(t)
            stacks = stacked_ids(read_scene(station, context, scene))
            if stacks:
                # Real contact through the whole stack: none of it sleeps while it must stand.
                run.wake(stacks)
                end = t + STACK_HOLD_S
                while t < end - 1e-9:
                    t = min(t + CONTROL_DT, end)
                    simulator.AdvanceTo(t)
                    run.tick(t)
                run.log.append(LogEntry(t, f"stacks left standing {STACK_HOLD_S:.1f} s"))
        except RuntimeError as e:
            raise ExecutionError(f"the simulation failed at t={t:.2f} s: {e}") from None
        if drawing:
            stop_and_save(station, self.html)
        return ExecutionResult(
            final=read_scene(station, context, scene),
            collision_free=not run.contacts,
            min_clearance_m=float(run.min_clearance),
            planning_s=motion_plan.planning_s,
            simulated_s=float(t),
            wall_s=time.perf_counter() - wall0,
            log=tuple(sorted(run.log, key=lambda e: e.t)),
            completed=True,
            contacts=tuple(run.contacts),
        )


class _SimRun:
    """The state of one simulated run, advanced every CONTROL_DT by ``tick``.

    Holds the grasp attachment, which objects sleep, the transient collision filter
    between the fingers and the held object, and what was seen (contacts, clearance).
    """

    def __init__(self, station, context, timeline: Timeline) -> None:
        plant = station.plant
        self.station, self.plant, self.context, self.tl = station, plant, context, timeline
        self.pc = plant.GetMyMutableContextFromRoot(context)
        robot = [
            plant.get_body(i)
            for inst in (station.arm, station.gripper, station.camera)
            for i in plant.GetBodyIndices(inst)
        ]
        self.robot_bodies = {int(b.index()) for b in robot}
        self.robot_geoms = {g for b in robot for g in plant.GetCollisionGeometriesForBody(b)}
        inspector = station.scene_graph.model_inspector()
        self.body_of_geom = {}
        for g in inspector.GetAllGeometryIds():
            body = plant.GetBodyFromFrameId(inspector.GetFrameId(g))
            if body is not None:
                self.body_of_geom[g] = body
        self.filters = station.scene_graph.collision_filter_manager(
            station.scene_graph.GetMyMutableContextFromRoot(context)
        )
        self.finger_filter = None  # (declaration id, end time)
        self.log = [LogEntry(t, e) for t, e in timeline.events]
        self.contacts: list[str] = []
        self.min_clearance = CLEARANCE_RANGE_M
        self.attached: tuple[object, object] | None = None  # (body, X_GO)
        self.window_i = 0
        self.next_clear = 0.0
        # Objects at rest sleep: their floating joints are locked (see REST_SPEED).
        self.joints = {oid: _floating_joint(plant, inst) for oid, inst in station.objects.items()}
        for j in self.joints.values():
            j.Lock(self.pc)
        self.wake_until: dict[str, float] = {}  # object id -> earliest time it may sleep again

    def tick(self, t: float) -> None:
        """Everything done between two simulator steps, at simulated time t."""
        self._sleep_settled(t)
        w = self.tl.holds[self.window_i] if self.window_i < len(self.tl.holds) else None
        if self.attached is None and w is not None and w.start <= t < w.end:
            self._attach(w, t)
        if self.attached is not None and w is not None and t >= w.end:
            self._release(w, t)
        if self.finger_filter is not None and self.attached is None and t >= self.finger_filter[1]:
            self.filters.RemoveDeclaration(self.finger_filter[0])
            self.finger_filter = None
        if self.attached is not None:
            self._follow_tcp()
        self._check_contacts(t)
        if t >= self.next_clear:
            self.next_clear = t + CLEARANCE_DT
            self.min_clearance = min(self.min_clearance, self._clearance(t))

    def _sleep_settled(self, t: float) -> None:
        for oid, t_sleep in list(self.wake_until.items()):
            if t >= t_sleep and _at_rest(self.plant, self.pc, self.station.object_body(oid)):
                self.joints[oid].Lock(self.pc)
                del self.wake_until[oid]

    def _attach(self, w: Window, t: float) -> None:
        from pydrake.geometry import CollisionFilterDeclaration, GeometrySet

        plant, pc = self.plant, self.pc
        body = self.station.object_body(w.object_id)
        self.joints[w.object_id].Unlock(pc)
        self.wake_until.pop(w.object_id, None)
        X_WG = self.station.tcp_frame.CalcPoseInWorld(pc)
        self.attached = (body, X_WG.inverse() @ plant.EvalBodyPoseInWorld(pc, body))
        self.log.append(LogEntry(t, f"grasped {w.object_id}"))
        # The held object rides on the TCP; the gripper's geometry stops colliding with it
        # (the pads would only fight the attachment) until the gripper has retreated.
        fingers = GeometrySet(
            [
                g
                for i in plant.GetBodyIndices(self.station.gripper)
                for g in plant.GetCollisionGeometriesForBody(plant.get_body(i))
            ]
        )
        held = GeometrySet(plant.GetCollisionGeometriesForBody(body))
        fid = self.filters.ApplyTransient(
            CollisionFilterDeclaration().ExcludeBetween(fingers, held)
        )
        end = next(
            (
                u.end
                for u in self.tl.touches
                if u.object_id == w.object_id and u.start >= w.end - 1e-9
            ),
            w.end,
        )
        self.finger_filter = (fid, end)

    def wake(self, ids) -> None:
        """Unlock these objects for the rest of the run (they never sleep again)."""
        for oid in ids:
            joint = self.joints[oid]
            if joint.is_locked(self.pc):
                joint.Unlock(self.pc)
            self.wake_until[oid] = float("inf")

    def _release(self, w: Window, t: float) -> None:
        # Let go at rest: the arm stands still while the fingers open (a slipping grasp
        # lets go wherever the object is, and it falls).
        self.plant.SetFreeBodySpatialVelocity(self.pc, self.attached[0], _zero_velocity())
        self.wake_until[w.object_id] = t + SETTLE_S
        # What it lands on carries it under contact too (a stack, not locked bodies).
        p = self.plant.EvalBodyPoseInWorld(self.pc, self.attached[0]).translation()
        for oid, joint in self.joints.items():
            if oid == w.object_id:
                continue
            q = self.plant.EvalBodyPoseInWorld(self.pc, self.station.object_body(oid)).translation()
            if math.hypot(q[0] - p[0], q[1] - p[1]) <= WAKE_RADIUS_M and q[2] < p[2]:
                if joint.is_locked(self.pc):
                    joint.Unlock(self.pc)
                self.wake_until[oid] = max(self.wake_until.get(oid, 0.0), t + SETTLE_S)
        self.attached = None
        self.window_i += 1
        self.log.append(LogEntry(t, f"released {w.object_id}"))

    def _follow_tcp(self) -> None:
        body, X_GO = self.attached
        tcp = self.station.tcp_frame
        self.plant.SetFreeBodyPose(self.pc, body, tcp.CalcPoseInWorld(self.pc) @ X_GO)
        self.plant.SetFreeBodySpatialVelocity(
            self.pc, body, tcp.CalcSpatialVelocityInWorld(self.pc)
        )

    def _check_contacts(self, t: float) -> None:
        # Contacts between the robot and anything but the held object.
        from pydrake.multibody.tree import BodyIndex

        plant = self.plant
        held_index = int(self.attached[0].index()) if self.attached is not None else None
        results = plant.get_contact_results_output_port().Eval(self.pc)
        for k in range(results.num_point_pair_contacts()):
            info = results.point_pair_contact_info(k)
            a, b = int(info.bodyA_index()), int(info.bodyB_index())
            if (a in self.robot_bodies) == (b in self.robot_bodies):
                continue
            other = b if a in self.robot_bodies else a
            other_name = plant.get_body(BodyIndex(other)).name()
            if other == held_index or self.tl.grasp_phase(t, margin=CONTROL_DT) == other_name:
                continue
            robot_name = plant.get_body(BodyIndex(a if a in self.robot_bodies else b)).name()
            what = f"{robot_name}-{other_name}"
            if other_name in self.joints:  # an object pushed: it moves under contact
                if self.joints[other_name].is_locked(self.pc):
                    self.joints[other_name].Unlock(self.pc)
                self.wake_until[other_name] = t + SETTLE_S
            if not any(what in c for c in self.contacts):
                self.contacts.append(f"{what} at t={t:.2f} s")
                self.log.append(LogEntry(t, f"contact {what}"))

    def _clearance(self, t: float) -> float:
        # Least distance between robot geometry and anything but the held (or being
        # grasped) object; robot-robot pairs are left out.
        sg = self.station.scene_graph
        query = sg.get_query_output_port().Eval(sg.GetMyContextFromRoot(self.context))
        held = self.attached[0].name() if self.attached is not None else None
        skip = held or self.tl.grasp_phase(t, margin=CONTROL_DT)
        best = CLEARANCE_RANGE_M
        for pair in query.ComputeSignedDistancePairwiseClosestPoints(CLEARANCE_RANGE_M):
            ra, rb = pair.id_A in self.robot_geoms, pair.id_B in self.robot_geoms
            if ra == rb:
                continue
            other = self.body_of_geom.get(pair.id_B if ra else pair.id_A)
            if other is not None and skip is not None and other.name() == skip:
                continue
            best = min(best, float(pair.distance))
        return best
