// A tree robot's loop in the page (the report of `kinegen calibrate --loop`):
// every link of the tree placed from its joints (the origin in the parent
// link's frame, then the motion about the axis), the tree's joints drawn thin
// and grey, the loop's two ends (the camera on link A, the target on link B)
// as large labelled frames. The loop's way is the page's chain, drawn by the
// viewer at link A's pose (placement()). Data: scene JSON "tree"
// (runtime/view/src/scene_json.cpp).
import * as THREE from "three";

function motion(joint, value) {
  const axis = new THREE.Vector3(...joint.axis);
  if (joint.type === "revolute") return new THREE.Matrix4().makeRotationAxis(axis, value);
  if (joint.type === "prismatic") return new THREE.Matrix4().makeTranslation(axis.x * value, axis.y * value, axis.z * value);
  return new THREE.Matrix4();
}

// Every link's pose in the root's frame: the tree's joints at their values, the loop's at q.
export function linkPoses(tree, q) {
  const values = tree.joints.map((j) => j.value);
  tree.loopJoints.forEach((t, k) => { values[t] = q[k]; });
  const poses = new Array(tree.links.length).fill(null);
  const place = (link) => {
    if (poses[link]) return poses[link];
    const j = tree.links[link].parentJoint;
    if (j < 0) return (poses[link] = new THREE.Matrix4());
    const joint = tree.joints[j];
    poses[link] = place(joint.parent).clone().multiply(new THREE.Matrix4().fromArray(joint.origin)).multiply(motion(joint, values[j]));
    return poses[link];
  };
  tree.links.forEach((_, i) => place(i));
  return poses;
}

function label(text, height) {
  const canvas = document.createElement("canvas");
  const g = canvas.getContext("2d");
  g.font = "bold 40px sans-serif";
  canvas.width = Math.ceil(g.measureText(text).width) + 16;
  canvas.height = 56;
  g.font = "bold 40px sans-serif";
  g.fillStyle = "rgba(255,255,255,0.85)";
  g.fillRect(0, 0, canvas.width, canvas.height);
  g.fillStyle = "#1d2329";
  g.fillText(text, 8, 42);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
  sprite.scale.set((height * canvas.width) / canvas.height, height, 1);
  return sprite;
}

export class TreeView {
  // frameAxes(length, opacity), cylinderBetween(mesh, a, b): the viewer's own drawing helpers.
  constructor(scene, tree, size, helpers) {
    this.tree = tree;
    this.helpers = helpers;
    this.group = new THREE.Group();
    this.group.name = "tree";
    scene.add(this.group);
    const radius = size * 0.008;
    const material = new THREE.MeshStandardMaterial({ color: 0xaab2bb, metalness: 0.1, roughness: 0.7 });
    const cylinder = new THREE.CylinderGeometry(radius, radius, 1, 10);
    const dot = new THREE.SphereGeometry(radius * 1.6, 10, 8);
    this.bones = tree.joints.map(() => { const m = new THREE.Mesh(cylinder, material); this.group.add(m); return m; });
    this.dots = tree.links.map(() => { const s = new THREE.Mesh(dot, material); this.group.add(s); return s; });
    this.ends = [[tree.a, "camera (A): " + tree.links[tree.a].name], [tree.b, "target (B): " + tree.links[tree.b].name]].map(([link, text]) => {
      const axes = helpers.frameAxes(size * 0.16, 1);
      axes.matrixAutoUpdate = false;
      const sprite = label(text, size * 0.035);
      this.group.add(axes, sprite);
      return { link, axes, sprite };
    });
  }

  // Places the tree at the loop's joint values q; returns every link's pose.
  set(q) {
    const poses = linkPoses(this.tree, q);
    const at = (m) => new THREE.Vector3().setFromMatrixPosition(m);
    this.tree.joints.forEach((j, i) => this.helpers.cylinderBetween(this.bones[i], at(poses[j.parent]), at(poses[j.child])));
    poses.forEach((p, i) => this.dots[i].position.copy(at(p)));
    for (const e of this.ends) {
      e.axes.matrix.copy(poses[e.link]);
      e.sprite.position.copy(at(poses[e.link])).add(new THREE.Vector3(0, 0, e.sprite.scale.y * 1.2));
    }
    this.poses = poses;
    return poses;
  }

  // Where the loop's chain (link B in link A's frame) is drawn: link A's pose.
  placement() { return this.poses[this.tree.a]; }
}
