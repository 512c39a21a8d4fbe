"""Write the language benchmark's task files from source.yaml, split into dev/ and test/.

The split is by intent and fixed before any tuning: within each scene, intents (and
refusals) alternate between dev and test in the order source.yaml lists them, so every
scene and every kind of sentence appears in both parts while no test phrasing shares an
intent with a dev one.

    .venv/bin/python benchmarks/language/make_tasks.py
"""

from __future__ import annotations

import shutil
from collections import defaultdict
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
PARTS = ("dev", "test")
FRESH = "fresh"


def _category(expect: list) -> str:
    if len(expect) > 1:
        return "sequential"
    entry = expect[0]
    relations = entry.get("all") or entry.get("any", [[]])[0]
    return "multiple" if len(relations) > 1 or relations[0][0] == "together" else "single"


def main() -> None:
    source = yaml.safe_load((HERE / "source.yaml").read_text())
    for part in PARTS:
        shutil.rmtree(HERE / part, ignore_errors=True)
        (HERE / part).mkdir()
    seen: dict[str, int] = defaultdict(int)
    counts = {p: 0 for p in PARTS}
    for intent in source["intents"]:
        part = intent.get("part") or PARTS[seen[intent["scene"]] % 2]
        seen[intent["scene"]] += 0 if "part" in intent else 1
        for k, text in enumerate(intent["say"], 1):
            task = {
                "id": f"{intent['id']}-{k}",
                "category": _category(intent["expect"]),
                "tags": [intent["id"]],
                "scene": f"../scenes/{intent['scene']}.yaml",
                "instruction": text,
                "expect": intent["expect"],
            }
            path = HERE / part / f"{task['id']}.yaml"
            path.write_text(yaml.safe_dump(task, sort_keys=False, default_flow_style=None))
            counts[part] += 1
    refused: dict[str, int] = defaultdict(int)
    for item in source["refusals"]:
        part = PARTS[refused[item["scene"]] % 2]
        refused[item["scene"]] += 1
        tid = f"refuse-{item['scene']}-{refused[item['scene']]}"
        task = {
            "id": tid,
            "category": "refusal",
            "tags": ["refusal"],
            "scene": f"../scenes/{item['scene']}.yaml",
            "instruction": item["say"],
            "why": item["why"],
            "expect": [],
            "expect_refusal": True,
        }
        (HERE / part / f"{tid}.yaml").write_text(
            yaml.safe_dump(task, sort_keys=False, default_flow_style=None)
        )
        counts[part] += 1
    counts[FRESH] = _fresh(source)
    print(", ".join(f"{p}: {n} tasks" for p, n in counts.items()))


def _fresh(source: dict) -> int:
    """The fresh part: a later, separate set (see source.yaml), all in fresh/."""
    shutil.rmtree(HERE / FRESH, ignore_errors=True)
    (HERE / FRESH).mkdir()
    n = 0
    for intent in source.get("fresh_intents", []):
        for k, text in enumerate(intent["say"], 1):
            task = {
                "id": f"{intent['id']}-{k}",
                "category": _category(intent["expect"]),
                "tags": [intent["id"]],
                "scene": f"../scenes/{intent['scene']}.yaml",
                "instruction": text,
                "expect": intent["expect"],
            }
            (HERE / FRESH / f"{task['id']}.yaml").write_text(
                yaml.safe_dump(task, sort_keys=False, default_flow_style=None)
            )
            n += 1
    for k, item in enumerate(source.get("fresh_refusals", []), 1):
        task = {
            "id": f"refuse-{item['scene']}-{k}",
            "category": "refusal",
            "tags": ["refusal"],
            "scene": f"../scenes/{item['scene']}.yaml",
            "instruction": item["say"],
            "why": item["why"],
            "expect": [],
            "expect_refusal": True,
        }
        (HERE / FRESH / f"{task['id']}.yaml").write_text(
            yaml.safe_dump(task, sort_keys=False, default_flow_style=None)
        )
        n += 1
    return n


if __name__ == "__main__":
    main()
