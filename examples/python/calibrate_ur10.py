"""A real arm from Python: the UR10 of the IPA dataset (Series A, a Leica laser
tracker measuring in its own frame), calibrated on the even rows and checked on
the odd ones.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/calibrate_ur10.py [DATASET_DIR]

1. read the tracker's file (';'-separated, decimal commas) with numpy;
2. register the tracker frame to the robot's base: the rigid transform that
   best maps the measured points onto the nominal model's (Kabsch / Umeyama
   without scale, on the fit rows only);
3. calibrate the geometric error model on the registered fit rows;
4. report the held-out position errors, nominal against calibrated.
"""
import pathlib
import sys

import numpy as np

import kinegen

here = pathlib.Path(__file__).resolve().parent
data = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else here.parents[2] / "shared/data/realdata/ipa_ur10_landgraf"
text = (data / "Series_A/measurements_grid.csv").read_text().replace(",", ".").splitlines()
rows = np.array([[float(cell) for cell in line.split(";")] for line in text[1:] if line.strip()])
Q, measured = rows[:, 7:13], rows[:, 14:17]  # joints (rad); T-Mac position in the tracker frame (mm)

arm = kinegen.Robot(str(here / "ur10.yaml"))
fit, held_out = np.arange(0, len(Q), 2), np.arange(1, len(Q), 2)


def register(model_points, tracker_points):
    """R, t with model ~ R tracker + t (least squares, proper rotation)."""
    mc, tc = model_points.mean(axis=0), tracker_points.mean(axis=0)
    U, _, Vt = np.linalg.svd((model_points - mc).T @ (tracker_points - tc))
    D = np.diag([1, 1, np.sign(np.linalg.det(U @ Vt))])
    R = U @ D @ Vt
    return R, mc - R @ tc


nominal = arm.fk(Q)[:, :3, 3]  # batch FK: (N, 4, 4)
R, t = register(nominal[fit], measured[fit])
in_base = measured @ R.T + t
res = kinegen.calibrate(arm, Q[fit], in_base[fit])
before = kinegen.validate(arm, Q[held_out], in_base[held_out])
after = kinegen.validate(res.calibrated, Q[held_out], in_base[held_out])
print(f"UR10 Series A: {len(fit)} fit rows, {len(held_out)} held out; {len(res.parameters)} identifiable parameters")
print(f"  registration residual (nominal model, fit rows): "
      f"{np.sqrt(np.mean(np.sum((nominal[fit] - in_base[fit]) ** 2, axis=1))):.3f} mm RMS")
print(f"  held-out position error, nominal + registration: rms {before['rms']:.3f} mm, p95 {before['p95']:.3f}, max {before['max']:.3f}")
print(f"  held-out position error, calibrated:             rms {after['rms']:.3f} mm, p95 {after['p95']:.3f}, max {after['max']:.3f}")
print(f"  fit residual {res.residual_rms_before:.3f} -> {res.residual_rms:.3f} mm RMS, converged: {res.converged}")
