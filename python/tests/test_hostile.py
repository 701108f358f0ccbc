"""Hostile values at every Python entry point (issue 29, item 10): a seeded
property test. Each case puts a refused value (NaN, inf, 1e308, 2^62, 101 rad,
1e9 mm, complex, boolean, text) at a random row and column of an otherwise
valid input, and asserts a ValueError that names it; the same inputs without
it must give finite results. Joint values are also given to the CLI, which
must refuse exactly those Python refuses, with the same reason."""
import os
import pathlib
import subprocess

import numpy as np
import pytest

import kinegen

SOURCE = pathlib.Path(os.environ.get("KINEGEN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("KINEGEN_CLI", "")

REFUSED_ANGLES = [np.nan, np.inf, -np.inf, 1e308, 2.0**62, 101.0, -1e4]
ACCEPTED_ANGLES = [0.0, -3.0, 99.5, -100.0]  # outside the joint limits but inside the 100 rad range


@pytest.fixture(scope="module")
def ta40():
    return kinegen.Robot("ta40")


@pytest.fixture(scope="module")
def campaign(ta40):
    Q = kinegen.plan_poses(ta40, 40, seed=3)
    P = np.array([ta40.fk(q)[:3, 3] for q in Q])
    return Q, P


def entry_points(robot, campaign):
    """name -> call(Q) for every function that takes joint values, Q of shape (N, 6)."""
    Q0, P = campaign
    # Contacts need configurations that hold the tool at their points (random ones are refused: the
    # nominal arm spreads them over metres); the hostile cell of Q goes into them.
    half = len(Q0) // 2
    Qc, names = kinegen.plan_point_poses(robot, {"s0": (1200, 300, 200), "s1": (1200, 350, 200)}, count=half)
    contacts = lambda Q: np.where(Q == Q0, Qc, Q)  # noqa: E731
    truth = np.zeros(42)
    return {
        "fk": lambda Q: robot.fk(Q),
        "fk threaded": lambda Q: robot.fk(np.repeat(Q, 1000, axis=0), threads=2),
        "jacobian": lambda Q: robot.jacobian(Q),
        "frames": lambda Q: robot.frames(Q[0]),
        "identification_matrix": lambda Q: robot.identification_matrix(Q),
        "ik current": lambda Q: robot.ik(robot.fk(np.zeros(6)), current=Q[0])[0].q,
        "calibrate": lambda Q: kinegen.calibrate(robot, Q, P[: len(Q)]).residual_rms,
        "validate": lambda Q: kinegen.validate(robot, Q, P[: len(Q)])["rms"],
        "simulate": lambda Q: kinegen.simulate(robot, Q, truth),
        "calibrate_points": lambda Q: kinegen.calibrate_points(robot, contacts(Q), names).residual_rms,
        "validate_points": lambda Q: kinegen.validate_points(robot, contacts(Q), names)["spread_rms"],
    }


SINGLE_ROW = {"frames", "ik current"}


def test_every_entry_point_refuses_every_hostile_joint_value(ta40, campaign):
    rng = np.random.default_rng(29)
    Q0, _ = campaign
    calls = entry_points(ta40, campaign)
    cases = 0
    for name, call in calls.items():
        assert np.all(np.isfinite(np.asarray(call(Q0.copy()), dtype=float)))
        for value in REFUSED_ANGLES:
            Q = Q0.copy()
            row = 0 if name in SINGLE_ROW else int(rng.integers(len(Q)))
            joint = int(rng.integers(6))
            Q[row, joint] = value
            with pytest.raises(ValueError) as caught:
                call(Q)
            text = str(caught.value)
            assert "joint %d (" % (joint + 1) in text, (name, value, text)
            assert "must be finite" in text or "out of range" in text, (name, value, text)
            cases += 1
    assert cases == len(calls) * len(REFUSED_ANGLES)


def test_values_inside_the_range_are_accepted(ta40):
    for value in ACCEPTED_ANGLES:
        q = np.zeros(6)
        q[2] = value
        assert np.all(np.isfinite(ta40.fk(q)))
        assert np.all(np.isfinite(ta40.jacobian(q)))


@pytest.mark.skipif(not CLI, reason="KINEGEN_CLI names the CLI (set by ctest)")
def test_python_refuses_what_the_cli_refuses_with_its_reason(ta40):
    for value in REFUSED_ANGLES + ACCEPTED_ANGLES:
        q = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
        q[4] = value
        run = subprocess.run([CLI, "fk", "ta40", "--q", ",".join(repr(float(v)) for v in q)], capture_output=True, text=True)
        try:
            ta40.fk(q)
            python_reason = None
        except ValueError as e:
            python_reason = str(e).split("joint 5 (wrist_pitch) ")[1].split(", got")[0]
        if python_reason is None:
            assert run.returncode == 0, (value, run.stderr)
        else:
            assert run.returncode == 2, (value, run.stdout)
            assert python_reason in run.stderr, (value, python_reason, run.stderr)


@pytest.mark.parametrize("bad", [
    np.zeros(6) + 1j, [1j] * 6, [True] * 6, np.array(["a"] * 6), np.array([None] * 6, dtype=object),
])
def test_input_that_numpy_would_cast_is_refused(ta40, bad):
    for call in (ta40.fk, ta40.jacobian, ta40.frames, ta40.identification_matrix):
        with pytest.raises(ValueError, match="expected (real numbers|an array of real numbers)"):
            call(bad)


def test_other_real_dtypes_give_the_float64_result(ta40):
    q = np.array([0, 1, 2, 3, 0, 1])  # exact in every dtype below
    expected = ta40.fk(q.astype(np.float64))
    for dtype in (np.int32, np.int64, np.uint8, np.float32):
        np.testing.assert_array_equal(ta40.fk(q.astype(dtype)), expected)
    np.testing.assert_array_equal(ta40.fk(list(q)), expected)


@pytest.mark.parametrize("out", [
    np.zeros((2, 4, 4), np.float32),                   # a cast would write into a copy
    np.zeros((2, 4, 4, 2))[..., 0],                    # not contiguous
    np.zeros((3, 4, 4)),                               # another shape
    np.zeros((2, 4, 4)).view(np.int64),                # another dtype of the same size
])
def test_an_out_array_that_cannot_be_written_in_place_is_refused(ta40, out):
    with pytest.raises(ValueError, match="out: expected a writable C-contiguous float64 array"):
        ta40.fk(np.zeros((2, 6)), out=out)


def test_a_read_only_out_is_refused_and_a_good_one_written(ta40):
    out = np.zeros((2, 4, 4))
    out.setflags(write=False)
    with pytest.raises(ValueError, match="out:"):
        ta40.fk(np.zeros((2, 6)), out=out)
    good = np.zeros((2, 4, 4))
    assert ta40.fk(np.zeros((2, 6)), out=good) is not None
    np.testing.assert_array_equal(good[1], ta40.fk(np.zeros(6)))


def test_hostile_positions_and_rotations(ta40, campaign):
    rng = np.random.default_rng(7)
    Q, P = campaign
    for value, reason in [(np.nan, "must be finite"), (np.inf, "must be finite"), (1e9, "out of range"),
                          (1e5, "times the arm's reach")]:
        bad = P.copy()
        row = int(rng.integers(1, len(P)))
        bad[row, int(rng.integers(3))] = value
        for call in (kinegen.calibrate, kinegen.validate):
            with pytest.raises(ValueError, match=reason):
                call(ta40, Q, bad)
    poses = np.hstack([P, np.zeros_like(P)])
    poses[5, 4] = 1e3
    with pytest.raises(ValueError, match="row 5: ry is out of range"):
        kinegen.calibrate(ta40, Q, poses)


def test_no_rows_is_refused(ta40):
    with pytest.raises(ValueError, match="no rows"):
        kinegen.validate(ta40, np.zeros((0, 6)), np.zeros((0, 3)))
    with pytest.raises(ValueError, match="no rows"):
        kinegen.calibrate(ta40, np.zeros((0, 6)), np.zeros((0, 3)))


@pytest.mark.parametrize("kwargs, fragment", [
    ({"noise": np.nan}, "noise: expected a finite value"),
    ({"noise": -1.0}, "noise: expected a finite value"),
    ({"compliance": -1.0}, "compliance: expected a finite value from 0 to 1"),
    ({"compliance": np.inf}, "compliance: expected a finite value"),
])
def test_simulate_options_are_checked_before_work(ta40, campaign, kwargs, fragment):
    with pytest.raises(ValueError, match=fragment):
        kinegen.simulate(ta40, campaign[0], np.zeros(42), **kwargs)


@pytest.mark.parametrize("index, value", [(0, np.nan), (5, np.inf), (7, 1e9), (40, 1e3)])
def test_simulate_refuses_a_hostile_truth(ta40, campaign, index, value):
    truth = np.zeros(42)
    truth[index] = value
    with pytest.raises(ValueError, match="truth: eps_"):
        kinegen.simulate(ta40, campaign[0], truth)
    with pytest.raises(ValueError, match="truth: expected 42 error parameters"):
        kinegen.simulate(ta40, campaign[0], np.zeros(41))
    with pytest.raises(ValueError, match="truth: expected real numbers"):
        kinegen.simulate(ta40, campaign[0], np.zeros(42) + 0j)


@pytest.mark.parametrize("cell", [(0, 3, np.nan), (1, 3, 1e300), (2, 0, np.inf)])
def test_ik_refuses_a_hostile_target(ta40, cell):
    T = np.eye(4)
    T[cell[0], cell[1]] = cell[2]
    with pytest.raises(ValueError, match="ik: target"):
        ta40.ik(T)
    with pytest.raises(ValueError, match="ik: free"):
        kinegen.Robot("panda").ik(np.eye(4), free=1e3)


def test_paths_may_be_pathlib_paths(tmp_path):
    robot = kinegen.Robot(SOURCE / "robots" / "ta40.yaml")
    assert robot.name == "ta40"
    csv = tmp_path / "m.csv"
    csv.write_text("q1,q2,q3,q4,q5,q6,x,y,z\n0,0,0,0,0,0,1000,0,0\n")
    assert kinegen.read_measurements(robot, csv)["Q"].shape == (1, 6)
    with pytest.raises(ValueError, match="missing.yaml: cannot open the file: no such file"):
        kinegen.Robot(tmp_path / "missing.yaml")


def test_fixed_point_inputs_that_crashed_the_process(ta40):
    """A distance from a point to itself aborted Python inside Ceres; an empty plan segfaulted."""
    Q = kinegen.plan_poses(ta40, 10, seed=2)
    names = ["a"] * 5 + ["b"] * 5
    for call in (kinegen.calibrate_points, kinegen.validate_points):
        with pytest.raises(ValueError, match="a distance is between two different points"):
            call(ta40, Q, names, [("a", "a", 400.0)])
        with pytest.raises(ValueError, match="not a positive number up to 1e9"):
            call(ta40, Q, names, [("a", "b", 1e300)])
    with pytest.raises(ValueError, match="at least one point"):
        kinegen.plan_point_poses(ta40, {}, count=5)
    with pytest.raises(ValueError, match="x must be finite"):
        kinegen.plan_point_poses(ta40, {"a": (np.nan, 0.0, 0.0)}, count=5)


def test_an_out_array_that_shares_memory_with_q_is_refused(ta40):
    n = 10
    buffer = np.zeros(n * 16)
    q = buffer[: n * 6].reshape(n, 6)
    with pytest.raises(ValueError, match="must not share memory with q"):
        ta40.fk(q, out=buffer.reshape(n, 4, 4))


def test_python_refuses_the_point_names_the_cli_refuses(ta40):
    """Issue 38: one point-name rule (the library's point_name_problem) for files, the CLI and Python."""
    Q = kinegen.plan_poses(ta40, 10, seed=2)
    for call in (kinegen.calibrate_points, kinegen.validate_points):
        with pytest.raises(ValueError, match="points: 'socket one' is not a point name"):
            call(ta40, Q, ["socket one"] * 5 + ["b"] * 5)
    with pytest.raises(ValueError, match="points: 'a b' is not a point name"):
        kinegen.plan_point_poses(ta40, {"a b": (1000.0, 0.0, 500.0)}, count=5)
    with pytest.raises(ValueError, match="count: 1000 configurations per point asked"):
        kinegen.plan_point_poses(ta40, {"a": (1000.0, 0.0, 500.0)}, count=1000)


def test_python_refuses_a_series_given_twice(ta40, campaign):
    Q, P = campaign
    with pytest.raises(ValueError, match=r"series\[1\] row 1 repeats row 1 of series\[0\] exactly"):
        kinegen.calibrate_sensor_frames(ta40, [(Q, P), (Q, P)])


def test_python_errors_name_python_arguments_not_cli_options(ta40, tmp_path):
    """The library's refusals name its arguments (count, points, tip) or the data, never a CLI option."""
    Q = kinegen.plan_poses(ta40, 10, seed=2)
    names = ["a"] * 5 + ["b"] * 5
    messages = []
    for call in (lambda: kinegen.plan_poses(ta40, 0),
                 lambda: kinegen.calibrate_points(ta40, Q, names, [("a", "a", 400.0)]),
                 lambda: kinegen.validate_points(ta40, Q, names, [("a", "zz", 400.0)]),
                 lambda: kinegen.Robot(SOURCE / "tests" / "bad_input" / "files" / "good.urdf", base="base", tip="nowhere"),
                 lambda: kinegen.Robot(SOURCE / "tests" / "bad_input" / "files" / "no_chain.urdf")):
        with pytest.raises(ValueError) as caught:
            call()
        messages.append(str(caught.value))
    assert messages[0].startswith("count: 0 poses asked"), messages[0]
    assert "the distance a,a,400: a distance is between two different points" in messages[1], messages[1]
    assert "no point 'zz'" in messages[2], messages[2]
    assert "tip: no link named 'nowhere'" in messages[3], messages[3]
    assert "name the chain: its base and tip links" in messages[4], messages[4]
    for m in messages:
        assert "--" not in m, m


def test_poorly_observable_parameters_are_one_warning_and_a_list(ta40):
    rng = np.random.default_rng(38)
    Q = np.array([0.3, 0.6, -0.4, 0.5, 0.7, -0.2]) + rng.uniform(-0.12, 0.12, (80, 6))
    P = kinegen.simulate(ta40, Q, np.zeros(42), noise=0.01, seed=3)
    c = kinegen.calibrate(ta40, Q, P)
    assert len(c.poorly_observable) >= 4
    assert sum("poorly observable" in w for w in c.warnings) == 1
    assert c.poorly_observable[0][1] >= c.poorly_observable[-1][1] > 100
