"""Closed-form IK beyond the spherical wrist (three parallel axes, a 7-joint arm's free joint) and every turn
of joints whose limits allow more than one."""
import numpy as np
import pytest

import kinegen


def wrapped(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def test_ik_closed_forms_beyond_the_spherical_wrist():
    # UR5: three parallel axes, 8 solutions for a generic pose; Panda: joint 7 held.
    ur5 = kinegen.Robot("ur5")
    q = np.array([0.3, -1.1, 1.2, -0.7, 1.1, 0.4])
    solutions = ur5.ik(ur5.fk(q), current=q)
    assert len(solutions) == 8
    assert np.abs(wrapped(solutions[0].q - q)).max() < 1e-6
    panda = kinegen.Robot("panda")
    q7 = np.array([0.2, 0.3, -0.4, -1.8, 0.5, 1.9, 0.6])
    held = panda.ik(panda.fk(q7), current=q7, free=q7[6])
    assert held and all(s.q[6] == q7[6] for s in held)
    assert np.abs(wrapped(held[0].q - q7)).max() < 1e-6
    with pytest.raises(ValueError, match="expected a 7-joint arm"):
        ur5.ik(ur5.fk(q), free=0.1)


def test_ik_every_turn():
    # UR5 (limits +-360 deg): the current configuration with q6 - 2 pi is chosen as it is; all_turns gives 512.
    ur5 = kinegen.Robot("ur5")
    q = np.array([0.3, -1.2, 1.4, -0.5, 1.1, 0.7])
    current = q - np.array([0, 0, 0, 0, 0, 2 * np.pi])
    first = ur5.ik(ur5.fk(q), current=current)[0]
    assert np.abs(first.q - current).max() < 1e-9
    every = ur5.ik(ur5.fk(q), current=current, all_turns=True)
    assert len(every) == 512
    assert np.abs(every[0].q - current).max() < 1e-9
    assert all(s.within_limits and s.position_residual < 1e-9 for s in every)
    assert len({tuple(np.round(s.q, 6)) for s in every}) == 512
    assert np.abs(ur5.ik(ur5.fk(q), current=current, weights=np.ones(6))[0].q - current).max() < 1e-9
    with pytest.raises(ValueError, match="weights"):
        ur5.ik(ur5.fk(q), current=current, weights=np.ones(2))
    panda = kinegen.Robot("panda")
    with pytest.raises(ValueError, match="all_turns"):
        panda.ik(panda.fk(np.zeros(7) + 0.3), all_turns=True)
