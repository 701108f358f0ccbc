"""Batch FK from Python against a Python loop of single calls and against the
C++ batch path (Google Benchmark fk/<robot>/batch, same run):

    PYTHONPATH=build/python /usr/bin/python3 bench/python_batch.py [build]

Prints ns per configuration for each and the ratios (docs/benchmarks.md)."""
import re
import subprocess
import sys
import time

import numpy as np

import kinegen

build = sys.argv[1] if len(sys.argv) > 1 else "build"
arm = kinegen.Robot("ta40")
Q = np.random.default_rng(1).uniform(arm.lower_limits, arm.upper_limits, (100_000, arm.dof))


def best(function, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


batch_ns = best(lambda: arm.fk(Q, threads=1), 7) / len(Q) * 1e9
jacobian_ns = best(lambda: arm.jacobian(Q, threads=1), 7) / len(Q) * 1e9
threaded_ns = best(lambda: arm.fk(Q), 7) / len(Q) * 1e9
threaded_jacobian_ns = best(lambda: arm.jacobian(Q), 7) / len(Q) * 1e9
loop_q = Q[:10_000]
loop_ns = best(lambda: [arm.fk(q) for q in loop_q], 3) / len(loop_q) * 1e9
out = subprocess.run([f"{build}/bench/kinegen_bench", "--benchmark_filter=^(fk|jacobian)/ta40/batch_",
                      "--benchmark_min_time=0.5", "--benchmark_color=false"], capture_output=True, text=True, check=True).stdout
out = re.sub(r"\x1b\[[0-9;]*m", "", out)
# Google Benchmark times one call of W configurations; items_per_second gives per configuration.
# The level the module uses: the CPU's, unless KINEGEN_ISA lowers it (kinegen --version).
levels = ["baseline", "avx2", "avx512"]
found = {m.group(1) for m in re.finditer(r"^(?:fk|jacobian)/ta40/batch_(\w+)", out, re.M)}
level = __import__("os").environ.get("KINEGEN_ISA") or max(found, key=levels.index)
rates = {m.group(1): float(m.group(2)) * {"k": 1e3, "M": 1e6, "G": 1e9}[m.group(3)]
         for m in re.finditer(rf"^(fk|jacobian)/ta40/batch_{level} .*?([\d.]+)([kMG])/s", out, re.M)}
cpp_fk_ns, cpp_jac_ns = 1e9 / rates["fk"], 1e9 / rates["jacobian"]
print(f"TA-40, 100 000 configurations, ns per configuration (C++ batch: one thread, {level} kernels)")
print(f"  Python arm.fk(Q, threads=1)        {batch_ns:8.1f}   C++ batch {cpp_fk_ns:6.1f}   ratio {batch_ns / cpp_fk_ns:5.2f}x")
print(f"  Python arm.jacobian(Q, threads=1)  {jacobian_ns:8.1f}   C++ batch {cpp_jac_ns:6.1f}   ratio {jacobian_ns / cpp_jac_ns:5.2f}x")
print(f"  Python arm.fk(Q), all {__import__('os').cpu_count()} cores      {threaded_ns:8.1f}")
print(f"  Python arm.jacobian(Q), all cores   {threaded_jacobian_ns:8.1f}")
print(f"  Python loop of arm.fk(q) {loop_ns:7.1f}   one-thread batch is {loop_ns / batch_ns:4.0f}x faster, "
      f"all-core batch {loop_ns / threaded_ns:4.0f}x")
