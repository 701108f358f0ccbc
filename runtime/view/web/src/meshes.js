// A URDF's visual meshes (STL, COLLADA), embedded in the page by kinegen view
// as base64, attached to their link frames of the shown arm. A mesh that does not
// parse is left out and said in the notes; the cylinders stay.
import * as THREE from "three";
import { STLLoader } from "three/addons/loaders/STLLoader.js";
import { ColladaLoader } from "three/addons/loaders/ColladaLoader.js";

// A COLLADA file may name texture images: the page loads none (no request leaves it).
const blank = "data:image/png;base64,iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAQAAAC1HAwCAAAAC0lEQVR42mNkYAAAAAYAAjCB0C8AAAAASUVORK5CYII=";
const manager = new THREE.LoadingManager();
manager.setURLModifier(() => blank);

function bytes(base64) {
  const text = atob(base64);
  const out = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) out[i] = text.charCodeAt(i);
  return out;
}

// Every vertex finite, and at least one triangle.
function checkGeometry(object) {
  let vertices = 0;
  object.traverse((o) => {
    const p = o.geometry && o.geometry.attributes.position;
    if (!p) return;
    for (let i = 0; i < p.array.length; ++i) if (!Number.isFinite(p.array[i])) throw new Error("a vertex is not a finite number");
    vertices += p.count;
  });
  if (vertices < 3) throw new Error("no triangle");
}

function parseFile(mesh) {
  if (mesh.format === "stl") {
    const geometry = new STLLoader(manager).parse(bytes(mesh.data).buffer);
    const object = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0xb8c0c8, metalness: 0.2, roughness: 0.55 }));
    checkGeometry(object);
    geometry.computeVertexNormals();  // an STL file's own normals are often zero or wrong
    return object;
  }
  const text = new TextDecoder().decode(bytes(mesh.data));
  const collada = new ColladaLoader(manager).parse(text, "");
  if (!collada || !collada.scene) throw new Error("no scene in the COLLADA file");
  // The vertices are in the link's frame, as URDF tools take them: the loader's
  // turn of a Z_UP file to three.js's Y-up is undone (the scene here is z-up).
  collada.scene.rotation.set(0, 0, 0);
  collada.scene.updateMatrix();
  collada.scene.traverse((o) => {
    if (!o.material) return;
    for (const m of Array.isArray(o.material) ? o.material : [o.material]) m.side = THREE.DoubleSide;
  });
  checkGeometry(collada.scene);
  return collada.scene;
}

// The loaders report a file they cannot read as a console error; those messages become the reason.
function parse(mesh) {
  const said = [], error = console.error;
  console.error = (...words) => said.push(words.join(" "));
  try {
    const object = parseFile(mesh);
    if (said.length) throw new Error(said.join("; "));
    return object;
  } finally {
    console.error = error;
  }
}

export function loadMeshes(meshes, armViews, notes) {
  const arm = armViews[armViews.length - 1];
  let shown = 0;
  for (const mesh of meshes) {
    let object;
    try {
      object = parse(mesh);
    } catch (e) {
      notes.push(`mesh ${mesh.name} could not be read (${e.message}); its link is drawn as a cylinder`);
      continue;
    }
    const holder = new THREE.Group();
    holder.matrixAutoUpdate = false;
    holder.userData.origin = new THREE.Matrix4().fromArray(mesh.origin)
      .multiply(new THREE.Matrix4().makeScale(...mesh.scale));
    holder.add(object);
    arm.group.add(holder);
    arm.meshes.push([mesh.frame, holder]);
    arm.meshed.add(mesh.frame);
    ++shown;
  }
  if (meshes.length) notes.push(`${shown} of the ${meshes.length} embedded meshes drawn`);
}
