"""Running a MotionPlan in a Drake Simulator: the twin's own pick-and-place.

The station is built discrete (``time_step`` TIME_STEP, SAP contact). The arm's and
fingers' position-controlled actuators (the station's PD gains) track the plan: a
``TrajectorySource`` of the whole plan's joint trajectory (and another of the finger
opening) feeds the plant's desired-state inputs, and Drake's ``InverseDynamics`` in
gravity-compensation mode feeds the actuation input, so the PD only corrects errors.

Grasping is physical: the fingers close on the object and are then driven narrower than
it (``GRIP_SQUEEZE_M``); their actuators' effort limit is the cell's grip force
(models/cell.yaml ``gripper.force_n``), so that is what presses on the object, and only
friction (the object's ``friction`` against the pads' ``pad_friction``, under Drake's
contact) holds it up. An object too heavy or too slippery slides out; one held off its
centre of mass turns in the fingers. The pads touch objects through hydroelastic contact
(a pressure patch, so a grip resists twisting as a rubber pad does); everything else is
point contact (see twin.station). While an object is held, its pose in the TCP frame is
compared with the one it had when the grip closed: a drift over SLIP_TOLERANCE_M or a
turn over SLIP_TOLERANCE_DEG is a slip, reported in ``ExecutionResult.slips``.

At the release the fingers open and the object settles under contact and gravity; the
final poses are read from the simulated plant, not copied from the plan. Nothing sleeps
and nothing is attached. After the last release, a scene with a stack is left to stand
for STACK_HOLD_S before it is read back, so a tower must stand. Every 5 ms the contact
results are checked for any contact between the robot and anything but the grasped
object, and the robot's clearance to the rest of the scene is measured every 20 ms.
"""

from __future__ import annotations

import math
import time

import numpy as np

from twin.cell import cell_config
from twin.errors import ExecutionError
from twin.execution.base import ExecutionResult, LogEntry, Slip
from twin.execution.timeline import Timeline, Window, build_timeline
from twin.geometry import point_in_polygon
from twin.motion.types import GripCommand, MotionPlan
from twin.objects import object_pose
from twin.scene import Pose2, Scene
from twin.station import build_station
from twin.verification.stability import stacked_ids
from twin.viz import start_recording, stop_and_save

# Simulation time step, seconds. Measured on the eggplant pick-and-place (8.8 s simulated,
# CPU seconds): attachment + sleeping at 1 ms 4.4 s; friction grasps with point-contact
# pads 9.9 s at 1 ms, 6.1 s at 2 ms; hydroelastic pads 27.6 s at 1 ms (objects' rigid
# meshes at 5 mm), 20.9 s (10 mm), 10.8 s at 2 ms (10 mm), each placing within 1 mm and
# 0.1 deg. But at 2 ms a 9 mm phone held by 4 mm of its sides falls out of the fingers
# (at the lift or in the transfer, with pad moduli 0.5, 2 and 10 MPa); at 1 ms it is
# placed within 0.1 mm. So 1 ms: SAP's implicit PD keeps the stiff arm gains stable at
# either.
TIME_STEP = 1e-3
# Period of the slip watch and contact check, seconds.
CONTROL_DT = 5e-3
# Period of the clearance measurement, seconds.
CLEARANCE_DT = 2e-2
# The fingers are driven this much narrower than the object while they hold it: the PD
# then asks for more than the effort limit (the grip force) at any object width, so the
# force on the object is the limit's.
GRIP_SQUEEZE_M = 0.02
# A held object whose pose in the TCP frame drifts further than this (metres) or turns
# further than this (degrees) from where the closed grip had it has slipped.
SLIP_TOLERANCE_M = 0.005
SLIP_TOLERANCE_DEG = 5.0
# Distances beyond this are not measured for the clearance figure, metres.
CLEARANCE_RANGE_M = 0.10
# After the last release, stacks (anything resting on another object) are left awake under
# real contact this long, then read back: a tower must still stand.
STACK_HOLD_S = 2.0
# An object rests on another when its bottom is within this of the other's top, metres.
REST_GAP_M = 0.01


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
        slip: Id of an object whose grasp slips (a disturbance, to test recovery): the
            fingers open during its lift.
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
        tl = build_timeline(
            motion_plan, initial_width=first_open, slip=self.slip, squeeze_m=GRIP_SQUEEZE_M
        )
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
            slips=tuple(run.slips),
        )


class _SimRun:
    """The state of one simulated run, advanced every CONTROL_DT by ``tick``.

    Watches each held object's pose in the TCP frame (slips) and what was seen (contacts,
    clearance).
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
        self.log = [LogEntry(t, e) for t, e in timeline.events]
        self.contacts: list[str] = []
        self.slips: list[Slip] = []
        self.min_clearance = CLEARANCE_RANGE_M
        # The hold being watched: (window, body, X_GO when the grip closed, worst drift m,
        # worst turn deg, time of the worst).
        self.held: list | None = None
        self.window_i = 0
        self.next_clear = 0.0

    def tick(self, t: float) -> None:
        """Everything done between two simulator steps, at simulated time t."""
        w = self.tl.holds[self.window_i] if self.window_i < len(self.tl.holds) else None
        if self.held is None and w is not None and w.start <= t < w.end:
            self._grip_closed(w, t)
        if self.held is not None:
            self._watch_hold(t)
            if t >= self.held[0].end:
                self._grip_opened(t)
        self._check_contacts(t)
        if t >= self.next_clear:
            self.next_clear = t + CLEARANCE_DT
            self.min_clearance = min(self.min_clearance, self._clearance(t))

    def _X_GO(self, body):
        X_WG = self.station.tcp_frame.CalcPoseInWorld(self.pc)
        return X_WG.inverse() @ self.plant.EvalBodyPoseInWorld(self.pc, body)

    def _grip_closed(self, w: Window, t: float) -> None:
        body = self.station.object_body(w.object_id)
        self.held = [w, body, self._X_GO(body), 0.0, 0.0, t]
        self.log.append(LogEntry(t, f"grasped {w.object_id}"))

    def _watch_hold(self, t: float) -> None:
        w, body, X0, drift, turn, _ = self.held
        X = self._X_GO(body)
        d = float(np.linalg.norm(X.translation() - X0.translation()))
        a = math.degrees(abs(X0.rotation().inverse().multiply(X.rotation()).ToAngleAxis().angle()))
        if d > drift or a > turn:
            self.held[3], self.held[4], self.held[5] = max(d, drift), max(a, turn), t
        if (d > SLIP_TOLERANCE_M or a > SLIP_TOLERANCE_DEG) and not (
            self.slips and self.slips[-1].object_id == w.object_id and self.slips[-1].t >= w.start
        ):
            slip = Slip(w.object_id, t, d, a)
            self.log.append(LogEntry(t, slip.sentence()))
            self.slips.append(slip)

    def _grip_opened(self, t: float) -> None:
        w, _, _, drift, turn, _ = self.held
        # The slip record carries the worst of the whole hold.
        if self.slips and self.slips[-1].object_id == w.object_id and self.slips[-1].t >= w.start:
            first = self.slips[-1]
            self.slips[-1] = Slip(w.object_id, first.t, drift, turn)
        self.held = None
        self.window_i += 1
        self.log.append(LogEntry(t, f"released {w.object_id}"))

    def _check_contacts(self, t: float) -> None:
        # Contacts between the robot and anything but the held object.
        from pydrake.multibody.tree import BodyIndex

        plant = self.plant
        held_index = int(self.held[1].index()) if self.held is not None else None
        results = plant.get_contact_results_output_port().Eval(self.pc)
        pairs = [
            (
                int(results.point_pair_contact_info(k).bodyA_index()),
                int(results.point_pair_contact_info(k).bodyB_index()),
            )
            for k in range(results.num_point_pair_contacts())
        ]
        inspector = self.station.scene_graph.model_inspector()
        for k in range(results.num_hydroelastic_contacts()):
            info = results.hydroelastic_contact_info(k)
            surface = info.contact_surface()
            pairs.append(
                tuple(int(self.body_of_geom[g].index()) for g in (surface.id_M(), surface.id_N()))
            )
        del inspector
        for a, b in pairs:
            if (a in self.robot_bodies) == (b in self.robot_bodies):
                continue
            other = b if a in self.robot_bodies else a
            other_name = plant.get_body(BodyIndex(other)).name()
            if other == held_index or self.tl.grasp_phase(t, margin=CONTROL_DT) == other_name:
                continue
            robot_name = plant.get_body(BodyIndex(a if a in self.robot_bodies else b)).name()
            what = f"{robot_name}-{other_name}"
            if not any(what in c for c in self.contacts):
                self.contacts.append(f"{what} at t={t:.2f} s")
                self.log.append(LogEntry(t, f"contact {what}"))

    def _clearance(self, t: float) -> float:
        # Least distance between robot geometry and anything but the held (or being
        # grasped) object; robot-robot pairs are left out.
        sg = self.station.scene_graph
        query = sg.get_query_output_port().Eval(sg.GetMyContextFromRoot(self.context))
        held = self.held[1].name() if self.held is not None else None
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
