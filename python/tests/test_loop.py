"""kinegen.calibrate_loop and validate_loop (docs/trees.md): a tree's loop from target poses, from a file or arrays,
against the CLI on the same data. The target poses are simulated by `kinegen simulate --loop` (KINEGEN_CLI)."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import kinegen

SOURCE = pathlib.Path(os.environ.get("KINEGEN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("KINEGEN_CLI", "")
TREE = str(SOURCE / "tests/robots/trees/mobile_manipulator.urdf")
A, B = "camera_optical_frame", "right_board"
LOOP = ["--loop", f"{A}:{B}"]
NOISE = ["--target-normal", "0,0,-1", "--measure", "pose", "--noise", "0.0005", "--rotation-noise", "0.1"]


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    if not CLI:
        pytest.skip("KINEGEN_CLI is not set: the target poses are simulated by the CLI")
    d = tmp_path_factory.mktemp("loop")
    subprocess.run([CLI, "simulate", TREE, *LOOP, *NOISE, "--poses", "40", "--translation-error", "0.001", "--rotation-error",
                    "0.25", "--seed", "3", "--truth-out", str(d / "true.urdf"), "--out", str(d / "fit.csv")], check=True,
                   capture_output=True)
    subprocess.run([CLI, "simulate", TREE, *LOOP, *NOISE, "--poses", "100", "--seed", "4", "--truth-in", str(d / "true.urdf"),
                    "--out", str(d / "held.csv")], check=True, capture_output=True)
    return d


def arrays(path):
    header = path.read_text().splitlines()[0].split(",")
    rows = np.loadtxt(path, delimiter=",", skiprows=1)
    n = len(header) - 7
    return {"joint_names": header[:n], "q": rows[:, :n], "positions": rows[:, n:n + 3], "quaternions": rows[:, n + 3:]}


def test_calibrate_loop_is_the_cli_and_validates_on_held_out_poses(campaign, tmp_path):
    res = kinegen.calibrate_loop(TREE, A, B, campaign / "fit.csv", out=tmp_path / "cal.urdf", report=tmp_path / "report")
    assert res.converged
    assert res.loop["moves_both_ends"] == ["torso_lift_joint"]
    assert res.parameters[0]["in_tree"] == "the mount of camera_optical_frame on head_2_link"
    assert res.fit["calibrated"]["position_rms"] < res.fit["registration"]["position_rms"] < res.fit["nominal"]["position_rms"]
    assert res.errors.shape == (6 * (len(res.joint_names) + 1),)
    assert (tmp_path / "report" / "report.html").exists()
    cli = subprocess.run([CLI, "calibrate", TREE, *LOOP, "--target-poses", str(campaign / "fit.csv"), "--json"], check=True,
                         capture_output=True, text=True)
    for model, fit in json.loads(cli.stdout)["loop"]["fit"].items():
        assert fit == pytest.approx(res.fit[model], rel=1e-9)
    # res.json is the CLI's one calibration schema (docs/calibration-json.md).
    import jsonschema  # python3-jsonschema (tools/install-deps.sh)
    schema = json.loads((SOURCE / "docs/schema/calibration-result.schema.json").read_text())
    jsonschema.Draft7Validator(schema).validate(res.json)
    assert res.json["mode"] == "loop" and res.json["outputs"]["report"] == str(tmp_path / "report")
    v = kinegen.validate_loop(TREE, tmp_path / "cal.urdf", A, B, campaign / "held.csv")
    assert v["poses"] == 100
    assert v["calibrated"]["position_rms"] < 2 * 0.5e-3 * np.sqrt(3)
    assert 3 * v["calibrated"]["position_rms"] < v["registration"]["position_rms"]
    # The same rows as arrays give the same calibration, and the same validation.
    res2 = kinegen.calibrate_loop(TREE, A, B, **arrays(campaign / "fit.csv"))
    np.testing.assert_allclose(res2.errors, res.errors, atol=1e-9)
    v2 = kinegen.validate_loop(TREE, tmp_path / "cal.urdf", A, B, **arrays(campaign / "held.csv"))
    assert v2["calibrated"]["position_rms"] == pytest.approx(v["calibrated"]["position_rms"], rel=1e-9)


def bad(rows, **change):
    a = {k: np.array(v, copy=True) if k != "joint_names" else list(v) for k, v in rows.items()}
    for key, edit in change.items():
        edit(a[key])
    return a


@pytest.mark.parametrize("edit, fragment", [
    ({"quaternions": lambda x: x.__setitem__((2, 3), 1.3)}, "quaternions: row 2: the quaternion (qx,qy,qz,qw) has norm"),
    ({"positions": lambda x: x.__setitem__((1, 0), np.nan)}, "positions: row 1: x"),
    ({"joint_names": lambda x: x.__setitem__(0, "elbow_joint")}, "joint_names[0]: 'elbow_joint' is not a joint of mobile_manipulator"),
    ({"joint_names": lambda x: x.__setitem__(0, "right_arm_2_joint")}, "joint_names[3]: joint 'right_arm_2_joint' has a second column"),
])
def test_calibrate_loop_refuses_bad_rows_naming_the_argument(campaign, tmp_path, edit, fragment):
    with pytest.raises(ValueError) as caught:
        kinegen.calibrate_loop(TREE, A, B, **bad(arrays(campaign / "fit.csv"), **edit), out=tmp_path / "cal.urdf")
    assert fragment in str(caught.value)
    assert not (tmp_path / "cal.urdf").exists()


def test_calibrate_loop_refuses_bad_arguments(campaign, tmp_path):
    fit = campaign / "fit.csv"
    for call, fragment in [
        (lambda: kinegen.calibrate_loop(TREE, A, B, fit, out=tmp_path / "cal.yaml"), "out: a loop's calibration is the whole tree's URDF"),
        (lambda: kinegen.calibrate_loop(TREE, A, B, fit, prior="strong"), "prior: expected 'relevance' or 'none', got 'strong'"),
        (lambda: kinegen.calibrate_loop(TREE, A, "nowhere", fit), "link 'nowhere': no link of that name in the tree"),
        (lambda: kinegen.calibrate_loop(TREE, A, B, fit, joints={"torso_lift_joint": 0.1}),
         "joints['torso_lift_joint']: not a moving joint of the loop's way"),
        (lambda: kinegen.calibrate_loop(TREE, A, B), "target_poses: give a file, or all of q"),
        (lambda: kinegen.calibrate_loop(TREE, A, B, **dict(arrays(fit), positions=arrays(fit)["positions"][:, :2])),
         "positions: expected shape (40, 3), got 2 dimensions of shape (40, 2)"),
    ]:
        with pytest.raises(ValueError) as caught:
            call()
        assert fragment in str(caught.value)
    assert not (tmp_path / "cal.yaml").exists()


def test_calibrate_loop_parameters_and_fix_are_the_cli(campaign, tmp_path):
    fit = campaign / "fit.csv"
    res = kinegen.calibrate_loop(TREE, A, B, fit, parameters="registration", fix=["eps_x0"])
    assert res.parameter_level == "registration"
    names = [p["name"] for p in res.parameters]
    assert "eps_x0" not in names
    full = kinegen.calibrate_loop(TREE, A, B, fit)
    assert full.parameter_level == "geometric" and len(names) < len(full.parameters)
    assert "eps_x1" in res.held_at_start  # a joint frame the registration leaves at its start
    cli = subprocess.run([CLI, "calibrate", TREE, *LOOP, "--target-poses", str(fit), "--parameters", "registration", "--fix",
                          "eps_x0", "--json"], check=True, capture_output=True, text=True)
    j = json.loads(cli.stdout)
    assert [p["name"] for p in j["parameters"]] == names
    for model, values in j["loop"]["fit"].items():
        assert values == pytest.approx(res.fit[model], rel=1e-9)
    listed = kinegen.calibrate_loop(TREE, A, B, fit, parameters=names[:4])
    assert [p["name"] for p in listed.parameters] == names[:4] and listed.parameter_level == "list"
    with pytest.raises(ValueError, match="parameters: 'eps_q1' is not an error parameter"):
        kinegen.calibrate_loop(TREE, A, B, fit, parameters=["eps_q1"], out=tmp_path / "cal.urdf")
    with pytest.raises(ValueError, match="fix: 'nope' is not an error parameter"):
        kinegen.calibrate_loop(TREE, A, B, fit, fix=["nope"], out=tmp_path / "cal.urdf")
    assert not (tmp_path / "cal.urdf").exists()
