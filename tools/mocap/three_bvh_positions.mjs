// node three_bvh_positions.mjs FILE.bvh OUT.json FRAME...: reads FILE with three.js's BVHLoader (from npm: a BVH
// reader that is not ours) and writes each joint's world position at each FRAME (an index into the MOTION lines)
// as JSON: {"joints": [names in file order], "frames": {"FRAME": [[x, y, z], ...]}}. End Sites are left out.
// Exits 2 when three.js is not installed (tools/setup.sh installs it into build/npm).
import { readFileSync, writeFileSync } from 'fs';
import path from 'path';
import { fileURLToPath, pathToFileURL } from 'url';

const npm = process.env.KEYFRAMER_NPM || path.join(path.dirname(fileURLToPath(import.meta.url)), '../../build/npm');
let THREE, BVHLoader;
try {
  THREE = await import(pathToFileURL(path.join(npm, 'node_modules/three/build/three.module.js')).href);
  ({ BVHLoader } = await import(pathToFileURL(path.join(npm, 'node_modules/three/examples/jsm/loaders/BVHLoader.js')).href));
} catch (e) {
  console.error(`three_bvh_positions.mjs: three.js is not installed in ${npm}; run tools/setup.sh`);
  process.exit(2);
}

const [file, out, ...frames] = process.argv.slice(2);
const result = new BVHLoader().parse(readFileSync(file, 'utf8'));
const bones = result.skeleton.bones;
const tracks = new Map(result.clip.tracks.map((t) => [t.name, t]));
const joints = bones.filter((b) => b.name !== 'ENDSITE');
const positions = {};
for (const f of frames.map(Number)) {
  for (const bone of bones) {
    const p = tracks.get(`${bone.name}.position`);
    const q = tracks.get(`${bone.name}.quaternion`);
    if (p) bone.position.fromArray(p.values, 3 * f);
    if (q) bone.quaternion.fromArray(q.values, 4 * f);
  }
  bones[0].updateMatrixWorld(true);
  positions[f] = joints.map((b) => b.getWorldPosition(new THREE.Vector3()).toArray());
}
writeFileSync(out, JSON.stringify({ joints: joints.map((b) => b.name), frames: positions }));
