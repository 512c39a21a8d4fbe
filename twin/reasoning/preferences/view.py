"""Meshcat: the remembered places of a restore / put-away goal, as translucent ghosts."""

from __future__ import annotations

from typing import Any

from twin.scene import Pose2, Scene

# Meshcat path and colour of the remembered places (green, translucent).
REMEMBERED_PATH = "/twin/remembered"
REMEMBERED_RGBA = (0.2, 0.75, 0.3, 0.25)


def ghost_scene(scene: Scene, section: dict[str, Any]) -> Scene | None:
    """The table with each object of the goal at its remembered place (None: no goal)."""
    ghosts = section.get("ghosts") if section else None
    if not ghosts:
        return None
    moved = []
    for g in ghosts:
        if scene.has(g["id"]):
            x, y, yaw = g["pose"]
            moved.append(scene.get(g["id"]).moved(Pose2.from_list([x, y, yaw]), on=g.get("on")))
    return scene.replaced(*moved) if moved else None


def draw_remembered(meshcat, scene: Scene, section: dict[str, Any]) -> int:
    """Draw the goal's remembered places as ghosts; how many were drawn."""
    # start-up: Drake's geometry loads only when a Meshcat is drawn.
    from pydrake.geometry import Rgba

    # start-up: as above (the object shapes are Drake's).
    from twin.objects import object_pose, object_shape

    ghosts = ghost_scene(scene, section)
    meshcat.Delete(REMEMBERED_PATH)
    if ghosts is None:
        return 0
    ids = {g["id"] for g in section["ghosts"]}
    for obj in ghosts.objects:
        if obj.id not in ids:
            continue
        path = f"{REMEMBERED_PATH}/{obj.id}"
        meshcat.SetObject(path, object_shape(obj), Rgba(*REMEMBERED_RGBA))
        meshcat.SetTransform(path, object_pose(ghosts, obj))
    return len(ids)
