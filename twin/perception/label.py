"""Labellers: segments -> object ids and labels.

`TwinLabeller` needs no learned weights: it associates each segment with the twin's known
objects by footprint (Hungarian assignment with a distance gate), so identities survive
between observations. `ClipLabeller` names each masked crop with CLIP, as in the paper,
choosing among the objects the instruction involves plus "others".
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

from twin.geometry import point_in_polygon, rectangle
from twin.perception.measure import PerceptionError, Segment
from twin.scene import Scene

OTHERS = "others"
# Cost of an assignment the gate forbids.
_FORBIDDEN = 1e6


@dataclass(frozen=True)
class Assignment:
    """One segment named."""

    # Index of the segment in the segmentation.
    segment: int
    # Object id in the observed scene.
    id: str
    # Its label (the noun language uses; "others" for an unknown thing).
    label: str
    # Whether the id is an object the twin already knew.
    known: bool
    # Match quality: centre distance in metres (twin) or cosine similarity (CLIP).
    score: float


@dataclass(frozen=True)
class Labelling:
    """What a labeller made of the segments."""

    assignments: tuple[Assignment, ...]
    # Known objects no segment was matched to.
    missing: tuple[str, ...] = ()
    # Segments that cover several known objects (touching objects seen as one region).
    merged: tuple[tuple[int, tuple[str, ...]], ...] = ()
    warnings: tuple[str, ...] = ()


class Labeller(Protocol):
    name: str

    def label(
        self,
        segments: Sequence[Segment],
        *,
        rgb: np.ndarray | None,
        prior: Scene | None,
        candidates: Sequence[str] | None = None,
    ) -> Labelling: ...


def new_ids(taken: set[str], count: int, *, stem: str = "object") -> list[str]:
    """count fresh ids stem_1, stem_2, ... not in taken."""
    out, k = [], 1
    while len(out) < count:
        oid = f"{stem}_{k}"
        if oid not in taken:
            out.append(oid)
            taken.add(oid)
        k += 1
    return out


def _centre_costs(
    segments: Sequence[Segment], indices: Sequence[int], objects: Sequence[Any], gate_m: float
) -> np.ndarray:
    cost = np.full((len(indices), len(objects)), _FORBIDDEN)
    for r, i in enumerate(indices):
        fp = segments[i].footprint
        if fp is None:
            continue
        for c, o in enumerate(objects):
            d = math.hypot(fp.x - o.pose.x, fp.y - o.pose.y)
            if d <= max(gate_m, 0.5 * min(o.size[0], o.size[1])):
                size = abs(fp.length - max(o.size[:2])) + abs(fp.width - min(o.size[:2]))
                cost[r, c] = d + 0.5 * size
    return cost


def _assign(cost: np.ndarray) -> list[tuple[int, int]]:
    if cost.size == 0:
        return []
    # Imported here: scipy.optimize costs about 0.7 s of every command's start-up.
    from scipy.optimize import linear_sum_assignment

    rows, cols = linear_sum_assignment(cost)
    return [(int(r), int(c)) for r, c in zip(rows, cols, strict=True) if cost[r, c] < _FORBIDDEN]


class TwinLabeller:
    """Names segments after the twin's objects by where they are and how big."""

    name = "twin"

    def __init__(self, *, gate_m: float = 0.10) -> None:
        """Args: gate_m: a segment further than this from an object is not that object
        (objects larger than twice the gate allow up to half their width)."""
        self.gate_m = gate_m

    def label(
        self,
        segments: Sequence[Segment],
        *,
        rgb: np.ndarray | None = None,
        prior: Scene | None = None,
        candidates: Sequence[str] | None = None,
    ) -> Labelling:
        """Assign known ids by Hungarian matching; the rest get new ids labelled others."""
        known = list(prior.objects) if prior is not None else []
        indices = list(range(len(segments)))
        pairs = _assign(_centre_costs(segments, indices, known, self.gate_m))
        assigned: dict[int, Assignment] = {}
        for r, c in pairs:
            fp = segments[r].footprint
            d = math.hypot(fp.x - known[c].pose.x, fp.y - known[c].pose.y)
            assigned[r] = Assignment(r, known[c].id, known[c].label, True, d)
        taken = {o.id for o in known}
        fresh = new_ids(taken, len(segments) - len(assigned))
        for i in indices:
            if i not in assigned:
                assigned[i] = Assignment(i, fresh.pop(0), OTHERS, False, math.nan)
        matched_ids = {a.id for a in assigned.values() if a.known}
        missing = [o for o in known if o.id not in matched_ids]
        merged, warnings = _find_merged(segments, assigned, missing, prior)
        merged_ids = {oid for _, ids in merged for oid in ids}
        for o in missing:
            if o.id not in merged_ids:
                warnings.append(
                    f"{o.id} not seen (occluded, removed or moved beyond {self.gate_m:.2f} m)"
                )
        return Labelling(
            assignments=tuple(assigned[i] for i in indices),
            missing=tuple(o.id for o in missing if o.id not in merged_ids),
            merged=tuple(merged),
            warnings=tuple(warnings),
        )


def _larger_than(fp: Any, obj: Any, *, margin: float = 0.015) -> bool:
    # Whether a measured footprint is clearly larger than the object it matched.
    return fp.length > max(obj.size[:2]) + margin or fp.width > min(obj.size[:2]) + margin


def _find_merged(
    segments: Sequence[Segment],
    assigned: dict[int, Assignment],
    missing: Sequence[Any],
    prior: Scene | None,
) -> tuple[list[tuple[int, tuple[str, ...]]], list[str]]:
    # A known object no segment matched, whose centre lies in a segment that matched a
    # neighbour (not the support it rests on), was merged with that neighbour.
    merged: dict[int, list[str]] = {}
    for o in missing:
        for i, a in assigned.items():
            fp = segments[i].footprint
            if fp is None or (a.known and o.on == a.id):
                continue
            if a.known and prior is not None and prior.get(a.id).on == o.id:
                continue
            if a.known and prior is not None and not _larger_than(fp, prior.get(a.id)):
                continue  # it is just that object: o went elsewhere
            poly = rectangle(fp.x, fp.y, fp.length + 0.01, fp.width + 0.01, fp.yaw)
            if point_in_polygon(np.array([o.pose.x, o.pose.y]), poly):
                merged.setdefault(i, [a.id] if a.known else []).append(o.id)
                break
    warnings = [
        f"touching objects merged: {' and '.join(ids)} seen as one region; split by the twin's footprints"
        for ids in merged.values()
    ]
    return [(i, tuple(ids)) for i, ids in merged.items()], warnings


# --- CLIP ------------------------------------------------------------------------------------


def crop_masked(rgb: np.ndarray, mask: np.ndarray, *, pad: int = 8, fill: int = 255) -> np.ndarray:
    """The mask's bounding rectangle (padded) with everything outside the mask blanked."""
    ys, xs = np.nonzero(mask)
    if len(xs) == 0:
        raise ValueError("empty mask")
    h, w = mask.shape
    y0, y1 = max(0, ys.min() - pad), min(h, ys.max() + pad + 1)
    x0, x1 = max(0, xs.min() - pad), min(w, xs.max() + pad + 1)
    crop = np.array(rgb[y0:y1, x0:x1], np.uint8, copy=True)
    crop[~mask[y0:y1, x0:x1]] = fill
    return crop


def best_matches(
    image_embeddings: np.ndarray, text_embeddings: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Per image, the index of the most cosine-similar text and that similarity."""
    a = np.asarray(image_embeddings, float)
    b = np.asarray(text_embeddings, float)
    a = a / np.linalg.norm(a, axis=1, keepdims=True).clip(1e-12)
    b = b / np.linalg.norm(b, axis=1, keepdims=True).clip(1e-12)
    sims = a @ b.T
    best = sims.argmax(axis=1)
    return best, sims[np.arange(len(best)), best]


class ClipLabeller:
    """Names each masked crop with CLIP among candidate nouns plus "others"."""

    name = "clip"

    def __init__(
        self,
        model_name: str = "ViT-B-32",
        pretrained: str | os.PathLike | None = None,
        *,
        device: str = "cpu",
        template: str = "a photo of a {}",
    ) -> None:
        """Load an open_clip model.

        Args:
            model_name: open_clip architecture name, e.g. "ViT-B-32".
            pretrained: A weights file or an open_clip tag (e.g. "openai", needs the
                weights cached); None builds a randomly initialised model (tests only).
            device: torch device.
            template: Prompt for each candidate noun.

        Raises:
            PerceptionError: the weights file is missing or cannot be loaded.
        """
        import open_clip

        if model_name not in open_clip.list_models():
            raise PerceptionError(
                f"unknown CLIP model '{model_name}'; e.g. ViT-B-32 (open_clip.list_models())"
            )
        if pretrained is not None:
            text = str(pretrained)
            looks_like_file = os.sep in text or Path(text).suffix in (
                ".pt",
                ".bin",
                ".safetensors",
                ".pth",
            )
            if looks_like_file and not Path(text).is_file():
                raise PerceptionError(
                    f"CLIP weights '{text}' do not exist; download the {model_name} weights "
                    "(e.g. open_clip's laion2b_s34b_b79k or openai checkpoint) and pass "
                    "--clip-pretrained PATH (or use --labeller twin, which needs no weights)"
                )
        try:
            model, _, preprocess = open_clip.create_model_and_transforms(
                model_name,
                pretrained=None if pretrained is None else str(pretrained),
                device=device,
            )
        except Exception as e:  # noqa: BLE001 - offline tag, corrupt file, wrong architecture
            raise PerceptionError(
                f"cannot load CLIP {model_name} weights '{pretrained}' ({type(e).__name__}: "
                f"{str(e)[:200]}); pass a local weights file with --clip-pretrained PATH"
            ) from None
        model.eval()
        self.model = model
        self.preprocess = preprocess
        self.tokenizer = open_clip.get_tokenizer(model_name)
        self.device = device
        self.template = template
        self.random_weights = pretrained is None

    def encode_text(self, names: Sequence[str]) -> np.ndarray:
        """Unit text embeddings of the prompts for these nouns."""
        import torch

        tokens = self.tokenizer([self.template.format(n.replace("_", " ")) for n in names])
        with torch.no_grad():
            emb = self.model.encode_text(tokens.to(self.device)).float()
        return torch.nn.functional.normalize(emb, dim=-1).cpu().numpy()

    def encode_images(self, crops: Sequence[np.ndarray]) -> np.ndarray:
        """Unit image embeddings of RGB uint8 crops."""
        import torch
        from PIL import Image

        batch = torch.stack([self.preprocess(Image.fromarray(c)) for c in crops]).to(self.device)
        with torch.no_grad():
            emb = self.model.encode_image(batch).float()
        return torch.nn.functional.normalize(emb, dim=-1).cpu().numpy()

    def label(
        self,
        segments: Sequence[Segment],
        *,
        rgb: np.ndarray | None,
        prior: Scene | None = None,
        candidates: Sequence[str] | None = None,
    ) -> Labelling:
        """Name each segment; ids follow the twin's objects of that label where there are any."""
        if rgb is None:
            raise PerceptionError("the CLIP labeller needs the colour image")
        names = list(
            dict.fromkeys(candidates or ([o.label for o in prior.objects] if prior else []))
        )
        if not names:
            raise PerceptionError(
                "the CLIP labeller needs candidate names: pass --objects a,b,c (or a --scene)"
            )
        names = [n for n in names if n != OTHERS] + [OTHERS]
        if not segments:
            return Labelling((), missing=tuple(o.id for o in prior.objects) if prior else ())
        best, sims = best_matches(
            self.encode_images([crop_masked(rgb, s.mask) for s in segments]),
            self.encode_text(names),
        )
        return ids_for_labels(segments, [names[b] for b in best], list(sims), prior=prior)


def _slug(label: str) -> str:
    # Object ids are [a-z0-9_]+ (SPEC); a label may be "red cup".
    return re.sub(r"[^a-z0-9_]+", "_", label.lower()).strip("_") or "object"


def ids_for_labels(
    segments: Sequence[Segment],
    labels: Sequence[str],
    scores: Sequence[float],
    *,
    prior: Scene | None,
) -> Labelling:
    """Ids for labelled segments: the twin's objects of the same label by nearest footprint,
    else the label itself (label_2, ... when taken), "others" -> object_N."""
    known = list(prior.objects) if prior is not None else []
    taken = {o.id for o in known}
    out: dict[int, Assignment] = {}
    for lab in dict.fromkeys(labels):
        idx = [i for i, lab_i in enumerate(labels) if lab_i == lab]
        same = [o for o in known if o.label == lab] if lab != OTHERS else []
        for r, c in _assign(_centre_costs(segments, idx, same, gate_m=10.0)):
            out[idx[r]] = Assignment(idx[r], same[c].id, lab, True, float(scores[idx[r]]))
        for i in idx:
            if i in out:
                continue
            if lab == OTHERS:
                oid = new_ids(taken, 1)[0]
            elif _slug(lab) not in taken:
                oid = _slug(lab)
                taken.add(oid)
            else:
                oid = new_ids(taken, 1, stem=_slug(lab))[0]
            out[i] = Assignment(i, oid, lab, False, float(scores[i]))
    seen = {a.id for a in out.values()}
    missing = tuple(o.id for o in known if o.id not in seen)
    warnings = tuple(f"{m} not seen" for m in missing)
    return Labelling(
        tuple(out[i] for i in range(len(segments))), missing=missing, warnings=warnings
    )
