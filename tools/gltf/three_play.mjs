// node three_play.mjs FILE.glb [--clip NAME] STEP:POSE.json ...: plays FILE's first animation (or the one named
// NAME) in three.js (its GLTFLoader and AnimationMixer, from npm: an implementation that is not ours) at each
// STEP / 60 s, and checks every node that POSE.json (a one-keyframe Keyframer animation, as a script's `pose` line
// writes it) names against it: the translation within 1e-4, the rotation within 1e-4 up to sign. Nodes are found by
// their glTF names (three.js changes some characters of its objects' names, so not by those); a scene of your own
// has no "sky" and "ground" in its file, which are skipped there. Prints the largest differences; exits 1 when any
// is beyond, 2 when three.js is not installed (tools/setup.sh installs it into build/npm).
import { readFileSync } from 'fs';
import path from 'path';
import { fileURLToPath, pathToFileURL } from 'url';

const npm = process.env.KEYFRAMER_NPM || path.join(path.dirname(fileURLToPath(import.meta.url)), '../../build/npm');
let THREE, GLTFLoader;
try {
  THREE = await import(pathToFileURL(path.join(npm, 'node_modules/three/build/three.module.js')).href);
  ({ GLTFLoader } = await import(pathToFileURL(path.join(npm, 'node_modules/three/examples/jsm/loaders/GLTFLoader.js')).href));
} catch (e) {
  console.error(`three_play.mjs: three.js is not installed in ${npm}; run tools/setup.sh`);
  process.exit(2);
}

const args = process.argv.slice(2);
const file = args.shift();
let clip = null;
if (args[0] === '--clip') { args.shift(); clip = args.shift(); }
const checks = args;
const bytes = readFileSync(file);
// Node has no images to decode textures with: every texture is a blank one (the motion is what is checked).
const loader = new GLTFLoader();
loader.register(() => ({ name: 'keyframer_no_images', loadTexture: () => Promise.resolve(new THREE.Texture()) }));
const gltf = await new Promise((resolve, reject) =>
  loader.parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
const mixer = new THREE.AnimationMixer(gltf.scene);
const animation = clip === null ? gltf.animations[0] : gltf.animations.find((a) => a.name === clip);
if (!animation) { console.error(`${file}: no animation named ${clip}`); process.exit(1); }
mixer.clipAction(animation).play();
// glTF node name -> three.js object, through the loader's own record of which node made which object.
const byName = {};
for (const [object, index] of gltf.parser.associations) {
  if (!index || index.nodes === undefined || !(object instanceof THREE.Object3D)) continue;
  const name = gltf.parser.json.nodes[index.nodes].name;
  if (name !== undefined && !(name in byName)) byName[name] = object;
}

let worst = { t: 0, q: 0 }, failed = false;
for (const check of checks) {
  const [step, poseFile] = check.split(':');
  const pose = JSON.parse(readFileSync(poseFile, 'utf8'));
  mixer.setTime(Number(step) / 60);
  pose.nodes.forEach((name, i) => {
    const o = byName[name];
    if (!o && (name === 'sky' || name === 'ground') && !('robot1' in byName)) return;  // Keyframer's own
    if (!o) { console.error(`${file}: no node named ${name}`); failed = true; return; }
    const want = pose.keyframes[0].rbts[i];
    const p = o.position, q = o.quaternion;
    const dt = Math.max(Math.abs(p.x - want.t[0]), Math.abs(p.y - want.t[1]), Math.abs(p.z - want.t[2]));
    const [w, x, y, z] = want.q;
    const same = Math.max(Math.abs(q.w - w), Math.abs(q.x - x), Math.abs(q.y - y), Math.abs(q.z - z));
    const flip = Math.max(Math.abs(q.w + w), Math.abs(q.x + x), Math.abs(q.y + y), Math.abs(q.z + z));
    const dq = Math.min(same, flip);
    worst = { t: Math.max(worst.t, dt), q: Math.max(worst.q, dq) };
    if (dt > 1e-4 || dq > 1e-4) {
      console.error(`step ${step}: ${name} differs: translation by ${dt}, rotation by ${dq}`);
      failed = true;
    }
  });
}
console.log(`${file}: ${checks.length} steps checked in three.js r${THREE.REVISION}; largest differences: translation ${worst.t}, rotation ${worst.q}`);
process.exit(failed ? 1 : 0);
