// The page of `kinegen view`: the chain drawn from the generated JavaScript
// frames (window.kinegenArms, one per arm: nominal, calibrated), with sliders,
// the DH table or the URDF joint origins, every IK solution as a ghost arm, and
// a calibration's measurements with their residual arrows; for a loop through a
// tree robot, the whole tree (tree.js) with the loop's way as the chain, placed
// at link A (the camera), its measurements in A's frame. Its data is the JSON
// in <script id="kinegen-view-data"> (runtime/view/src/page.cpp). Bundled with
// three.js into one script at build time: the page makes no request.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { TransformControls } from "three/addons/controls/TransformControls.js";
import { buildPanels } from "./panels.js";
import { loadMeshes } from "./meshes.js";
import { solveNumeric, poseOf, rpyMatrix } from "./numeric_ik.js";
import { TreeView } from "./tree.js";

const data = JSON.parse(document.getElementById("kinegen-view-data").textContent);
const arms = window.kinegenArms;
// Joint names, types and limits (Infinity for an unlimited joint) as the generated code gives them.
data.robot = { ...arms[0].robot, ...data.robot };
const dof = data.robot.dof;
const reach = data.robot.reach;
const size = reach > 0 ? reach : 1;

// --- scene ------------------------------------------------------------------
const canvasHolder = document.getElementById("scene");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
canvasHolder.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f5f7);
const camera = new THREE.PerspectiveCamera(45, 1, size / 1000, size * 100);
camera.up.set(0, 0, 1);  // robots stand on z
camera.position.set(1.6 * size, -1.9 * size, 1.2 * size);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 0.35 * size);
scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2 * size, -1 * size, 3 * size);
scene.add(sun);
const grid = new THREE.GridHelper(4 * size, 20, 0x9aa3ad, 0xd5d9de);
grid.rotation.x = Math.PI / 2;
scene.add(grid);

function resize() {
  const w = canvasHolder.clientWidth, h = canvasHolder.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
}
window.addEventListener("resize", resize);

// --- drawing one arm ----------------------------------------------------------
const linkRadius = size * 0.018;
const axisLength = size * 0.09;
const unitY = new THREE.Vector3(0, 1, 0);

function matrixOf(array) { return new THREE.Matrix4().fromArray(array); }
function originOf(m) { return new THREE.Vector3().setFromMatrixPosition(m); }

function frameAxes(length, opacity) {
  const group = new THREE.Group();
  const colours = [0xd62728, 0x2ca02c, 0x1f77b4];
  for (let a = 0; a < 3; ++a) {
    const direction = new THREE.Vector3(a === 0 ? 1 : 0, a === 1 ? 1 : 0, a === 2 ? 1 : 0);
    const arrow = new THREE.ArrowHelper(direction, new THREE.Vector3(), length, colours[a], length * 0.25, length * 0.12);
    for (const m of [arrow.line.material, arrow.cone.material]) { m.transparent = opacity < 1; m.opacity = opacity; }
    group.add(arrow);
  }
  return group;
}

function cylinderBetween(mesh, a, b) {
  const d = new THREE.Vector3().subVectors(b, a);
  const length = d.length();
  mesh.visible = length > 1e-9 * size;
  if (!mesh.visible) return;
  mesh.position.copy(a).addScaledVector(d, 0.5);
  mesh.quaternion.setFromUnitVectors(unitY, d.clone().normalize());
  mesh.scale.set(1, length, 1);
}

class ArmView {
  constructor(index, style) {
    this.index = index;
    this.code = arms[index];
    this.info = data.arms[index];
    this.group = new THREE.Group();
    this.group.name = this.info.role;
    scene.add(this.group);
    const material = new THREE.MeshStandardMaterial({
      color: style.colour, metalness: 0.1, roughness: 0.6, transparent: style.opacity < 1, opacity: style.opacity,
      depthWrite: style.opacity >= 1,
    });
    const joint = new THREE.MeshStandardMaterial({ color: style.joint, transparent: style.opacity < 1, opacity: style.opacity });
    const cylinder = new THREE.CylinderGeometry(linkRadius, linkRadius, 1, 16);
    this.links = [];
    for (let k = 0; k <= dof; ++k) {  // T_k to T_k+1, the last to the tool
      const m = new THREE.Mesh(cylinder, material);
      this.links.push(m);
      this.group.add(m);
    }
    this.spheres = [];
    for (let k = 0; k < dof + 2; ++k) {
      const s = new THREE.Mesh(new THREE.SphereGeometry(linkRadius * (k === dof + 1 ? 1.3 : 1.5), 16, 12), joint);
      s.userData = { arm: index, frame: k };
      this.spheres.push(s);
      this.group.add(s);
    }
    this.axes = [];
    for (let k = 0; k < dof + 1; ++k) {
      const a = frameAxes(axisLength, style.opacity);
      a.matrixAutoUpdate = false;
      this.axes.push(a);
      this.group.add(a);
    }
    this.tool = frameAxes(axisLength * 1.6, style.opacity);
    this.tool.matrixAutoUpdate = false;
    this.group.add(this.tool);
    this.jointArrows = [];
    for (let i = 0; i < dof; ++i) {
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), axisLength * 1.8, 0xff8c00,
                                          axisLength * 0.4, axisLength * 0.2);
      this.jointArrows.push(arrow);
      this.group.add(arrow);
    }
    this.meshes = [];  // [frame, object] from the URDF's visuals
    this.meshed = new Set();  // the links a mesh draws: their cylinders are hidden unless asked for
    this.allCylinders = false;
  }

  // Places everything at q; returns the frames (Matrix4 T_0 .. T_n, tool).
  set(q) {
    const f = this.code.frames(q).map(matrixOf);
    this.frames = f;
    for (let k = 0; k <= dof; ++k) {
      cylinderBetween(this.links[k], originOf(f[k]), originOf(f[k + 1]));
      if (this.meshed.has(k) && !this.allCylinders) this.links[k].visible = false;
    }
    for (let k = 0; k < dof + 2; ++k) this.spheres[k].position.copy(originOf(f[k]));
    for (let k = 0; k <= dof; ++k) this.axes[k].matrix.copy(f[k]);
    this.tool.matrix.copy(f[dof + 1]);
    for (let i = 0; i < dof; ++i) {
      // Joint i turns about its axis fixed in T_i-1 * before_i.
      const j = f[i].clone().multiply(matrixOf(this.info.joints[i].before));
      const axis = new THREE.Vector3(...this.info.joints[i].axis).transformDirection(j);
      this.jointArrows[i].position.copy(originOf(j));
      this.jointArrows[i].setDirection(axis);
    }
    for (const [frame, object] of this.meshes) {
      object.matrix.copy(f[frame]).multiply(object.userData.origin);
    }
    return f;
  }
}

const armViews = data.arms.map((a, i) => new ArmView(i, a.role === "calibrated"
  ? { colour: 0x3b7dd8, joint: 0x1d4f91, opacity: 1 }
  : data.arms.length > 1 ? { colour: 0x9099a3, joint: 0x5c6670, opacity: 0.45 } : { colour: 0x3b7dd8, joint: 0x1d4f91, opacity: 1 }));
const main = armViews[armViews.length - 1];  // the calibrated arm when there is one
const treeView = data.tree ? new TreeView(scene, data.tree, size, { frameAxes, cylinderBetween }) : null;
if (treeView) for (const a of armViews) a.group.matrixAutoUpdate = false;
const notes = data.notes.slice();
loadMeshes(data.meshes || [], armViews, notes);

// --- IK ghosts, target, measurements ---------------------------------------------
const ghosts = new THREE.Group();
scene.add(ghosts);
let solutions = data.solutions.map((s) => ({ ...s, source: "kinegen ik" }));
let selected = solutions.findIndex((s) => s.chosen);
let solved = !!data.target;  // a target was solved (by kinegen ik or in the page)

function ghostArm(q, colour) {
  const g = new THREE.Group();
  const f = main.code.frames(q).map(matrixOf);
  const material = new THREE.MeshStandardMaterial({ color: colour, transparent: true, opacity: 0.28, depthWrite: false });
  const cylinder = new THREE.CylinderGeometry(linkRadius * 0.8, linkRadius * 0.8, 1, 12);
  for (let k = 0; k <= dof; ++k) {
    const m = new THREE.Mesh(cylinder, material);
    cylinderBetween(m, originOf(f[k]), originOf(f[k + 1]));
    g.add(m);
  }
  return g;
}

function drawGhosts() {
  ghosts.clear();
  solutions.forEach((s, i) => {
    const colour = i === selected ? 0x2ca02c : !s.withinLimits ? 0xd62728 : s.singular ? 0xff8c00 : 0x7f7fff;
    ghosts.add(ghostArm(s.q, colour));
  });
}

const targetMarker = frameAxes(axisLength * 1.3, 1);
targetMarker.visible = false;
scene.add(targetMarker);
const targetHandle = new THREE.Object3D();
scene.add(targetHandle);
let targetPose = data.target ? matrixOf(data.target.pose) : null;

function showTarget() {
  targetMarker.visible = !!targetPose;
  if (!targetPose) return;
  targetMarker.position.setFromMatrixPosition(targetPose);
  targetMarker.quaternion.setFromRotationMatrix(targetPose);
  targetHandle.position.copy(targetMarker.position);
  targetHandle.quaternion.copy(targetMarker.quaternion);
}

const measurementGroup = new THREE.Group();  // in the chain's base frame (a loop's: link A's)
measurementGroup.matrixAutoUpdate = !treeView;
scene.add(measurementGroup);
let residualScale = data.measurements ? data.measurements.suggestedScale.calibrated : 1;

function errorColour(e, worst) {
  const t = Math.min(1, e / Math.max(worst, 1e-300));
  return new THREE.Color().setHSL((1 - t) * 0.33, 0.85, 0.45);  // green (small) to red (the largest)
}

function drawMeasurements(which) {
  measurementGroup.clear();
  const m = data.measurements;
  if (!m) return;
  const worst = m.points.reduce((w, p) => Math.max(w, p.errors[which]), 0);
  const dot = new THREE.SphereGeometry(linkRadius * 0.6, 10, 8);
  for (const p of m.points) {
    const measured = new THREE.Vector3(...p.measured);
    const s = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: 0x222222 }));
    s.position.copy(measured);
    measurementGroup.add(s);
    if (!p[which]) continue;
    const predicted = new THREE.Vector3(...p[which]);
    const d = new THREE.Vector3().subVectors(measured, predicted);
    const e = d.length();
    if (e === 0) continue;
    const arrow = new THREE.ArrowHelper(d.clone().normalize(), predicted, e * residualScale, errorColour(e, worst),
                                        Math.min(e * residualScale * 0.3, size * 0.02), Math.min(e * residualScale * 0.15, size * 0.01));
    measurementGroup.add(arrow);
  }
}

// --- state, panels, hooks -------------------------------------------------------
let q = data.q.slice();
function setJoints(values) {
  if (!Array.isArray(values) || values.length !== dof || values.some((v) => !Number.isFinite(v))) {
    throw new Error(`setJoints: expected ${dof} finite joint values, given ${JSON.stringify(values)}`);
  }
  q = values.slice();
  for (const a of armViews) a.set(q);
  if (treeView) {
    treeView.set(q);
    for (const g of [...armViews.map((a) => a.group), measurementGroup]) g.matrix.copy(treeView.placement());
  }
  panels.showJoints(q);
}

function solveTarget(pose) {
  targetPose = pose;
  showTarget();
  solutions = solveNumeric(main.code, data.robot, pose, q).map((s) => ({ ...s, source: "page (numeric)" }));
  selected = solutions.length ? 0 : -1;
  drawGhosts();
  solved = true;
  panels.showSolutions(solutions, selected, solved);
  if (selected >= 0) setJoints(solutions[selected].q);
}

const panels = buildPanels(data, {
  setJoints,
  joints: () => q.slice(),
  frameAxes: (on) => { for (const a of armViews) for (const x of a.axes) x.visible = on; },
  jointAxes: (on) => { for (const a of armViews) for (const x of a.jointArrows) x.visible = on; },
  showArm: (index, on) => { armViews[index].group.visible = on; },
  cylinders: (on) => { for (const a of armViews) { a.allCylinders = on; a.set(q); } },
  showGhosts: (on) => { ghosts.visible = on; },
  residuals: (which, scale) => { residualScale = scale; drawMeasurements(which); },
  selectSolution: (i) => { selected = i; drawGhosts(); panels.showSolutions(solutions, selected, solved); setJoints(solutions[i].q); },
  solveTarget: (xyzrpy) => solveTarget(rpyMatrix(xyzrpy)),
  highlightFrame: (k) => highlight(k),
});

// Hovering a frame's sphere highlights its table row; hovering a row highlights the frame.
const raycaster = new THREE.Raycaster();
const pointer = new THREE.Vector2();
let highlighted = -1;
function highlight(k) {
  if (k === highlighted) return;
  if (highlighted >= 0) main.spheres[highlighted].scale.setScalar(1);
  highlighted = k;
  if (k >= 0) main.spheres[k].scale.setScalar(1.8);
  panels.highlightRow(k);
}
renderer.domElement.addEventListener("pointermove", (event) => {
  const r = renderer.domElement.getBoundingClientRect();
  pointer.set(((event.clientX - r.left) / r.width) * 2 - 1, -((event.clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  const hit = main.group.visible ? raycaster.intersectObjects(main.spheres, false)[0] : undefined;
  highlight(hit ? hit.object.userData.frame : -1);
});

// The target can be dragged: its new pose is solved in the page (numeric).
const drag = new TransformControls(camera, renderer.domElement);
drag.setSize(0.8);
drag.addEventListener("dragging-changed", (event) => {
  controls.enabled = !event.value;
  if (!event.value && targetPose) {
    targetHandle.updateMatrix();
    solveTarget(targetHandle.matrix.clone());
    panels.showTarget(poseOf(targetPose));
  }
});
if (targetPose) { drag.attach(targetHandle); scene.add(drag.getHelper()); }

// The camera looks at the arm, the target and the measured points from a distance that shows them all.
function fitCamera() {
  const box = new THREE.Box3();
  scene.updateMatrixWorld(true);
  for (const a of armViews) for (const s of a.spheres) box.expandByPoint(s.getWorldPosition(new THREE.Vector3()));
  for (const s of treeView ? treeView.dots : []) box.expandByPoint(s.position);
  if (targetPose) box.expandByPoint(new THREE.Vector3().setFromMatrixPosition(targetPose));
  const measuredFrame = treeView ? treeView.placement() : new THREE.Matrix4();
  for (const p of data.measurements ? data.measurements.points : []) box.expandByPoint(new THREE.Vector3(...p.measured).applyMatrix4(measuredFrame));
  const centre = box.getCenter(new THREE.Vector3());
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.2 * size);
  const distance = (1.15 * radius) / Math.sin((camera.fov * Math.PI) / 360);
  controls.target.copy(centre);
  camera.position.copy(centre).add(new THREE.Vector3(0.55, -0.7, 0.45).normalize().multiplyScalar(distance));
  camera.near = distance / 1000;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
}

resize();
setJoints(q);
fitCamera();
showTarget();
drawGhosts();
drawMeasurements("calibrated");
panels.showSolutions(solutions, selected, solved);
panels.showNotes(notes);
function frame() {
  controls.update();
  renderer.render(scene, camera);
  requestAnimationFrame(frame);
}
frame();

window.kinegenView = {
  dof,
  setJoints,
  // The tool pose of the shown arm (the calibrated one when there is one), lengths in the file's unit.
  toolPose: () => {
    const m = main.code.frames(q)[dof + 1];
    return { position: [m[12], m[13], m[14]], rotation: [[m[0], m[4], m[8]], [m[1], m[5], m[9]], [m[2], m[6], m[10]]] };
  },
  frames: () => main.code.frames(q).map((m) => Array.from(m)),
  solutions: () => solutions.map((s) => ({ q: s.q.slice(), withinLimits: s.withinLimits, singular: s.singular, source: s.source })),
  arms: () => data.arms.map((a) => a.role),
  render: () => renderer.render(scene, camera),
  notes: () => notes.slice(),
  meshes: () => main.meshes.length,
  // A loop through a tree: its links, each one's pose (root frame, column-major), and link B in link A's
  // frame from the tree's own placement (the page's tool pose comes from the loop's generated chain).
  tree: () => (data.tree ? { links: data.tree.links.length, joints: data.tree.joints.length, a: data.tree.a, b: data.tree.b } : null),
  linkPoses: () => (treeView ? treeView.poses.map((m) => Array.from(m.elements)) : null),
  loopFromTree: () => {
    if (!treeView) return null;
    const m = treeView.placement().clone().invert().multiply(treeView.poses[data.tree.b]).elements;
    return { position: [m[12], m[13], m[14]], rotation: [[m[0], m[4], m[8]], [m[1], m[5], m[9]], [m[2], m[6], m[10]]] };
  },
};
