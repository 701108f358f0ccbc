"""The Python module against the C++ results, an independent numpy DH chain,
its own batch and single paths, IK round trips, a calibration with a known
truth, and every documented error path. Run by ctest (Python.pytest) with
PYTHONPATH=<build>/python and KINEGEN_SOURCE_DIR set."""
import json
import os
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import kinegen

SOURCE = pathlib.Path(os.environ.get("KINEGEN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("KINEGEN_CLI", "")

# The TA-40's standard DH table (robots/ta40.yaml, seed Table 1): a, d, alpha, theta in mm and degrees.
TA40_DH = [(115, 0, 90, 0), (753, 0, 0, 0), (188, 0, 90, 0), (0, 747, -90, 0), (0, 0, 90, 0), (0, 360, 0, 0)]


def dh_frames(q):
    """Independent standard-DH chain: A_i = Rz(theta + q) Tz(d) Tx(a) Rx(alpha)."""
    frames = [np.eye(4)]
    for (a, d, alpha, theta), qi in zip(TA40_DH, q):
        t, al = np.radians(theta) + qi, np.radians(alpha)
        ct, st, ca, sa = np.cos(t), np.sin(t), np.cos(al), np.sin(al)
        A = np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])
        frames.append(frames[-1] @ A)
    return frames


def dh_jacobian(q):
    frames = dh_frames(q)
    p = frames[-1][:3, 3]
    J = np.zeros((6, 6))
    for i in range(6):
        z, o = frames[i][:3, 2], frames[i][:3, 3]
        J[:3, i] = np.cross(z, p - o)
        J[3:, i] = z
    return J


@pytest.fixture(scope="module")
def ta40():
    return kinegen.Robot("ta40")


def configurations(arm, n, seed=1):
    return np.random.default_rng(seed).uniform(arm.lower_limits, arm.upper_limits, (n, arm.dof))


def test_robots_and_properties(ta40):
    assert "ta40" in kinegen.robots()
    assert (ta40.name, ta40.dof, ta40.length_unit, ta40.backend) == ("ta40", 6, "mm", "generated")
    np.testing.assert_allclose(ta40.lower_limits, np.radians([-10, -90, -150, -180, -120, -180]))


def test_fk_and_jacobian_against_an_independent_dh_chain(ta40):
    reach = ta40.reach
    for q in configurations(ta40, 200):
        T = ta40.fk(q)
        assert T.shape == (4, 4)
        np.testing.assert_allclose(T[:3, 3], dh_frames(q)[-1][:3, 3], atol=1e-9 * reach)
        np.testing.assert_allclose(T[:3, :3], dh_frames(q)[-1][:3, :3], atol=1e-12)
        np.testing.assert_allclose(ta40.jacobian(q), dh_jacobian(q), atol=1e-9 * reach)
    frames = ta40.frames(q)
    assert frames.shape == (7, 4, 4)
    np.testing.assert_allclose(frames[3][:3, 3], dh_frames(q)[3][:3, 3], atol=1e-9 * reach)


def test_batch_equals_the_loop(ta40):
    Q = configurations(ta40, 1003)  # SIMD lanes and a remainder
    Ts, Js = ta40.fk(Q), ta40.jacobian(Q)
    assert Ts.shape == (1003, 4, 4) and Js.shape == (1003, 6, 6)
    for k in (0, 1, 7, 8, 500, 1002):
        np.testing.assert_allclose(Ts[k], ta40.fk(Q[k]), atol=1e-9 * ta40.reach, rtol=0)
        np.testing.assert_allclose(Js[k], ta40.jacobian(Q[k]), atol=1e-9 * ta40.reach, rtol=0)
    # Threaded batches (chunks of 16384 or more) equal one thread, remainders
    # included, up to the rounding of SIMD lanes against the scalar remainder.
    big = configurations(ta40, 3 * 16384 + 5, seed=9)
    for threads in (2, 3):
        np.testing.assert_allclose(ta40.fk(big, threads=threads), ta40.fk(big, threads=1), atol=1e-12 * ta40.reach, rtol=0)
        np.testing.assert_allclose(ta40.jacobian(big, threads=threads), ta40.jacobian(big, threads=1),
                                   atol=1e-12 * ta40.reach, rtol=0)
    with pytest.raises(ValueError, match="threads"):
        ta40.fk(big, threads=-1)
    G = ta40.identification_matrix(Q[:10])
    assert G.shape == (10, 3, len(ta40.model()["identifiable"]))
    np.testing.assert_array_equal(G[4], ta40.identification_matrix(Q[4]))


def test_matches_the_cli_and_the_numeric_reference(ta40, tmp_path):
    q = configurations(ta40, 1, seed=5)[0]
    if CLI:
        out = subprocess.run([CLI, "fk", "ta40", "--json", "--q", ",".join(repr(v) for v in q)], check=True,
                             capture_output=True, text=True).stdout
        cli = json.loads(out)
        np.testing.assert_allclose(ta40.fk(q)[:3, 3], cli["translation"], atol=1e-9)
    # The same file with one comment more is not compiled in: the numeric reference.
    copy = tmp_path / "ta40.yaml"
    copy.write_text((SOURCE / "robots/ta40.yaml").read_text() + "# a copy\n")
    numeric = kinegen.Robot(str(copy))
    assert numeric.backend == "numeric"
    np.testing.assert_allclose(numeric.fk(q), ta40.fk(q), atol=1e-9 * ta40.reach)
    np.testing.assert_allclose(numeric.identification_matrix(q, "pose"), ta40.identification_matrix(q, "pose"),
                               atol=1e-9 * ta40.reach)


def test_model_explains_eliminations(ta40):
    m = ta40.model("position")
    assert m["parameters"] == 42 and len(m["identifiable"]) + len(m["eliminated"]) == 42
    assert all(e["rule"] and e["explanation"] for e in m["eliminated"])
    assert len(ta40.model("pose")["identifiable"]) > len(m["identifiable"])


def wrapped(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def test_ik_round_trips(ta40):
    found = 0
    for q in configurations(ta40, 200, seed=3):
        solutions = ta40.ik(ta40.fk(q), current=q)
        assert solutions, q
        for s in solutions:
            np.testing.assert_allclose(ta40.fk(s.q), ta40.fk(q), atol=1e-9 * ta40.reach)
            assert s.residual <= 1e-9 * ta40.reach
        found += any(np.abs(wrapped(s.q - q)).max() < 1e-6 for s in solutions)
    assert found >= 199
    far = np.eye(4)
    far[:3, 3] = [1e5, 0, 0]
    assert ta40.ik(far) == []


def test_calibration_recovers_the_truth(ta40):
    rng = np.random.default_rng(7)
    n = 6 * (ta40.dof + 1)
    truth = np.where(np.arange(n) % 6 < 3, rng.normal(0, 0.5, n), rng.normal(0, 0.002, n))
    Q = kinegen.plan_poses(ta40, count=60, measure="pose", seed=2)
    assert Q.shape == (60, 6)
    assert np.all(Q >= ta40.lower_limits - 1e-12) and np.all(Q <= ta40.upper_limits + 1e-12)
    P = kinegen.simulate(ta40, Q, truth, measure="pose", noise=0.0)
    res = kinegen.calibrate(ta40, Q, P)
    assert res.converged and res.residual_rms < 1e-6 < res.residual_rms_before
    assert set(res.parameters) == set(ta40.model("pose")["identifiable"])
    assert res.covariance.shape == (len(res.parameters),) * 2
    held_out = configurations(ta40, 40, seed=11)
    truth_positions = kinegen.simulate(ta40, held_out, truth)
    nominal = kinegen.validate(ta40, held_out, truth_positions)
    calibrated = kinegen.validate(res.calibrated, held_out, truth_positions)
    assert nominal["rms"] > 1 and calibrated["rms"] < 1e-6, (nominal, calibrated)
    assert set(calibrated) == {"rms", "mean", "max", "p95", "unit"}
    assert_calibration_schema(res.json, "instrument")
    assert [p["name"] for p in res.json["parameters"]] == list(res.parameters)


def assert_calibration_schema(j, mode):
    """A result's .json is what `kinegen calibrate --json` prints: docs/schema/calibration-result.schema.json."""
    import jsonschema  # python3-jsonschema (tools/install-deps.sh)
    schema = json.loads((SOURCE / "docs/schema/calibration-result.schema.json").read_text())
    jsonschema.Draft7Validator(schema).validate(j)
    assert j["mode"] == mode


def test_calibration_levels_and_fixed_parameters(ta40):
    """parameters= and fix= (issue 41): the registration level fits E_0 and the
    tool point alone; a fixed parameter stays at its start value."""
    rng = np.random.default_rng(3)
    n = 6 * (ta40.dof + 1)
    truth = np.where(np.arange(n) % 6 < 3, rng.normal(0, 0.5, n), rng.normal(0, 0.002, n))
    Q = kinegen.plan_poses(ta40, count=60, seed=5)
    P = kinegen.simulate(ta40, Q, truth)
    full = kinegen.calibrate(ta40, Q, P)
    registration = kinegen.calibrate(ta40, Q, P, parameters="registration")
    assert registration.parameter_level == "registration" and full.parameter_level == "geometric"
    frames = {int(name[5:]) for name in registration.parameters}
    assert frames <= {0, ta40.dof} and registration.residual_rms > full.residual_rms
    assert set(registration.held_at_start) and not full.held_at_start
    name = sorted(full.parameters)[2]
    fixed = kinegen.calibrate(ta40, Q, P, fix=[name])
    assert name not in fixed.parameters and fixed.held_at_start == [name]
    assert fixed.errors[6 * int(name[5:]) + "xyzprs".index(name[4])] == 0
    listed = kinegen.calibrate(ta40, Q, P, parameters=["eps_x0", "eps_y0", "eps_z0"])
    assert sorted(listed.parameters) == ["eps_x0", "eps_y0", "eps_z0"]
    with pytest.raises(ValueError, match="parameters: expected 'registration'"):
        kinegen.calibrate(ta40, Q, P, parameters="offsets")
    with pytest.raises(ValueError, match="'eps_w1' is not an error parameter"):
        kinegen.calibrate(ta40, Q, P, fix=["eps_w1"])


MUKCA = SOURCE.parent / "shared/data/realdata/mukca_sockets"


def contacts(placement, tag):
    """A MUKCa placement's two sockets as (Q, point names)."""
    rows = [(np.loadtxt(MUKCA / "data/panda_7" / placement / f"hole_{h}.csv", delimiter=","), f"{tag}{h}") for h in (0, 1)]
    return np.vstack([q for q, _ in rows]), [name for q, name in rows for _ in range(len(q))]


@pytest.mark.skipif(not MUKCA.exists(), reason="no MUKCa data")
def test_calibration_at_fixed_points_of_a_real_panda():
    """No instrument: a real Panda (MUKCa panda_7) fit on two sockets of its front placement, the
    same as `kinegen calibrate --points`; judged on the right placement."""
    panda = kinegen.Robot(str(MUKCA / "urdf/panda.urdf"), base="panda_link0", tip="ball_link")
    Q, names = contacts("front", "s")
    res = kinegen.calibrate_points(panda, Q, names, distances=[("s0", "s1", 0.05)])
    assert res.converged and res.residual_rms < 0.1 * res.residual_rms_before
    assert set(res.points) == {"s0", "s1"}
    assert abs(np.linalg.norm(res.points["s0"] - res.points["s1"]) - 0.05) < 1e-4
    assert ("eps_x0", "fixed-points") in [(n, rule) for n, rule, _ in res.not_identifiable]
    assert_calibration_schema(res.json, "fixed-points")
    assert res.json["fixed_points"]["known_distances"] == 1
    Qr, names_r = contacts("right", "r")
    before = kinegen.validate_points(panda, Qr, names_r, [("r0", "r1", 0.05)])
    after = kinegen.validate_points(res.calibrated, Qr, names_r, [("r0", "r1", 0.05)])
    assert after["unit"] == "m" and after["points"]["r0"]["count"] == len([n for n in names_r if n == "r0"])
    assert after["spread_rms"] < 0.1 * before["spread_rms"], (before, after)
    assert abs(after["distances"][0]["error"]) < 0.2 * abs(before["distances"][0]["error"])
    # The relevance prior is the default; least squares fits the same contacts no better held out.
    assert res.prior["kind"] == "relevance" and res.prior["held_at_nominal"], res.prior
    assert res.prior["effective_parameters"] < len(res.parameters)
    plain = kinegen.calibrate_points(panda, Q, names, distances=[("s0", "s1", 0.05)], prior="none")
    assert plain.prior == {"kind": "none"}
    held_plain = kinegen.validate_points(plain.calibrated, Qr, names_r, [("r0", "r1", 0.05)])
    assert after["spread_rms"] < held_plain["spread_rms"], (after, held_plain)
    # Of the calibration itself: validate --points --json's three rows, the registration the tool point fitted
    # alone on the front contacts.
    rows = kinegen.validate_points(res, Qr, names_r, [("r0", "r1", 0.05)])
    assert list(rows) == ["robot", "units", "contacts", "nominal", "registration", "calibrated"]
    assert rows["nominal"]["spread_rms"] == pytest.approx(before["spread_rms"], rel=1e-12)
    assert rows["calibrated"]["spread_rms"] == pytest.approx(after["spread_rms"], rel=1e-12)
    assert after["spread_rms"] < rows["registration"]["spread_rms"] != rows["nominal"]["spread_rms"], rows
    if CLI:  # the same rows as the command line's
        d = pathlib.Path(os.environ.get("TMPDIR", "/tmp")) / f"kinegen_panda_points_{os.getpid()}"
        d.mkdir(exist_ok=True)
        header = [f"q{i + 1}" for i in range(panda.dof)] + ["point"]
        write_csv(d / "front.csv", header, [list(q) + [n] for q, n in zip(Q, names)])
        write_csv(d / "right.csv", header, [list(q) + [n] for q, n in zip(Qr, names_r)])
        urdf = ["--base", "panda_link0", "--tip", "ball_link"]
        cli_json("calibrate", str(MUKCA / "urdf/panda.urdf"), *urdf, "--points", str(d / "front.csv"), "--distance",
                 "s0,s1,0.05", "--out", str(d / "cal.urdf"))
        theirs = cli_json("validate", str(MUKCA / "urdf/panda.urdf"), *urdf, "--calibration", str(d / "cal.urdf"),
                          "--points", str(d / "right.csv"), "--distance", "r0,r1,0.05")
        shutil.rmtree(d)
        for row in ("nominal", "registration", "calibrated"):
            assert rows[row]["spread_rms"] == pytest.approx(theirs[row]["spread_rms"], rel=1e-6), row
    with pytest.raises(ValueError, match="prior: expected 'relevance' or 'none', got 'ridge'"):
        kinegen.calibrate_points(panda, Q, names, distances=[("s0", "s1", 0.05)], prior="ridge")


def cli_json(*args):
    if not CLI:
        pytest.skip("KINEGEN_CLI is not set")
    r = subprocess.run([CLI, *args, "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return json.loads(r.stdout)


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(v if isinstance(v, str) else f"{v:.17g}" for v in row) + "\n")


def test_validate_of_a_calibration_is_the_clis(tmp_path):
    """validate(res, Q, P) returns `kinegen validate --json`'s rows: nominal, the registration (the base and
    tool alone fitted on the calibration's own rows, evaluated on the held-out rows) and calibrated."""
    arm = kinegen.Robot("ur5")
    truth = np.random.default_rng(1).normal(0, 1e-3, 6 * (arm.dof + 1))
    Q = np.random.default_rng(2).uniform(arm.lower_limits, arm.upper_limits, (40, arm.dof))
    P = kinegen.simulate(arm, Q, truth, noise=1e-5, seed=3)
    Qh = np.random.default_rng(4).uniform(arm.lower_limits, arm.upper_limits, (30, arm.dof))
    Ph = kinegen.simulate(arm, Qh, truth, noise=1e-5, seed=5)
    res = kinegen.calibrate(arm, Q, P)
    v = kinegen.validate(res, Qh, Ph)
    registration = kinegen.calibrate(arm, Q, P, parameters="registration")
    assert v["registration"]["rms"] == pytest.approx(kinegen.validate(registration.calibrated, Qh, Ph)["rms"], rel=1e-9)
    assert v["nominal"]["rms"] == pytest.approx(kinegen.validate(arm, Qh, Ph)["rms"], rel=1e-12)
    assert v["calibrated"]["rms"] < 0.1 * v["registration"]["rms"] < v["nominal"]["rms"], v
    header = [f"q{i + 1}" for i in range(arm.dof)] + ["x", "y", "z"]
    write_csv(tmp_path / "fit.csv", header, np.hstack([Q, P]))
    write_csv(tmp_path / "held.csv", header, np.hstack([Qh, Ph]))
    cli_json("calibrate", "ur5", "--measurements", str(tmp_path / "fit.csv"), "--out", str(tmp_path / "cal.yaml"))
    theirs = cli_json("validate", "ur5", "--calibration", str(tmp_path / "cal.yaml"), "--measurements",
                      str(tmp_path / "held.csv"))
    assert v.keys() == theirs.keys()
    for row in ("nominal", "registration", "calibrated"):
        assert v[row]["rms"] == pytest.approx(theirs[row]["rms"], rel=1e-6), row
    # In a new sensor set-up (the default after calibrate_sensor_frames): each arm's frame registered on the rows.
    turned = kinegen.calibrate_sensor_frames(arm, [(Q, P + [1.0, -0.5, 0.2])])
    s = kinegen.validate(turned, Qh, Ph + [0.3, 0.1, -2.0])
    assert s["calibrated"]["rms"] < 0.1 * s["registration"]["rms"], s
    with pytest.raises(ValueError, match="frame: expected 'world' or 'sensor'"):
        kinegen.validate(res, Qh, Ph, frame="tracker")


def test_planned_contacts_hold_the_tool_at_each_point(ta40):
    Q, names = kinegen.plan_point_poses(ta40, {"a": (1200, 300, 200), "b": (1200, 350, 200)}, count=10)
    assert Q.shape == (20, 6) and names.count("a") == 10
    held = kinegen.validate_points(ta40, Q, names, [("a", "b", 50)])
    assert held["spread_rms"] < 1e-6 and abs(held["distances"][0]["error"]) < 1e-6


def turned(axis, angle, offset):
    """A rigid transform (4, 4): Rodrigues' rotation about `axis`, then `offset`."""
    k = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    T = np.eye(4)
    T[:3, :3] = np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K
    T[:3, 3] = offset
    return T


def test_calibration_in_sensor_frames(ta40):
    """Two series, each seen by a tracker in its own frame (half a turn, metres
    away): the arm and both frames identified, predictions exact in either frame."""
    rng = np.random.default_rng(9)
    n = 6 * (ta40.dof + 1)
    truth = np.where(np.arange(n) % 6 < 3, rng.normal(0, 0.5, n), rng.normal(0, 0.002, n))
    Q = kinegen.plan_poses(ta40, count=80, seed=4)
    P = kinegen.simulate(ta40, Q, truth)
    S = [turned([0.3, -0.2, 1], np.pi, [5000, -2000, 700]), turned([-1, 0.5, 0.2], 2.4, [-3000, 4000, -1000])]

    def seen(T, points):
        return (np.linalg.inv(T) @ np.c_[points, np.ones(len(points))].T).T[:, :3]

    res = kinegen.calibrate_sensor_frames(ta40, [(Q[::2], seen(S[0], P[::2])), (Q[1::2], seen(S[1], P[1::2]))])
    assert_calibration_schema(res.json, "sensor-frames")
    assert [m["name"] for m in res.json["mounts"]] == ["series[0]", "series[1]"]
    # Exact data: what is left is the error model's second order (about 1e-7 of the reach).
    assert res.converged and res.residual_rms < 1e-3 < res.residual_rms_before
    assert len(res.frames) == 2 and len(res.frames_stddev) == 2 and res.frames[0].shape == (4, 4)
    # The frames absorb the base error E_0, so compare the move between the trackers.
    move, true_move = np.linalg.inv(res.frames[0]) @ res.frames[1], np.linalg.inv(S[0]) @ S[1]
    np.testing.assert_allclose(move[:3, :3], true_move[:3, :3], atol=1e-6)
    np.testing.assert_allclose(move[:3, 3], true_move[:3, 3], atol=1e-3)
    held_out = configurations(ta40, 30, seed=13)
    truth_positions = kinegen.simulate(ta40, held_out, truth)
    predicted = seen(res.frames[1], res.calibrated.fk(held_out)[:, :3, 3])
    np.testing.assert_allclose(predicted, seen(S[1], truth_positions), atol=2e-3)
    assert res.pose_weights == {"mode": "reach"}
    with pytest.raises(ValueError, match="expected a list of"):
        kinegen.calibrate_sensor_frames(ta40, [])
    with pytest.raises(ValueError, match="pose_weights: expected"):
        kinegen.calibrate(ta40, Q, P, pose_weights="heavy")


def test_tracker_export_read_and_weighted(ta40, tmp_path):
    """A tracker's own export (';', decimal commas, metres, named columns, a sigma
    column, a column to ignore) read as the CLI reads it; its sigmas weight the fit."""
    Q = kinegen.plan_poses(ta40, count=60, seed=5)
    rng = np.random.default_rng(3)
    n = 6 * (ta40.dof + 1)
    truth = np.where(np.arange(n) % 6 < 3, rng.normal(0, 0.5, n), rng.normal(0, 0.002, n))
    P = kinegen.simulate(ta40, Q, truth)
    sigma = np.where(np.arange(len(Q)) % 2 == 1, 2.0, 0.01)  # mm: odd rows 200 times noisier
    noisy = P + sigma[:, None] * rng.normal(size=P.shape)
    (tmp_path / "format.yaml").write_text('delimiter: ";"\ndecimal: ","\njoints: [J1, J2, J3, J4, J5, J6]\n'
                                          "position: [X, Y, Z]\nposition_unit: m\nsigma: {position: S}\n")
    lines = ["J1;J2;J3;J4;J5;J6;X;Y;Z;S;Note"]
    for q, p, s in zip(Q, noisy, sigma):
        cells = [f"{v:.17g}" for v in [*q, *(p / 1000), s / 1000]]
        lines.append(";".join(c.replace(".", ",") for c in cells) + ";ok")
    (tmp_path / "export.csv").write_text("\n".join(lines) + "\n")
    m = kinegen.read_measurements(ta40, str(tmp_path / "export.csv"), format=str(tmp_path / "format.yaml"))
    assert m["Q"].shape == (60, 6) and m["P"].shape == (60, 3) and "rotation_sigma" not in m
    np.testing.assert_allclose(m["P"], noisy, atol=1e-9)
    np.testing.assert_allclose(m["position_sigma"], np.repeat(sigma[:, None], 3, axis=1), rtol=1e-12)
    assert any("Note" in note for note in m["notes"]), m["notes"]
    held_out = configurations(ta40, 40, seed=17)
    truth_positions = kinegen.simulate(ta40, held_out, truth)
    weighted = kinegen.calibrate(ta40, m["Q"], m["P"], position_sigma=m["position_sigma"])
    plain = kinegen.calibrate(ta40, m["Q"], m["P"])
    in_frame = kinegen.calibrate_sensor_frames(ta40, [m])  # the dict's sigmas weight it too
    errors = [kinegen.validate(r.calibrated, held_out, truth_positions)["rms"] for r in (weighted, plain)]
    assert errors[0] < 0.3 * errors[1], errors
    S = np.linalg.inv(in_frame.frames[0])  # the tracker's frame is the world here, up to the base error
    predicted = in_frame.calibrated.fk(held_out)[:, :3, 3] @ S[:3, :3].T + S[:3, 3]
    assert np.sqrt(np.mean(np.sum((predicted - truth_positions) ** 2, axis=1))) < 0.3 * errors[1]
    (tmp_path / "bad.csv").write_text(lines[0] + "\n" + lines[1].replace(";", ";x", 1) + "\n")
    with pytest.raises(ValueError, match="bad.csv:2:"):
        kinegen.read_measurements(ta40, str(tmp_path / "bad.csv"), format=str(tmp_path / "format.yaml"))
    with pytest.raises(ValueError, match="position_sigma: expected shape"):
        kinegen.calibrate(ta40, Q, P, position_sigma=np.ones((3, 3)))


def test_sagging_arm_joint_terms(ta40, tmp_path):
    """Compliance under gravity: identified, applied by the calibrated robot, and
    read back from a calibrated file as the CLI writes it (kinegen.Robot applies its terms)."""
    truth = np.zeros(6 * (ta40.dof + 1))
    Q = kinegen.plan_poses(ta40, count=80, measure="pose", seed=3)
    P = kinegen.simulate(ta40, Q, truth, measure="pose", noise=0.0, compliance=2e-7)
    geometric = kinegen.calibrate(ta40, Q, P)
    res = kinegen.calibrate(ta40, Q, P, terms="auto")
    assert [t[0] for t in res.term_selection][:2] == ["none", "compliance"]
    assert "compliance" in res.joint_terms and "compliance_stddev" in res.joint_terms
    assert res.calibrated.has_joint_terms and not ta40.has_joint_terms
    held_out = configurations(ta40, 40, seed=12)
    sagging = kinegen.simulate(ta40, held_out, truth, compliance=2e-7)
    with_terms = kinegen.validate(res.calibrated, held_out, sagging)["rms"]
    without = kinegen.validate(geometric.calibrated, held_out, sagging)["rms"]
    assert with_terms < 1e-3 < without, (with_terms, without)
    text = (SOURCE / "robots/ta40.yaml").read_text() + "joint_terms:\n  compliance: [2e-7, 2e-7, 2e-7, 2e-7, 2e-7, 2e-7]\n"
    (tmp_path / "sagging.yaml").write_text(text)
    from_file = kinegen.Robot(str(tmp_path / "sagging.yaml"))
    assert from_file.has_joint_terms
    q = held_out[0]
    np.testing.assert_allclose(from_file.fk(q)[:3, 3], sagging[0], atol=1e-9)
    assert any(np.allclose(s.q, q, atol=1e-8) for s in from_file.ik(from_file.fk(q)))
    with pytest.raises(ValueError, match="terms: expected"):
        kinegen.calibrate(ta40, Q, P, terms="stiffness")


def test_urdf_chain():
    urdf = str(SOURCE / "tests/robots/abb_irb120.urdf")
    by_element = kinegen.Robot(urdf)
    by_name = kinegen.Robot(urdf, base="base_link", tip="tool0")
    q = np.full(6, 0.3)
    np.testing.assert_allclose(by_element.fk(q), by_name.fk(q), atol=1e-12)
    assert kinegen.Robot(urdf, base="base_link", tip="link_3").dof == 3


@pytest.mark.parametrize("call, error, fragment", [
    (lambda a: a.fk([0, 0, 0]), ValueError, "expected q of shape (6,) or (N, 6), got (3,)"),
    (lambda a: a.jacobian(np.zeros((2, 5))), ValueError, "expected q of shape (6,) or (N, 6), got (2, 5)"),
    (lambda a: a.identification_matrix(np.zeros(6), "joints"), ValueError, "expected 'position' or 'pose'"),
    (lambda a: a.ik(np.zeros((4, 4))), ValueError, "not a homogeneous rigid transform"),
    (lambda a: kinegen.calibrate(a, np.zeros((5, 6)), np.zeros((5, 4))), ValueError, "expected P of shape (5, 3)"),
    (lambda a: kinegen.calibrate(a, np.zeros((5, 6)), np.zeros((5, 3)), method="gauss"), ValueError, "'lm' or 'linear'"),
    (lambda a: kinegen.calibrate(a, np.zeros((2, 6)), np.zeros((2, 3))), ValueError, "fewer than the"),
    (lambda a: kinegen.plan_poses(a, count=0), ValueError, "count: 0 poses asked"),  # the argument, not a CLI option
    (lambda a: kinegen.calibrate_points(a, np.zeros((3, 6)), ["p", "q", "q"]), ValueError, "point 'p' has 1 row"),
    (lambda a: kinegen.calibrate_points(a, np.zeros((4, 6)), ["p"] * 4, [("p", "z", 5.0)]), ValueError, "no point 'z'"),
    (lambda a: kinegen.calibrate_points(a, np.zeros((4, 6)), ["p"] * 3), ValueError, "one name per row of Q (4), got 3"),
    (lambda a: kinegen.Robot("no_such_robot"), FileNotFoundError, "neither a compiled-in robot"),
    (lambda a: kinegen.Robot("ta40", base="x", tip="y"), ValueError, "is not a .urdf file"),
])
def test_error_paths(ta40, call, error, fragment):
    with pytest.raises(error) as caught:
        call(ta40)
    assert fragment in str(caught.value)


def test_bad_robot_file_names_file_line_and_key(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text((SOURCE / "robots/ta40.yaml").read_text().replace("alpha: 0,", "alfa: 0,", 1))
    with pytest.raises(ValueError) as caught:
        kinegen.Robot(str(bad))
    assert str(bad) in str(caught.value) and "alfa: unknown key" in str(caught.value)


def test_several_points_per_pose_from_a_format_file(tmp_path):
    """Three markers on the UR5's tool (one hidden in some rows), read through a format with positions and
    calibrated: the nominal arm's exact rows leave no residual and the markers' distances come back."""
    ur5 = kinegen.Robot("ur5")
    rng = np.random.default_rng(4)
    markers = np.array([[0.05, 0, 0.02], [0, 0.06, 0.03], [-0.04, -0.03, 0.06]])  # in the tool frame (m)
    lines = ["q1,q2,q3,q4,q5,q6," + ",".join(f"{c}{p}" for p in range(3) for c in "xyz")]
    for k in range(40):
        q = rng.uniform(-2.5, 2.5, 6)
        T = ur5.fk(q)
        cells = []
        for p, d in enumerate(markers):
            x = (T[:3, :3] @ d + T[:3, 3]) * 1000
            cells += [""] * 3 if (p == 2 and k % 4 == 0) else [repr(v) for v in x]
        lines.append(",".join([repr(v) for v in q] + cells))
    (tmp_path / "rows.csv").write_text("\n".join(lines) + "\n")
    (tmp_path / "format.yaml").write_text("positions: [[x0, y0, z0], [x1, y1, z1], [x2, y2, z2]]\nposition_unit: mm\n")
    read = kinegen.read_measurements(ur5, tmp_path / "rows.csv", format=tmp_path / "format.yaml")
    assert [len(p["Q"]) for p in read["points"]] == [40, 40, 30]
    assert read["points"][2]["columns"] == ["x2", "y2", "z2"]
    c = kinegen.calibrate_tool_points(ur5, [read])
    assert c["unit"] == "m" and c["rms_after"] < 1e-9
    xyz = [np.asarray(p["xyz"]) for p in c["points"]]
    for a, b in [(0, 1), (1, 2), (0, 2)]:
        assert abs(np.linalg.norm(xyz[a] - xyz[b]) - np.linalg.norm(markers[a] - markers[b])) < 1e-9
    # The result as `kinegen calibrate --json` prints it: the one schema, each point on the last link.
    assert_calibration_schema(c["json"], "instrument")
    assert [p["name"] for p in c["json"]["points"]] == ["x0,y0,z0", "x1,y1,z1", "x2,y2,z2"]
    assert [p["parent"] for p in c["json"]["points"]] == ["last link"] * 3
    assert c["json"]["sources"] == ["series[0]"]
    with pytest.raises(ValueError, match="frame: expected"):
        kinegen.calibrate_tool_points(ur5, [read], frame="tracker")
