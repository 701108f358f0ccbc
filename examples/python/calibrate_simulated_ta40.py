"""Calibrating a simulated TA-40 from Python: hidden errors, planned poses,
a noisy laser tracker, and a held-out check against the truth.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/calibrate_simulated_ta40.py
"""
import numpy as np

import kinegen

arm = kinegen.Robot("ta40")
rng = np.random.default_rng(4)
n = 6 * (arm.dof + 1)
truth = np.where(np.arange(n) % 6 < 3, rng.normal(0, 1.0, n), rng.normal(0, np.radians(0.25), n))  # mm, rad

Q = kinegen.plan_poses(arm, count=40, measure="pose", criterion="O1", seed=1)  # (40, 6)
P = kinegen.simulate(arm, Q, truth, measure="pose", noise=0.02, seed=2)        # (40, 6): mm, rotation vectors
res = kinegen.calibrate(arm, Q, P)

held_out = rng.uniform(arm.lower_limits, arm.upper_limits, (200, arm.dof))
measured = kinegen.simulate(arm, held_out, truth, noise=0.0)
before, after = kinegen.validate(arm, held_out, measured), kinegen.validate(res.calibrated, held_out, measured)
print(f"{len(res.parameters)} identifiable parameters from {len(Q)} planned poses; converged: {res.converged}")
print(f"noise estimate {res.sigma:.4f} mm; fit residual {res.residual_rms_before:.2f} -> {res.residual_rms:.4f} mm RMS")
print(f"held-out tool position error: {before['rms']:.2f} mm -> {after['rms']:.4f} mm RMS (max {after['max']:.4f})")
name = max(res.parameters, key=lambda k: abs(res.parameters[k]))
print(f"largest identified parameter: {name} = {res.parameters[name]:.4f} +- {res.stddev[name]:.4f}")
T = arm.fk(held_out[0])
print(f"IK on the nominal arm: {len(arm.ik(T))} solutions; the preferred one first: {np.round(arm.ik(T)[0].q, 4)}")
