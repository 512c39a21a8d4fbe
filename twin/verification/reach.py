"""The reachability check: the RG2 can hold each moved object and the UR5e reach it.

For every placement of a step, in order, ``twin.motion.ik.keyframes_for`` chooses the
grasp (``choose_grasp``: the object must fit the RG2's 110 mm stroke along one of its
axes) and solves IK for pre-grasp, grasp, lift, pre-place, place and retreat. Then the
open fingers must pass the neighbours on the way down to the grasp and to the place
(motion's ``CollisionModel``, at the narrowest opening motion would use): an object set
1 cm from another along the closing axis is valid on the table, but the RG2 cannot put
it there. The station and the collision model are built once per set of objects.
"""

from __future__ import annotations

import logging
from collections import OrderedDict

from twin.errors import PlanningError
from twin.reasoning.types import StepProposal
from twin.result import CheckOutcome
from twin.scene import Scene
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
        from twin.station import build_station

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
        from twin.motion.ik import grasp_of, keyframes_for

        del after  # each pick is solved from the scene as it is when that pick starts
        station = self.station_for(before)
        current = before
        widths = []
        # Moved-aside bystanders are picked and placed first, in order.
        for p in proposal.executed:
            obj = current.get(p.id)
            try:
                keyframes = keyframes_for(station, current, obj, p.pose, on=p.on)
            except PlanningError as e:
                return CheckOutcome("reachability", False, str(e))
            grasp = grasp_of(keyframes, current, obj)
            placed = current.replaced(obj.moved(p.pose, on=p.on))
            if self.finger_clearance:
                blocked = self._fingers_blocked(station, current, placed, obj, grasp, keyframes)
                if blocked:
                    return CheckOutcome("reachability", False, blocked)
            widths.append(f"{obj.id} grasped {grasp.closing_width_m * 1000:.0f} mm wide")
            current = placed
        fingers = ", the open fingers clear the neighbours" if self.finger_clearance else ""
        return CheckOutcome(
            "reachability",
            True,
            f"{'; '.join(widths)}; IK solved for pre-grasp, grasp, lift, pre-place, place "
            f"and retreat{fingers}",
        )

    def _fingers_blocked(self, station, before, placed, obj, grasp, keyframes) -> str | None:
        from twin.motion.paths import interpolate
        from twin.motion.planner import MIN_FINGER_GAP_M

        model = self.model_for(station)
        k = {kf.name: kf for kf in keyframes}
        width = min(grasp.closing_width_m + MIN_FINGER_GAP_M, grasp.open_width_m)
        for scene, (above, at), doing, where in (
            (before, ("pre_grasp", "grasp"), "picking", obj.pose),
            (placed, ("pre_place", "place"), "placing", placed.get(obj.id).pose),
        ):
            model.configure(scene, opening=width, ignore=obj.id)
            if all(model.is_free(q) for q in interpolate(k[above].q, k[at].q)):
                continue
            near = _nearest(scene, scene.get(obj.id))
            return (
                f"the RG2's fingers, open {width * 1000:.0f} mm across {obj.id}, would hit "
                f"{near or 'something'} when {doing} {obj.id} at ({where.x:.2f}, {where.y:.2f}); "
                f"leave about 2 cm free on both sides of {obj.id} along its "
                f"{'width' if grasp.axis == 'y' else 'length'}"
            )
        return None


def _nearest(scene: Scene, obj) -> str | None:
    from twin.relations import gap

    others = [o for o in scene.objects if o.id not in (obj.id, obj.on) and o.on != obj.id]
    if not others:
        return obj.on
    return min(others, key=lambda o: gap(obj, o)).id
