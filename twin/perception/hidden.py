"""Objects hidden under what rests on them: a tower seen from above shows only its top.

From the top-down wrist camera a block fully under another block of about its footprint
leaves no pixel of its own. When the twin (the prior) has it resting under a seen object
(an `on` chain), the seen object's footprint covers it and the seen top stands as high as
the chain puts it, the object is occluded, not gone: it keeps the twin's pose, size and z.
Without a prior nothing below can be inferred; a seen object standing far taller than its
footprint on nothing visible is then only reported.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from itertools import permutations
from typing import Any

import numpy as np

from twin.geometry import point_in_polygon, rectangle
from twin.perception.measure import Segment
from twin.scene import ObjectState, Scene

# The hidden object's footprint may stick out this far past the one covering it (a thin
# rim the camera cannot resolve), metres per side.
COVER_MARGIN_M = 0.01
# The seen top agrees with the chain within this, metres.
CHAIN_TOLERANCE_M = 0.012
# The most a tower part's seen top may be off its chain's top for the part to be named
# after it by height (see _named_by_height), metres.
NAMING_TOLERANCE_M = 0.02
# A flat-topped object seen this many times taller than its longer side, standing on
# nothing visible, may be a stack whose lower objects are hidden.
TALL_RATIO = 1.5


def _grown(x: float, y: float, length: float, width: float, yaw: float) -> np.ndarray:
    # A footprint rectangle grown by the cover margin on every side.
    return rectangle(x, y, length + 2 * COVER_MARGIN_M, width + 2 * COVER_MARGIN_M, yaw)


def _holds(outline: np.ndarray, below: ObjectState) -> bool:
    return all(point_in_polygon(np.asarray(c), outline) for c in below.footprint())


def _covers(fp: Any, below: ObjectState) -> bool:
    # Whether the measured footprint fp (grown by the margin) holds below's corners.
    return _holds(_grown(fp.x, fp.y, fp.length, fp.width, fp.yaw), below)


def _covers_as_known(fp: Any, seen: ObjectState, below: ObjectState) -> bool:
    # A tower's lower part is often seen only in part (a side at the camera's slant, a
    # rim): then its footprint as the twin has it covers what is under it, as long as what
    # is seen lies over that footprint.
    known = _grown(seen.pose.x, seen.pose.y, seen.length, seen.width, seen.pose.yaw)
    return point_in_polygon(np.array([fp.x, fp.y]), known) and _holds(known, below)


@dataclass(frozen=True)
class Hidden:
    """The labelling with the objects hidden under a tower's seen top accounted for."""

    # The assignments, a tower's seen top named after the top object of its chain.
    assignments: tuple[Any, ...]
    # Hidden object id -> id of the seen object it is under.
    under: dict[str, str]
    # The twin's objects neither seen nor hidden.
    missing: tuple[str, ...]


def _chain_top(prior: Scene, obj: ObjectState) -> float:
    return prior.base_height(obj) + obj.height


def _below(prior: Scene, obj: ObjectState) -> list[str]:
    # The ids under obj along its `on` chain, nearest first.
    out, cur = [], obj
    while cur.on is not None and cur.on not in out and cur.on != obj.id and prior.has(cur.on):
        out.append(cur.on)
        cur = prior.get(cur.on)
    return out


def _topmost(fp: Any, named: ObjectState, prior: Scene, lost: set[str]) -> ObjectState:
    # The object a seen top is: the one it was named after, or, when that one's chain
    # ends lower than the seen top, a lost object resting on it (equal blocks stacked
    # look alike: the labeller cannot tell which of the two the top is).
    if abs(fp.top - _chain_top(prior, named)) <= CHAIN_TOLERANCE_M:
        return named
    for oid in sorted(lost):
        up = prior.get(oid)
        if (
            named.id in _below(prior, up)
            and abs(fp.top - _chain_top(prior, up)) <= CHAIN_TOLERANCE_M
            and _covers(fp, up)
        ):
            return up
    return named


def _root(prior: Scene, obj: ObjectState) -> str:
    chain = _below(prior, obj)
    return chain[-1] if chain else obj.id


def _named_by_height(
    segments: Sequence[Segment], assignments: Sequence[Any], prior: Scene
) -> list[Any]:
    # A tower's seen parts named by height: stacked blocks of about one size look alike to
    # the labeller, which may name the top after a block under it and a lower block's
    # visible side after the top. Where the twin has a chain and some part's seen top is
    # not where the chain puts the object it was named after, the chain's objects are
    # matched to its parts by top height (each within the tolerance below, the fewest
    # names changed), as long as every one of them fits.
    out = list(assignments)
    towers: dict[str, list[int]] = {}
    for k, a in enumerate(out):
        if a.known and prior.has(a.id) and segments[a.segment].footprint is not None:
            towers.setdefault(_root(prior, prior.get(a.id)), []).append(k)
    for members in towers.values():
        if len(members) < 2 or len(members) > 6:
            continue
        ids = [out[k].id for k in members]
        tops = [segments[out[k].segment].footprint.top for k in members]
        chain = [_chain_top(prior, prior.get(oid)) for oid in ids]
        if all(abs(t - c) <= CHAIN_TOLERANCE_M for t, c in zip(tops, chain, strict=True)):
            continue
        # A lower block's visible side also catches the foot of the wall above it, so its
        # seen top may stand higher than the block's; any error under half the smallest
        # step between the chain's tops still names each part unambiguously.
        steps = sorted(chain)
        gap = min((b - a for a, b in zip(steps, steps[1:], strict=False)), default=0.0)
        tolerance = max(CHAIN_TOLERANCE_M, min(NAMING_TOLERANCE_M, gap / 2))
        best = None
        for perm in permutations(range(len(ids))):
            err = max(abs(tops[i] - chain[perm[i]]) for i in range(len(ids)))
            changed = sum(perm[i] != i for i in range(len(ids)))
            if err < tolerance and (best is None or (changed, err) < best[:2]):
                best = (changed, err, perm)
        if best is None:
            continue
        for i, k in enumerate(members):
            obj = prior.get(ids[best[2][i]])
            out[k] = replace(out[k], id=obj.id, label=obj.label)
    return out


def hidden_under(
    segments: Sequence[Segment],
    assignments: Sequence[Any],
    prior: Scene | None,
    missing: Sequence[str],
) -> Hidden:
    """Known objects not seen because a seen object resting on them (in the twin) hides them.

    Args:
        segments: The segments the assignments index.
        assignments: The labeller's assignments (known ones name the twin's objects).
        prior: The twin's scene before the observation (None: nothing can be inferred).
        missing: Ids of the twin's objects that no segment was matched to.
    """
    if prior is None:
        return Hidden(tuple(assignments), {}, tuple(missing))
    assignments = _named_by_height(segments, assignments, prior)
    if not missing:
        return Hidden(tuple(assignments), {}, tuple(missing))
    lost = set(missing)
    named = []
    for a in assignments:
        fp = segments[a.segment].footprint
        if a.known and fp is not None and prior.has(a.id) and lost <= set(prior.ids):
            top = _topmost(fp, prior.get(a.id), prior, lost)
            if top.id != a.id:
                lost = (lost - {top.id}) | {a.id}
                a = replace(a, id=top.id, label=top.label)
        named.append(a)
    under: dict[str, str] = {}
    for a in named:
        fp = segments[a.segment].footprint
        if not a.known or fp is None or not prior.has(a.id):
            continue
        seen = prior.get(a.id)
        if abs(fp.top - _chain_top(prior, seen)) > CHAIN_TOLERANCE_M:
            continue  # the seen top is not where the chain puts it: what was under is gone
        for oid in _below(prior, seen):
            below = prior.get(oid)
            if oid not in lost or oid in under:
                break
            if not (_covers(fp, below) or _covers_as_known(fp, seen, below)):
                break
            under[oid] = a.id
    gone = [m for m in missing if m in lost and m not in under]
    gone += [m for m in sorted(lost) if m not in missing and m not in under]
    return Hidden(tuple(named), under, tuple(gone))


def hidden_warning(oid: str, top_id: str) -> str:
    """The warning for an object kept because it is hidden under top_id."""
    return f"{oid} occluded under {top_id}: not visible from above, kept at the twin's pose"


def tall_warning(
    oid: str, *, height: float, length: float, width: float, flat_top: bool, known: Any
) -> str | None:
    """A warning when an object on nothing visible stands taller than it should.

    Args:
        oid: The object's id.
        height: Its measured height (top above the table), metres.
        length, width: Its measured footprint, metres.
        flat_top: Whether its top is flat (something could rest under it as a stack).
        known: The twin's object (None: not known, so the prior cannot tell).
    """
    if known is not None:
        if height <= known.height + CHAIN_TOLERANCE_M:
            return None
        return (
            f"{oid} stands {height * 1000:.0f} mm high on nothing visible but the twin knows it "
            f"{known.height * 1000:.0f} mm tall: what it rests on is hidden and not in the twin"
        )
    if not flat_top or height <= TALL_RATIO * max(length, width):
        return None
    return (
        f"{oid} stands {height * 1000:.0f} mm high on a {max(length, width) * 1000:.0f} mm "
        "footprint with nothing visible under it: it may be a stack whose lower objects are "
        "hidden; without a prior scene they cannot be inferred"
    )


def chain_rest(
    fp: Any, known: ObjectState | None, prior: Scene | None, seen: dict[str, Any], rest_on: Any
) -> tuple[str, float] | None:
    """What a seen object rests on by the twin's chain, when its top is where the chain ends.

    A tower of slightly smaller blocks shows only thin rims of the lower ones, which the
    segmenter may give to the wrong block; when the seen top is the chain's top, the seen
    object's centre lies on its support and what it was seen on is down that chain, the
    twin's `on` and `z` hold.

    Args:
        fp: The seen footprint. known: The twin's object (None: not known).
        prior: The twin's scene. seen: Seen object id -> its footprint.
        rest_on: The id it was seen resting on (None: nothing seen under it).
    """
    if known is None or prior is None or known.on is None or not prior.has(known.on):
        return None
    below = _below(prior, known)
    if rest_on is not None and rest_on not in below:
        return None
    # A part with another resting on it shows its side with the foot of that one's wall,
    # which reads higher than its own top, never lower.
    above = NAMING_TOLERANCE_M if prior.resting_on(known.id) else CHAIN_TOLERANCE_M
    if not -CHAIN_TOLERANCE_M <= fp.top - _chain_top(prior, known) <= above:
        return None
    # Over its support as seen, or as the twin has it: a support seen only in part (its
    # side past the top block, at the image's slant) measures a sliver beside the centre.
    centre = np.array([fp.x, fp.y])
    support = seen.get(known.on)
    polys = [prior.get(known.on).footprint()]
    if support is not None:
        polys.append(rectangle(support.x, support.y, support.length, support.width, support.yaw))
    if not any(point_in_polygon(centre, poly) for poly in polys):
        return None
    return known.on, prior.base_height(known)


def capped_supports(objects: Sequence[ObjectState]) -> list[ObjectState]:
    """Supports no taller than where what rests on them stands.

    The rim of a block under a slightly smaller one comes with the upper block's lower
    wall, so the lower block measures too tall; what rests on it shows where its top is.
    """
    bases: dict[str, float] = {}
    for o in objects:
        if o.on is not None:
            bases[o.on] = min(bases.get(o.on, o.z), o.z)
    out = []
    for o in objects:
        top = bases.get(o.id)
        if top is not None and not o.support and o.top > top + 0.003 and top - o.z > 0.005:
            o = replace(o, size=(o.size[0], o.size[1], top - o.z))
        out.append(o)
    return out
