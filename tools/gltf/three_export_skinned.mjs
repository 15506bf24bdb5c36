// node three_export_skinned.mjs OUT.glb: a skinned glTF written by another program, three.js's GLTFExporter (npm,
// installed by tools/setup.sh): a tapered tube of 6 x 12 segments skinned to three bones "root" > "mid" > "tip"
// standing along +y (1 apart), weights blended across each joint, in a red standard material, with the mid bone
// turned 20 degrees about z at rest. tests/data/threejs_skinned.glb is what it wrote; tests/cli uses that file, so a
// test never needs this script (run it again after changing it, and commit the file).
import { writeFileSync } from 'fs';
import path from 'path';
import { fileURLToPath, pathToFileURL } from 'url';

const npm = process.env.KEYFRAMER_NPM || path.join(path.dirname(fileURLToPath(import.meta.url)), '../../build/npm');
const THREE = await import(pathToFileURL(path.join(npm, 'node_modules/three/build/three.module.js')).href);
const { GLTFExporter } = await import(
  pathToFileURL(path.join(npm, 'node_modules/three/examples/jsm/exporters/GLTFExporter.js')).href);

// Node has no FileReader: the exporter reads its Blobs through this one.
globalThis.FileReader = class {
  readAsArrayBuffer(blob) { blob.arrayBuffer().then((b) => { this.result = b; this.onloadend?.(); }); }
  readAsDataURL(blob) {
    blob.arrayBuffer().then((b) => {
      this.result = `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`;
      this.onloadend?.();
    });
  }
};

const height = 2, segments = 12;
const geometry = new THREE.CylinderGeometry(0.12, 0.2, height, 6, segments);
geometry.translate(0, height / 2, 0);  // from y = 0 to y = 2
const position = geometry.attributes.position;
const indices = [], weights = [];
for (let i = 0; i < position.count; ++i) {
  const y = position.getY(i);
  // Bone k spans y in [k, k + 1); within 0.25 of a joint the weight is shared.
  const k = Math.min(1, Math.floor(y));
  const f = y - k;
  if (f > 0.75 && k < 1) { const w = (f - 0.75) * 2; indices.push(k, k + 1, 0, 0); weights.push(1 - w, w, 0, 0); }
  else { indices.push(k === 1 && y >= 1.75 ? 2 : k, 0, 0, 0); weights.push(1, 0, 0, 0); }
}
geometry.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(indices, 4));
geometry.setAttribute('skinWeight', new THREE.Float32BufferAttribute(weights, 4));

const root = new THREE.Bone(); root.name = 'root';
const mid = new THREE.Bone(); mid.name = 'mid'; mid.position.y = 1;
const tip = new THREE.Bone(); tip.name = 'tip'; tip.position.y = 1;
root.add(mid); mid.add(tip);
const mesh = new THREE.SkinnedMesh(geometry, new THREE.MeshStandardMaterial({ color: 0xcc3322 }));
mesh.name = 'tube';
mesh.add(root);
mesh.bind(new THREE.Skeleton([root, mid, tip]));
mid.rotation.z = THREE.MathUtils.degToRad(20);  // posed after binding: the rest differs from the bind pose
const scene = new THREE.Scene();
scene.add(mesh);
scene.updateMatrixWorld(true);

const glb = await new Promise((resolve, reject) =>
  new GLTFExporter().parse(scene, resolve, reject, { binary: true }));
writeFileSync(process.argv[2], Buffer.from(glb));
console.log(`three_export_skinned.mjs: wrote ${process.argv[2]} (three.js r${THREE.REVISION})`);
