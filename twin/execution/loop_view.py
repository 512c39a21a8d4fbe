"""The closed loop in Meshcat: the objects as seen, and as ghosts where the plan put them."""

from __future__ import annotations

from twin.objects import object_pose, object_shape
from twin.scene import Scene

# Meshcat paths of the two layers.
OBSERVED_PATH = "/twin/observed"
PLANNED_PATH = "/twin/planned"
# Opacity of the observed objects and of the plan's ghosts.
OBSERVED_ALPHA = 0.8
GHOST_ALPHA = 0.25


def draw_observed_and_planned(meshcat, *, observed: Scene, planned: Scene) -> None:
    """Draw what was seen (near-opaque) and where the plan expected it (translucent ghosts).

    A ghost is red where its object is off the plan (or vanished), grey otherwise.
    """
    from pydrake.geometry import Rgba

    # Imported here for start-up time: it loads pydrake.
    from twin.execution.closed_loop import LoopConfig, compare

    off = {d.object_id for d in compare(planned, observed, LoopConfig())}
    meshcat.Delete(OBSERVED_PATH)
    meshcat.Delete(PLANNED_PATH)
    for obj in observed.objects:
        path = f"{OBSERVED_PATH}/{obj.id}"
        r, g, b = obj.color if obj.color is not None else (0.6, 0.6, 0.6)
        meshcat.SetObject(path, object_shape(obj), Rgba(r, g, b, OBSERVED_ALPHA))
        meshcat.SetTransform(path, object_pose(observed, obj))
    for obj in planned.objects:
        path = f"{PLANNED_PATH}/{obj.id}"
        colour = (
            Rgba(0.9, 0.1, 0.1, GHOST_ALPHA) if obj.id in off else Rgba(0.7, 0.7, 0.7, GHOST_ALPHA)
        )
        meshcat.SetObject(path, object_shape(obj), colour)
        meshcat.SetTransform(path, object_pose(planned, obj))


def meshcat_drawer(meshcat):
    """A closed-loop ``on_look`` callback drawing each look in meshcat."""

    def on_look(look) -> None:
        draw_observed_and_planned(meshcat, observed=look.observed, planned=look.expected)

    return on_look
