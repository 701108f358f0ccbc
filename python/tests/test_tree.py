"""kinegen.calibrate_tree and validate_tree (docs/trees.md): several chains of a URDF tree calibrated together from
markers on several links (points=, format=) or from the tools of several branches at fixed points (contacts=), the CLI's
workflow and JSON. The files are simulated by `kinegen simulate --tree-marker | --tree-tool` (KINEGEN_CLI)."""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import kinegen

SOURCE = pathlib.Path(os.environ.get("KINEGEN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("KINEGEN_CLI", "")
TREE = str(SOURCE / "tests/robots/trees/dual_arm_torso.urdf")
MARKERS = ["--tree-marker", "left_tool,0.03,-0.02,0.04", "--tree-marker", "right_tool,-0.02,0.03,0.04", "--frame", "sensor",
           "--noise", "0.0003"]
CONTACTS = ["--tree-tool", "left_tool", "--tree-tool", "right_tool", "--point", "a,0.55,0,1.05", "--point", "b,0.6,0.15,1.2",
            "--point", "c,0.5,-0.15,0.95", "--noise", "0.0001"]


def simulate(*args):
    subprocess.run([CLI, "simulate", TREE, *args], check=True, capture_output=True)


@pytest.fixture(scope="module")
def campaign(tmp_path_factory):
    if not CLI:
        pytest.skip("KINEGEN_CLI is not set: the files are simulated by the CLI")
    d = tmp_path_factory.mktemp("tree")
    simulate(*MARKERS, "--poses", "40", "--seed", "3", "--out", str(d / "fit.csv"), "--format-out", str(d / "fit.yaml"),
             "--truth-out", str(d / "true.urdf"))
    simulate(*MARKERS[4:], "--truth-in", str(d / "true.urdf"), "--poses", "60", "--seed", "4", "--out", str(d / "held.csv"),
             "--format-out", str(d / "held.yaml"))
    simulate(*CONTACTS, "--poses", "10", "--seed", "5", "--out", str(d / "contacts.csv"))
    return d


def test_calibrate_tree_is_the_cli_and_validates_on_held_out_rows(campaign, tmp_path):
    res = kinegen.calibrate_tree(TREE, campaign / "fit.csv", format=campaign / "fit.yaml", frame="sensor",
                                 out=tmp_path / "cal.urdf", report=tmp_path / "report")
    assert res["mode"] == "sensor-frames" and len(res["points"]) == 2
    assert res["points"][0]["parent"] == "left_tool"
    assert all(s > 0 for s in res["mounts"][0]["stddev_translation"] + res["mounts"][0]["stddev_rotation_rad"])
    assert res["outputs"]["report"] == str(tmp_path / "report")
    report = json.loads((tmp_path / "report" / "report.json").read_text())
    assert len(report["per_row"]) == 2 and (tmp_path / "report" / "report.html").exists()
    cli = subprocess.run([CLI, "calibrate", TREE, "--tree-points", str(campaign / "fit.csv"), "--format",
                          str(campaign / "fit.yaml"), "--frame", "sensor", "--json"], check=True, capture_output=True, text=True)
    expected = json.loads(cli.stdout)
    assert res["residuals"]["rms_after"] == pytest.approx(expected["residuals"]["rms_after"], rel=1e-9)
    assert res["points"][1]["position"] == pytest.approx(expected["points"][1]["position"], rel=1e-9)
    import jsonschema  # python3-jsonschema (tools/install-deps.sh)
    schema = json.loads((SOURCE / "docs/schema/calibration-result.schema.json").read_text())
    jsonschema.Draft7Validator(schema).validate(res)
    v = kinegen.validate_tree(TREE, tmp_path / "cal.urdf", campaign / "held.csv", format=campaign / "held.yaml", frame="sensor")
    assert v["calibrated"]["rms"] < 2 * 0.3e-3 * np.sqrt(3) < v["nominal"]["rms"]


def test_calibrate_tree_from_contacts_and_its_refusals(campaign):
    res = kinegen.calibrate_tree(TREE, contacts=campaign / "contacts.csv")
    assert res["mode"] == "fixed-points" and [p["name"] for p in res["points"]] == ["a", "b", "c"]
    assert all(0 < s < 1e-3 for p in res["points"] for s in p["stddev"])
    with pytest.raises(ValueError, match="give points"):
        kinegen.calibrate_tree(TREE)
    with pytest.raises(ValueError, match="points: give its format"):
        kinegen.calibrate_tree(TREE, campaign / "fit.csv")
    with pytest.raises(ValueError, match="frame: expected 'world' or 'sensor'"):
        kinegen.calibrate_tree(TREE, campaign / "fit.csv", format=campaign / "fit.yaml", frame="tracker")
    with pytest.raises(ValueError, match="out: a tree's calibration is the whole tree's URDF"):
        kinegen.calibrate_tree(TREE, contacts=campaign / "contacts.csv", out=campaign / "cal.yaml")
