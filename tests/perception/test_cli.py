"""`twin perceive`: rendered scene, a saved capture fed back, bad input."""

import json
from pathlib import Path

import cv2
import numpy as np
import yaml

from twin.cli import main
from twin.scene import load_scene

SCENES = Path(__file__).resolve().parents[2] / "examples" / "scenes"


def test_perceive_scene_json_and_capture_round_trip(tmp_path, capsys):
    scene_file = SCENES / "eggplant_and_plate.yaml"
    scene = load_scene(scene_file)
    folder = tmp_path / "cap"
    assert (
        main(["perceive", "--scene", str(scene_file), "--json", "--save-images", str(folder)]) == 0
    )
    out = {"state": json.loads(capsys.readouterr().out)}
    # SPEC: `--json` prints the observed objects as a bare `state` list.
    assert isinstance(out["state"], list)
    assert [o["id"] for o in out["state"]] == scene.ids
    for o in out["state"]:
        truth = scene.get(o["id"])
        assert abs(o["pose"][0] - truth.pose.x) < 0.005 and abs(o["pose"][1] - truth.pose.y) < 0.005
        assert set(o) >= {"id", "label", "shape", "size", "pose", "on"}
    depth = cv2.imread(str(folder / "depth.png"), cv2.IMREAD_UNCHANGED)
    assert depth.dtype == np.uint16 and depth.shape == (480, 640)
    # Feed the capture back as a real one: same objects (new ids without a scene).
    args = [
        "perceive",
        "--image",
        str(folder / "rgb.png"),
        "--depth",
        str(folder / "depth.png"),
        "--intrinsics",
        str(folder / "intrinsics.yaml"),
        "--json",
        "--details",
    ]
    assert main(args + ["--scene", str(scene_file)]) == 0
    again = json.loads(capsys.readouterr().out)
    assert [o["id"] for o in again["state"]] == scene.ids
    for a, b in zip(again["state"], out["state"], strict=True):
        assert np.allclose(a["pose"][:2], b["pose"][:2], atol=0.003)
    assert main(args + ["--camera-pose", str(folder / "camera_pose.yaml")]) == 0
    anonymous = json.loads(capsys.readouterr().out)
    assert sorted(o["id"] for o in anonymous["state"]) == ["object_1", "object_2"]


def test_perceive_bad_input_is_one_line(tmp_path, capsys):
    scene_file = SCENES / "eggplant_and_plate.yaml"
    intr = tmp_path / "intr.yaml"
    intr.write_text(
        yaml.safe_dump({"width": 320, "height": 240, "fx": 300, "fy": 300, "ppx": 160, "ppy": 120})
    )
    cv2.imwrite(str(tmp_path / "rgb.png"), np.zeros((480, 640, 3), np.uint8))
    cv2.imwrite(str(tmp_path / "depth.png"), np.zeros((480, 640), np.uint16))
    code = main(
        [
            "perceive",
            "--image",
            str(tmp_path / "rgb.png"),
            "--depth",
            str(tmp_path / "depth.png"),
            "--intrinsics",
            str(intr),
        ]
    )
    err = capsys.readouterr().err
    assert (
        code == 2 and "640x480" in err and "320x240" in err and len(err.strip().splitlines()) == 1
    )
    code = main(
        [
            "perceive",
            "--scene",
            str(scene_file),
            "--segmenter",
            "sam",
            "--sam-checkpoint",
            str(tmp_path / "sam_vit_b_01ec64.pth"),
        ]
    )
    err = capsys.readouterr().err
    assert code == 2 and "segment-anything" in err and "Traceback" not in err
    code = main(["perceive", "--scene", str(scene_file), "--labeller", "clip"])
    assert code == 2 and "--clip-pretrained" in capsys.readouterr().err
    code = main(["perceive"])
    assert code == 2 and "--scene" in capsys.readouterr().err


def test_perceive_with_hand_eye_matches_the_look_pose(tmp_path, capsys):
    from twin.cell import load_cell_config
    from twin.perception.camera import camera_pose_to_dict, pose_to_matrix
    from twin.scene import Scene, Workspace
    from twin.station import build_station

    cell = load_cell_config()
    station = build_station(Scene("empty", Workspace(), ()), cell=cell)
    context = station.create_default_context()
    station.set_arm_q(context, np.asarray(cell.look_q))
    X_TF = pose_to_matrix(station.tool0_frame.CalcPoseInWorld(station.plant_context(context)))
    X_FC = np.linalg.inv(X_TF) @ pose_to_matrix(station.camera_pose(context))
    (tmp_path / "hand_eye.yaml").write_text(
        yaml.safe_dump({"X_FC": camera_pose_to_dict(X_FC)["X_TC"]})
    )
    scene_file = SCENES / "potatoes_and_plate.yaml"
    folder = tmp_path / "cap"
    assert (
        main(["perceive", "--scene", str(scene_file), "--json", "--save-images", str(folder)]) == 0
    )
    rendered = {"state": json.loads(capsys.readouterr().out)}
    q_deg = ",".join(f"{np.degrees(v):.6f}" for v in cell.look_q)
    assert (
        main(
            [
                "perceive",
                "--image",
                str(folder / "rgb.png"),
                "--depth",
                str(folder / "depth.png"),
                "--intrinsics",
                str(folder / "intrinsics.yaml"),
                "--scene",
                str(scene_file),
                "--hand-eye",
                str(tmp_path / "hand_eye.yaml"),
                f"--joints={q_deg}",
                "--json",
                "--details",
            ]
        )
        == 0
    )
    real = json.loads(capsys.readouterr().out)
    assert [o["id"] for o in real["state"]] == [o["id"] for o in rendered["state"]]
    keys = {"id", "reason", "expected", "on", "z", "under"}
    assert all(set(n) == keys for n in real["not_seen"]), real["not_seen"]
    assert {n["id"] for n in real["not_seen"] if n["reason"] == "not_found"} == set(real["missing"])
    for a, b in zip(real["state"], rendered["state"], strict=True):
        assert np.allclose(a["pose"][:2], b["pose"][:2], atol=0.003)


def test_update_twin_moves_the_stations_objects():
    from twin.perception.observe import observe_scene, update_twin
    from twin.scene import Pose2
    from twin.station import build_station

    scene = load_scene(SCENES / "eggplant_and_plate.yaml")
    e = scene.get("eggplant")
    world = scene.replaced(e.moved(Pose2(e.pose.x + 0.02, e.pose.y - 0.01, e.pose.yaw)))
    obs = observe_scene(world)
    # The twin still believes the file's scene; observing the world updates it.
    station = build_station(scene)
    context = station.create_default_context()
    update_twin(station, context, obs)
    p = station.object_pose(context, "eggplant").translation()
    assert abs(p[0] - (e.pose.x + 0.02)) < 0.005 and abs(p[1] - (e.pose.y - 0.01)) < 0.005
