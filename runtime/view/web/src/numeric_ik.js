// Inverse kinematics in the page, for a target typed or dragged there: damped
// least squares on the generated frames from several starts, as kinegen's
// numeric_ik does (the C++ solver, with closed forms, gives the solutions of
// --target; this one serves the page's own targets). An arm with fewer than six
// joints is solved for the position only. The work is bounded (about 2 x 10^5
// frame evaluations of a 6-joint arm) so that a solve keeps the page responsive.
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
  const n = J[0].length, rows = J.length;
  const A = Array.from({ length: n }, (_, i) => Array.from({ length: n + 1 }, (_, j) => {
    let s = 0;
    if (j < n) { for (let r = 0; r < rows; ++r) s += J[r][i] * J[r][j]; if (i === j) s += lambda; }
    else for (let r = 0; r < rows; ++r) s += J[r][i] * e[r];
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

// Rows of the error that are solved: the position, and the rotation for arms of six or more joints.
function rowsOf(robot) { return robot.dof >= 6 ? 6 : 3; }

// Whether J J^T (rows x rows) is near singular: its smallest pivot against its largest.
function nearSingular(J, rows) {
  const A = Array.from({ length: rows }, (_, i) => Array.from({ length: rows }, (_, j) => J[i].reduce((s, v, k) => s + v * J[j][k], 0)));
  let smallest = Infinity, largest = 0;
  for (let c = 0; c < rows; ++c) {
    let p = c;
    for (let r = c + 1; r < rows; ++r) if (Math.abs(A[r][c]) > Math.abs(A[p][c])) p = r;
    [A[c], A[p]] = [A[p], A[c]];
    smallest = Math.min(smallest, Math.abs(A[c][c]));
    largest = Math.max(largest, Math.abs(A[c][c]));
    for (let r = c + 1; r < rows; ++r) {
      const k = A[r][c] / A[c][c];
      for (let j = c; j < rows; ++j) A[r][j] -= k * A[c][j];
    }
  }
  return !(smallest > 1e-10 * largest);
}

function solveFrom(code, robot, target, start, iterations) {
  const n = robot.dof, tool = n + 1, scale = robot.reach > 0 ? robot.reach : 1, rows = rowsOf(robot);
  let q = clampToLimits(start, robot);
  for (let iteration = 0; iteration < iterations; ++iteration) {
    const e = poseError(code.frames(q)[tool], target).slice(0, rows);
    for (let r = 0; r < 3; ++r) e[r] /= scale;
    const J = Array.from({ length: rows }, () => new Array(n).fill(0));
    for (let j = 0; j < n; ++j) {
      const h = 1e-7 * (robot.jointTypes[j] === "prismatic" ? scale : 1);
      const qp = q.slice(), qm = q.slice();
      qp[j] += h; qm[j] -= h;
      const ep = poseError(code.frames(qp)[tool], target), em = poseError(code.frames(qm)[tool], target);
      for (let r = 0; r < rows; ++r) J[r][j] = -(ep[r] - em[r]) / (2 * h) / (r < 3 ? scale : 1);
    }
    if (norm(e, 0, 3) < 1e-11 && norm(e, 3, rows) < 1e-11) return { q, singular: nearSingular(J, rows) };
    const dq = dampedStep(J, e, 1e-8);
    q = clampToLimits(q.map((v, i) => v + dq[i]), robot);
  }
  return null;
}

// Distinct solutions from the current q and from up to 24 starts spread within the limits.
export function solveNumeric(code, robot, target, current) {
  let seed = 1;
  const random = () => { seed = (seed * 16807) % 2147483647; return seed / 2147483647; };
  const span = (i) => {
    const lo = Number.isFinite(robot.lower[i]) ? robot.lower[i] : -Math.PI;
    const hi = Number.isFinite(robot.upper[i]) ? robot.upper[i] : Math.PI;
    return [lo, hi];
  };
  // One iteration costs 2n + 1 frame evaluations of n joints: about n^2 of work.
  const iterations = 100, starts = Math.max(2, Math.min(24, Math.floor(24 * 36 / (robot.dof * robot.dof))));
  const seeds = [current];
  for (let k = 1; k < starts; ++k) seeds.push(current.map((_, i) => { const [lo, hi] = span(i); return lo + (hi - lo) * random(); }));
  const found = [];
  for (const s of seeds) {
    const solution = solveFrom(code, robot, target, s, iterations);
    if (!solution) continue;
    if (found.some((f) => f.q.every((v, i) => Math.abs(v - solution.q[i]) < 1e-4))) continue;
    // Steps are clamped to the limits, so every solution is within them.
    found.push({ q: solution.q, withinLimits: true, singular: solution.singular, positionOnly: rowsOf(robot) === 3 });
  }
  return found;
}
