"""A real arm from Python: the UR10 of the IPA dataset (Series A, a Leica laser
tracker measuring in its own frame), calibrated on the even rows and checked on
the odd ones, nothing registered by hand.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/calibrate_ur10.py [DATASET_DIR]

1. read the tracker's own file (';'-separated, decimal commas, named columns)
   through the format file the command line uses (examples/tracker/);
2. the baseline: the nominal model rigidly registered to the fit rows (Kabsch /
   Umeyama without scale), what a base + tool fit alone gives;
3. calibrate_sensor_frames: the tracker frame identified with the geometric
   errors (a closed-form registration starts the solve), then again with the
   non-geometric joint terms that cross-validation on the fit rows keeps;
4. report the held-out position errors, each through its own tracker frame.
"""
import pathlib
import sys

import numpy as np

import kinegen

here = pathlib.Path(__file__).resolve().parent
data = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here.parents[2] / "shared/data/realdata/ipa_ur10_landgraf"
arm = kinegen.Robot(str(here / "ur10.yaml"))
m = kinegen.read_measurements(arm, str(data / "Series_A/measurements_grid.csv"),
                              format=str(here.parent / "tracker/ipa_ur10_position.yaml"))
Q, measured = m["Q"], m["P"]  # joints (rad); the T-Mac's position in the tracker frame (mm)
fit, held_out = np.arange(0, len(Q), 2), np.arange(1, len(Q), 2)


def register(model_points, tracker_points):
    """world_from_tracker (4, 4) with model ~ R tracker + t (least squares, proper rotation)."""
    mc, tc = model_points.mean(axis=0), tracker_points.mean(axis=0)
    U, _, Vt = np.linalg.svd((model_points - mc).T @ (tracker_points - tc))
    T = np.eye(4)
    T[:3, :3] = U @ np.diag([1, 1, np.sign(np.linalg.det(U @ Vt))]) @ Vt
    T[:3, 3] = mc - T[:3, :3] @ tc
    return T


def held_out_error(robot, world_from_tracker):
    in_world = measured[held_out] @ world_from_tracker[:3, :3].T + world_from_tracker[:3, 3]
    return kinegen.validate(robot, Q[held_out], in_world)


nominal = held_out_error(arm, register(arm.fk(Q[fit])[:, :3, 3], measured[fit]))
geometric = kinegen.calibrate_sensor_frames(arm, [(Q[fit], measured[fit])])
terms = kinegen.calibrate_sensor_frames(arm, [(Q[fit], measured[fit])], terms="auto")
print(f"UR10 Series A: {len(fit)} fit rows, {len(held_out)} held out; {len(geometric.parameters)} identifiable parameters")
for name, result in (("nominal, rigidly registered", None), ("geometric, tracker frame identified", geometric),
                     ("with the joint terms kept", terms)):
    e = nominal if result is None else held_out_error(result.calibrated, result.frames[0])
    print(f"  held-out position error, {name + ':':37s} rms {e['rms']:.3f} mm, p95 {e['p95']:.3f}, max {e['max']:.3f}")
for candidate, cv_rms, chosen in terms.term_selection:
    print(f"    cross-validation: {candidate:22s} {cv_rms:.4f} mm{'  (kept)' if chosen else ''}")
print(f"  fit residual {terms.residual_rms_before:.3f} -> {terms.residual_rms:.3f} mm RMS, converged: {terms.converged}")
