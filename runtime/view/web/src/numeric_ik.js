// Inverse kinematics in the page, for a target typed or dragged there: damped
// least squares on the generated frames from several starts, as kinegen's
// numeric_ik does (the C++ solver, with closed forms, gives the solutions of
// --target; this one serves the page's own targets).
import * as THREE from "three";

// x, y, z, roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll), as in robot files) to a Matrix4.
export function rpyMatrix([x, y, z, roll, pitch, yaw]) {
  const m = new THREE.Matrix4().makeRotationFromEuler(new THREE.Euler(roll, pitch, yaw, "ZYX"));
  m.setPosition(x, y, z);
  return m;
}

export function poseOf(m) {
  const e = new THREE.Euler().setFromRotationMatrix(m, "ZYX");
  const p = new THREE.Vector3().setFromMatrixPosition(m);
  return [p.x, p.y, p.z, e.x, e.y, e.z];
}

// The 6-vector from the tool pose f (column-major array) to the target: position, then rotation (axis * angle).
function poseError(f, target) {
  const t = target.elements;
  const e = [t[12] - f[12], t[13] - f[13], t[14] - f[14]];
  // R_err = R_target * R_tool^T, as a rotation vector.
  const r = new THREE.Matrix4().set(f[0], f[4], f[8], 0, f[1], f[5], f[9], 0, f[2], f[6], f[10], 0, 0, 0, 0, 1);
  const rt = new THREE.Matrix4().extractRotation(target).multiply(r.transpose());
  const q = new THREE.Quaternion().setFromRotationMatrix(rt);
  if (q.w < 0) q.set(-q.x, -q.y, -q.z, -q.w);
  const s = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const angle = 2 * Math.atan2(s, q.w);
  const k = s > 1e-15 ? angle / s : 2;
  return e.concat([q.x * k, q.y * k, q.z * k]);
}

// Solves (J^T J + l I) dq = J^T e by Gaussian elimination (n x n, small).
function dampedStep(J, e, lambda) {
  const n = J[0].length;
  const A = Array.from({ length: n }, (_, i) => Array.from({ length: n + 1 }, (_, j) => {
    let s = 0;
    if (j < n) { for (let r = 0; r < 6; ++r) s += J[r][i] * J[r][j]; if (i === j) s += lambda; }
    else for (let r = 0; r < 6; ++r) s += J[r][i] * e[r];
    return s;
  }));
  for (let c = 0; c < n; ++c) {
    let p = c;
    for (let r = c + 1; r < n; ++r) if (Math.abs(A[r][c]) > Math.abs(A[p][c])) p = r;
    [A[c], A[p]] = [A[p], A[c]];
    for (let r = c + 1; r < n; ++r) {
      const k = A[r][c] / A[c][c];
      for (let j = c; j <= n; ++j) A[r][j] -= k * A[c][j];
    }
  }
  const x = new Array(n).fill(0);
  for (let r = n - 1; r >= 0; --r) {
    let s = A[r][n];
    for (let j = r + 1; j < n; ++j) s -= A[r][j] * x[j];
    x[r] = s / A[r][r];
  }
  return x;
}

function clampToLimits(q, robot) {
  return q.map((v, i) => Math.min(Math.max(v, robot.lower[i]), robot.upper[i]));
}

function norm(v, from, to) { let s = 0; for (let i = from; i < to; ++i) s += v[i] * v[i]; return Math.sqrt(s); }

function solveFrom(code, robot, target, start) {
  const n = robot.dof, tool = n + 1, scale = robot.reach > 0 ? robot.reach : 1;
  let q = clampToLimits(start, robot);
  for (let iteration = 0; iteration < 200; ++iteration) {
    const e = poseError(code.frames(q)[tool], target);
    for (let r = 0; r < 3; ++r) e[r] /= scale;
    if (norm(e, 0, 3) < 1e-11 && norm(e, 3, 6) < 1e-11) return q;
    const J = Array.from({ length: 6 }, () => new Array(n).fill(0));
    for (let j = 0; j < n; ++j) {
      const h = 1e-7 * (robot.jointTypes[j] === "prismatic" ? scale : 1);
      const qp = q.slice(), qm = q.slice();
      qp[j] += h; qm[j] -= h;
      const ep = poseError(code.frames(qp)[tool], target), em = poseError(code.frames(qm)[tool], target);
      for (let r = 0; r < 6; ++r) J[r][j] = -(ep[r] - em[r]) / (2 * h) / (r < 3 ? scale : 1);
    }
    const dq = dampedStep(J, e, 1e-8);
    q = clampToLimits(q.map((v, i) => v + dq[i]), robot);
  }
  return null;
}

// Distinct solutions from the current q and from 24 starts spread within the limits.
export function solveNumeric(code, robot, target, current) {
  let seed = 1;
  const random = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647; };
  const span = (i) => {
    const lo = Number.isFinite(robot.lower[i]) ? robot.lower[i] : -Math.PI;
    const hi = Number.isFinite(robot.upper[i]) ? robot.upper[i] : Math.PI;
    return [lo, hi];
  };
  const starts = [current];
  for (let k = 0; k < 24; ++k) starts.push(current.map((_, i) => { const [lo, hi] = span(i); return lo + (hi - lo) * random(); }));
  const found = [];
  for (const s of starts) {
    const q = solveFrom(code, robot, target, s);
    if (!q) continue;
    if (found.some((f) => f.q.every((v, i) => Math.abs(v - q[i]) < 1e-4))) continue;
    found.push({ q, withinLimits: true, singular: false });
  }
  return found;
}
