"""Robot(file, compile=True): a robot file's generated code built with the system compiler."""
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

import kinegen

SOURCE = pathlib.Path(os.environ.get("KINEGEN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.mark.skipif(not shutil.which("cmake") or not (shutil.which("c++") or shutil.which("g++")),
                    reason="compile=True needs cmake and a C++ compiler")
def test_compile_true_gives_generated_speed_code_for_a_file_that_is_not_compiled_in(tmp_path, monkeypatch):
    """Robot(file, compile=True) builds the file's generated code with the system compiler (kept in a cache by
    content): it must agree with the numeric backend, be the generated backend, and come from the cache the
    second time."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    # In a folder whose name CMake would split at its ';' (kinegen_add_robot gets a copy).
    (tmp_path / "a;b c").mkdir()
    source = tmp_path / "a;b c" / "pieper_arm.yaml"
    shutil.copy(SOURCE / "tests" / "robots" / "pieper_arm.yaml", source)
    numeric = kinegen.Robot(str(source))
    compiled = kinegen.Robot(source, compile=True)
    assert numeric.backend == "numeric" and compiled.backend == "generated"
    modules = list((tmp_path / "cache" / "kinegen" / "robots").glob("*.so"))
    assert len(modules) == 1
    Q = np.random.default_rng(3).uniform(numeric.lower_limits, numeric.upper_limits, (200, numeric.dof))
    np.testing.assert_allclose(compiled.fk(Q), numeric.fk(Q), rtol=0, atol=1e-12 * numeric.reach)
    np.testing.assert_allclose(compiled.jacobian(Q), numeric.jacobian(Q), rtol=0, atol=1e-10 * numeric.reach)
    T = numeric.fk(Q[0])
    assert any(np.allclose(s.q, Q[0], atol=1e-8) for s in compiled.ik(T, all_turns=False))
    stamp = modules[0].stat().st_mtime_ns
    again = kinegen.Robot(source, compile=True)
    assert again.backend == "generated" and modules[0].stat().st_mtime_ns == stamp  # loaded, not rebuilt
    assert kinegen.Robot("ta40", compile=True).backend == "generated"  # compiled in already: nothing to build
    # A module that no longer hashes to its record (truncated: dlopen would crash the process) is never loaded:
    # a copy of the cache with the module truncated, in a process without cmake, must say it cannot rebuild it.
    # (This process has the module mapped: truncating that file would crash it.)
    copy = tmp_path / "copy" / "kinegen" / "robots"
    copy.mkdir(parents=True)
    (copy / modules[0].name).write_bytes(modules[0].read_bytes()[:4096])
    (copy / (modules[0].name + ".hash")).write_bytes((modules[0].parent / (modules[0].name + ".hash")).read_bytes())
    env = dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "copy"), PATH=str(tmp_path))
    run = subprocess.run([sys.executable, "-c", f"import kinegen; kinegen.Robot({str(source)!r}, compile=True)"],
                         env=env, capture_output=True, text=True)
    assert run.returncode == 1 and "needs cmake" in run.stderr, (run.returncode, run.stderr[-500:])


@pytest.mark.skipif(not shutil.which("cmake") or not (shutil.which("c++") or shutil.which("g++")),
                    reason="compile=True needs cmake and a C++ compiler")
def test_compile_true_applies_joint_terms(tmp_path, monkeypatch):
    # A calibrated file with joint terms compiles (its generated code applies them) and agrees with the
    # numeric backend, which applies them at run time.
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    source = SOURCE / "tests" / "generator" / "terms" / "ur5_terms.yaml"
    compiled, numeric = kinegen.Robot(source, compile=True), kinegen.Robot(source)
    assert compiled.backend == "generated" and numeric.backend == "numeric"
    Q = np.random.default_rng(4).uniform(-3, 3, size=(200, 6))
    assert np.abs(compiled.fk(Q) - numeric.fk(Q)).max() <= 1e-12 * numeric.reach
    assert np.abs(compiled.jacobian(Q) - numeric.jacobian(Q)).max() <= 1e-9 * numeric.reach
    target = compiled.fk(Q[0])
    solutions = compiled.ik(target, all_turns=False)
    assert len(solutions) == 8
    assert min(np.abs(np.remainder(s.q - Q[0] + np.pi, 2 * np.pi) - np.pi).max() for s in solutions) < 1e-7


def test_compile_true_says_what_it_needs(tmp_path, monkeypatch):
    monkeypatch.setenv("PATH", str(tmp_path))  # no cmake, no compiler
    with pytest.raises(RuntimeError, match="needs cmake and a C\\+\\+ compiler"):
        kinegen.Robot(SOURCE / "tests" / "robots" / "pieper_arm.yaml", compile=True)
    with pytest.raises(ValueError, match="cannot open the file"):  # the file's own error first
        kinegen.Robot(tmp_path / "missing.yaml", compile=True)
