"""The reachability check: the RG2 can hold each moved object and the UR5e move it.

For every placement of a step, in order, ``twin.motion.choice.grasp_options`` tries the
RG2's grasp candidates (both closing axes where they fit the 110 mm stroke, off-centre,
flipped) exactly as motion planning will: IK of pre-grasp, grasp, lift, pre-place,
place and retreat, and motion's ``CollisionModel`` on each keyframe and on the straight
moves between them (the open fingers on the way down, the carried object, the arm). A
refusal names what Drake found in collision and whether at the pick or the place. The
station and the collision model are built once per set of objects.
"""

from __future__ import annotations

import logging
from collections import OrderedDict

import numpy as np

from twin.errors import PlanningError
from twin.plan import Finding, StepProposal
from twin.result import CheckOutcome
from twin.scene import Scene
from twin.station import build_station
from twin.verification.geometry import twin_key

# Stations kept, keyed by the objects' ids, shapes and sizes.
_CACHE_SIZE = 4


class ReachabilityChecker:
    """Grasp and IK of every pick and place of a step, on a cached station."""

    def __init__(self, cell=None, *, finger_clearance: bool = True):
        self.cell = cell
        self.finger_clearance = finger_clearance
        self._stations: OrderedDict[tuple, object] = OrderedDict()
        self._models: OrderedDict[int, tuple] = OrderedDict()
        # Stations built so far.
        self.builds = 0

    def station_for(self, scene: Scene):
        """A station of the cell with this scene's objects (cached per set of objects)."""

        key = twin_key(scene)
        station = self._stations.get(key)
        if station is None:
            station = build_station(scene, cell=self.cell)
            if self.cell is None:
                self.cell = station.cell
            self.builds += 1
            self._stations[key] = station
            while len(self._stations) > _CACHE_SIZE:
                self._stations.popitem(last=False)
        self._stations.move_to_end(key)
        return station

    def model_for(self, station):
        """Motion's collision model of the station (cached with it)."""
        # Imported here for start-up time: it loads pydrake.
        from twin.motion.model import CollisionModel

        key = id(station)
        model = self._models.get(key)
        if model is None or model[0] is not station:
            # The checker logs an INFO line about its contexts; keep `twin plan` quiet.
            log = logging.getLogger("drake")
            level = log.level
            log.setLevel(max(level, logging.WARNING))
            try:
                model = (station, CollisionModel(station))
            finally:
                log.setLevel(level)
            self._models[key] = model
            while len(self._models) > _CACHE_SIZE:
                self._models.popitem(last=False)
        return model[1]

    def check(self, *, before: Scene, after: Scene, proposal: StepProposal) -> CheckOutcome:
        """Whether every placement of the step can be picked and placed by the arm."""
        # Imported here for start-up time: it loads pydrake.
        from twin.motion.choice import grasp_options
        from twin.motion.grasp import describe

        del after  # each pick is solved from the scene as it is when that pick starts
        station = self.station_for(before)
        model = self.model_for(station) if self.finger_clearance else None
        current = before
        widths = []
        # Moved-aside bystanders are picked and placed first, in order (SPEC "Making room").
        for p in proposal.executed:
            obj = current.get(p.id)
            try:
                best = grasp_options(
                    station,
                    current,
                    obj,
                    p.pose,
                    on=p.on,
                    q_start=np.asarray(station.cell.look_q, float),
                    collisions=model,
                    enough=1,  # one feasible grasp proves the move; planning compares more
                )[0]
            except PlanningError as e:
                failure = getattr(e, "failure", None)  # a GraspRefusal's nearest miss
                found = None if failure is None else finding_of(failure)
                return CheckOutcome("reachability", False, str(e), finding=found)
            widths.append(f"{obj.id} grasped {describe(best.grasp)}")
            current = current.replaced(obj.moved(p.pose, on=p.on))
        fingers = (
            ", the fingers and the carried object clear everything" if self.finger_clearance else ""
        )
        return CheckOutcome(
            "reachability",
            True,
            f"{'; '.join(widths)}; IK solved for pre-grasp, grasp, lift, pre-place, place "
            f"and retreat{fingers}",
        )


def finding_of(failure) -> Finding:
    """A motion GraspFailure (object, reason, phase, keyframe, obstacle, robot part) as the
    verifier's typed finding."""
    numbers = () if failure.opening_m is None else (("opening_m", float(failure.opening_m)),)
    if getattr(failure, "clearance_m", None) is not None:
        # A neighbour nearer the robot than the margin (twin.motion.choice._margin_failure).
        numbers += (
            ("clearance_m", float(failure.clearance_m)),
            ("margin_m", float(failure.margin_m)),
        )
    hold = getattr(failure, "hold", None)
    if hold is not None:
        # A grip friction cannot carry (twin.motion.hold): its figures.
        numbers += tuple(
            (name, float(getattr(hold, name)))
            for name in ("mass_kg", "friction", "force_n", "weight_n", "carry_n", "torque_nm")
        ) + (("torsion_nm", float(hold.torsion_nm)), ("offset_m", float(hold.offset_m)))
    return Finding(
        object_id=failure.object_id,
        reason=failure.reason,
        phase=failure.phase,
        keyframe=failure.keyframe,
        obstacle=failure.obstacle,
        robot_part=failure.robot_part,
        numbers=numbers,
    )


def refusal_before_proposing(scene: Scene, ids, cell=None) -> str | None:
    """Why one of these objects cannot be picked by any grasp (too thin, too wide, too
    heavy or slippery for the grip: ``twin.motion.hold``), so that no planning round is
    spent on it; None when each may be."""
    # Imported here for start-up time: it loads pydrake.
    from twin.motion.grasp import fit_problem
    from twin.motion.hold import hold_problem

    for oid in ids:
        if scene.has(oid):
            problem = fit_problem(scene.get(oid))
            if problem is not None:
                return problem
            held = hold_problem(scene.get(oid), cell)
            if held is not None:
                return held.describe()
    return None
