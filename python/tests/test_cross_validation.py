"""kinegen.cross_validate_sessions and cross_validate_placements (docs/calibration.md: Cross-validation by session)
against `kinegen calibrate --cross-validate sessions --json` on the same data: the same options, the same
"cross_validation" section as a dict; and the refusals, in the CLI's words."""
import json
import os
import subprocess

import numpy as np
import pytest

import kinegen

CLI = os.environ.get("KINEGEN_CLI", "")


def cli_section(*args):
    if not CLI:
        pytest.skip("KINEGEN_CLI is not set")
    r = subprocess.run([CLI, "calibrate", *args, "--cross-validate", "sessions", "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    out = json.loads(r.stdout)
    return out["cross_validation"], out["warnings"]


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    """Three sessions of one simulated UR5 (the same true arm), written as measurement CSVs."""
    d = tmp_path_factory.mktemp("sessions")
    arm = kinegen.Robot("ur5")
    truth = np.random.default_rng(1).normal(0, 1e-3, 6 * (arm.dof + 1))
    out = []
    for s in range(3):
        Q = np.random.default_rng(10 + s).uniform(arm.lower_limits, arm.upper_limits, (40, arm.dof))
        P = kinegen.simulate(arm, Q, truth, noise=1e-5, seed=20 + s)
        path = d / f"s{s}.csv"
        header = ",".join([f"q{i + 1}" for i in range(arm.dof)] + ["x", "y", "z"])
        np.savetxt(path, np.hstack([Q, P]), delimiter=",", header=header, comments="", fmt="%.17g")
        out.append((Q, P, str(path)))
    return arm, out


@pytest.mark.parametrize("frame", ["world", "sensor"])
def test_sessions_are_the_cli(sessions, frame):
    arm, data = sessions
    files = [p for _, _, p in data]
    cv = kinegen.cross_validate_sessions(arm, [(Q, P) for Q, P, _ in data], names=files, frame=frame,
                                         parameters="joint-offsets")
    args = ["ur5", "--parameters", "joint-offsets"] + (["--frame", "sensor"] if frame == "sensor" else [])
    for f in files:
        args += ["--measurements", f]
    section, warnings = cli_section(*args)
    warned = cv.pop("warnings")
    assert cv.keys() == section.keys()
    assert cv["recommended"] == section["recommended"] and cv["rule"] == section["rule"]
    assert [s["name"] for s in cv["sessions"]] == files
    assert [lv["level"] for lv in cv["levels"]] == ["registration", "joint-offsets", "geometric"]
    for ours, theirs in zip(cv["levels"], section["levels"]):
        assert ours["holds"] == theirs["holds"]
        for a, b in zip(ours["held_out"], theirs["held_out"]):
            assert a["rms"] == pytest.approx(b["rms"], rel=1e-6)
    assert set(warned) <= set(warnings)
    assert cv["levels"][2]["mean_rms"] < 0.1 * cv["levels"][0]["mean_rms"]  # the full model holds out of session


def test_as_given_row_for_fixed_parameters(sessions):
    arm, data = sessions
    cv = kinegen.cross_validate_sessions(arm, [(Q, P) for Q, P, _ in data], fix=["eps_x1"])
    assert [lv["level"] for lv in cv["levels"]][-1] == "as-given"
    assert "eps_x1 fixed" in cv["levels"][-1]["description"]
    assert [s["name"] for s in cv["sessions"]] == ["series[0]", "series[1]", "series[2]"]


def test_placements_are_the_cli(tmp_path):
    arm = kinegen.Robot("ta40")
    Q, names = kinegen.plan_point_poses(arm, {"a": (1200, 300, 200), "b": (1200, 350, 200), "c": (900, -300, 400),
                                              "d": (900, -250, 400)}, count=12)
    path = tmp_path / "contacts.csv"
    with open(path, "w") as f:
        f.write(",".join(f"q{i + 1}" for i in range(arm.dof)) + ",point\n")
        for q, n in zip(Q, names):
            f.write(",".join(f"{v:.17g}" for v in q) + f",{n}\n")
    cv = kinegen.cross_validate_placements(arm, Q, names, [("a", "b", 50.0), ("c", "d", 50.0)])
    section, _ = cli_section("ta40", "--points", str(path), "--distance", "a,b,50", "--distance", "c,d,50")
    cv.pop("warnings")
    assert [s["name"] for s in cv["sessions"]] == ["a+b", "c+d"] == [s["name"] for s in section["sessions"]]
    assert cv["what"] == section["what"] == "spread about each point's mean"
    for ours, theirs in zip(cv["levels"], section["levels"]):
        assert ours["level"] == theirs["level"]
        for a, b in zip(ours["held_out"], theirs["held_out"]):
            assert a["solved"] == b["solved"]
            if a["solved"]:
                assert a["rms"] == pytest.approx(b["rms"], rel=1e-6, abs=1e-9)


def test_refusals(sessions):
    arm, data = sessions
    series = [(Q, P) for Q, P, _ in data]
    with pytest.raises(ValueError, match="needs 2 sessions or more"):
        kinegen.cross_validate_sessions(arm, series[:1])
    with pytest.raises(ValueError, match="frame: expected 'world' or 'sensor'"):
        kinegen.cross_validate_sessions(arm, series, frame="tracker")
    with pytest.raises(ValueError, match="fix: 'eps_q1' is not an error parameter"):
        kinegen.cross_validate_sessions(arm, series, fix=["eps_q1"])
    with pytest.raises(ValueError, match="names: expected one name per series"):
        kinegen.cross_validate_sessions(arm, series, names=["a"])
    with pytest.raises(ValueError, match="a measurement given twice would count twice"):
        kinegen.cross_validate_sessions(arm, [series[0], series[0]])
    with pytest.raises(ValueError, match="no point 'z'"):
        kinegen.cross_validate_placements(arm, np.zeros((4, arm.dof)), ["a", "a", "b", "b"], [("a", "z", 1.0)])


def test_several_points_per_pose_are_the_cli(tmp_path):
    """Three markers on a UR5's tool in three sessions (the same arm, nominal here, with 0.1 mm of noise),
    read through a format with positions: each session held out, each point scored, as the CLI does."""
    ur5 = kinegen.Robot("ur5")
    rng = np.random.default_rng(7)
    markers = np.array([[0.05, 0, 0.02], [0, 0.06, 0.03], [-0.04, -0.03, 0.06]])
    (tmp_path / "format.yaml").write_text("positions: [[x0, y0, z0], [x1, y1, z1], [x2, y2, z2]]\nposition_unit: mm\n")
    files, reads = [], []
    for s in range(3):
        lines = ["q1,q2,q3,q4,q5,q6," + ",".join(f"{c}{p}" for p in range(3) for c in "xyz")]
        for k in range(30):
            q = rng.uniform(-2.5, 2.5, 6)
            T = ur5.fk(q)
            cells = []
            for d in markers:
                cells += [repr(v) for v in (T[:3, :3] @ d + T[:3, 3] + rng.normal(0, 1e-4, 3)) * 1000]
            lines.append(",".join([repr(v) for v in q] + cells))
        path = tmp_path / f"s{s}.csv"
        path.write_text("\n".join(lines) + "\n")
        files.append(str(path))
        reads.append(kinegen.read_measurements(ur5, path, format=tmp_path / "format.yaml"))
    cv = kinegen.cross_validate_sessions(ur5, reads, names=files)
    args = ["ur5", "--format", str(tmp_path / "format.yaml")]
    for f in files:
        args += ["--measurements", f]
    section, _ = cli_section(*args)
    cv.pop("warnings")
    assert cv["points"] == section["points"] == ["x0,y0,z0", "x1,y1,z1", "x2,y2,z2"]
    for ours, theirs in zip(cv["levels"], section["levels"]):
        for a, b in zip(ours["held_out"], theirs["held_out"]):
            assert len(a["points"]) == 3
            assert a["rms"] == pytest.approx(b["rms"], rel=1e-6)
            assert [p["rms"] for p in a["points"]] == pytest.approx([p["rms"] for p in b["points"]], rel=1e-6)


def test_loss_auto_in_sensor_frames(sessions):
    """calibrate_sensor_frames(loss="auto") as calibrate --frame sensor --loss auto: each series in its own frame,
    each held out in turn (its frame registered with the arm fitted on the others); a few rows off by 20x the noise
    in one series choose a robust loss, which the calibration then uses."""
    arm, s = sessions
    series = []
    for k, (Q, P, _) in enumerate(s):
        c, n = np.cos(0.8 * k + 0.3), np.sin(0.8 * k + 0.3)
        R = np.array([[c, -n, 0], [n, c, 0], [0, 0, 1]])
        series.append((Q, (P - [1.0 + k, -0.5, 0.3 * k]) @ R))
    dirty = series[0][1].copy()
    dirty[::8] += 20 * 1e-5 * np.random.default_rng(3).normal(size=dirty[::8].shape)
    series[0] = (series[0][0], dirty)
    res = kinegen.calibrate_sensor_frames(arm, series, loss="auto")
    losses = res.json["loss_selection"]
    assert [c["loss"] for c in losses["candidates"]] == ["none", "huber", "cauchy"]
    assert losses["sessions"] == ["series[0]", "series[1]", "series[2]"]
    assert losses["chosen"] != "none" and res.json["termination"]["loss"] == losses["chosen"]
    with pytest.raises(ValueError, match="loss: expected 'none', 'huber', 'cauchy' or 'auto'"):
        kinegen.calibrate_sensor_frames(arm, series, loss="tukey")
    with pytest.raises(ValueError, match="loss: auto holds each session out in turn"):
        kinegen.calibrate_sensor_frames(arm, series[:1], loss="auto")
