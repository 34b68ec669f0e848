// Loads a .glb with three.js's GLTFLoader (in Node, no browser), plays its first animation with
// an AnimationMixer and prints, at each requested time, the world position of every node and
// of every skinned mesh vertex, as one JSON object on stdout:
//   node tests/gltf/sample_pose.mjs FILE.glb T1 [T2 ...]
//   {"animation": NAME, "duration": D, "times": [...],
//    "nodes": [{"index": I, "name": NAME, "positions": [[x, y, z] per time]}],
//    "vertices": [[[x, y, z] per vertex] per time]}
// Node names are the file's own (three.js renames nodes to make them unique).
// Exits 1 when the file does not load or has no animation, 2 on a usage error.
import { readFile } from 'node:fs/promises';
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

// GLTFLoader was written for browsers; these are the globals it may touch.
globalThis.self ??= globalThis;
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, { lengthComputable: false, loaded: 0, total: 0 }, init);
  }
};

function parse(buffer) {
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

async function main() {
  const [file, ...timeArgs] = process.argv.slice(2);
  const times = timeArgs.map(Number);
  if (!file || times.length === 0 || times.some((t) => !Number.isFinite(t))) {
    console.error('usage: node sample_pose.mjs FILE.glb T1 [T2 ...]');
    return 2;
  }
  const bytes = await readFile(file);
  const gltf = await parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length));
  if (gltf.animations.length === 0) {
    console.error(`${file}: no animation`);
    return 1;
  }
  const json = gltf.parser.json;
  const nodes = [];
  const skinned = [];
  gltf.scene.traverse((object) => {
    const association = gltf.parser.associations.get(object);
    if (association && association.nodes !== undefined && !object.isSkinnedMesh) {
      const index = association.nodes;
      nodes.push({ index, name: json.nodes[index].name ?? '', object, positions: [] });
    }
    if (object.isSkinnedMesh) skinned.push(object);
  });
  nodes.sort((a, b) => a.index - b.index);

  const clip = gltf.animations[0];
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;  // hold the last key instead of wrapping to t = 0

  const vertices = [];
  const v = new Vector3();
  for (const t of times) {
    action.reset().play();  // a clamped action that finished stays paused: restart it each time
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    for (const n of nodes) n.positions.push(n.object.getWorldPosition(v).toArray());
    const at = [];
    for (const mesh of skinned) {
      mesh.skeleton.update();
      const count = mesh.geometry.attributes.position.count;
      for (let i = 0; i < count; ++i) {
        mesh.getVertexPosition(i, v);
        at.push(v.applyMatrix4(mesh.matrixWorld).toArray());
      }
    }
    vertices.push(at);
  }
  const out = {
    animation: clip.name,
    duration: clip.duration,
    times,
    nodes: nodes.map(({ index, name, positions }) => ({ index, name, positions })),
    vertices,
  };
  process.stdout.write(JSON.stringify(out) + '\n');
  return 0;
}

try {
  process.exitCode = await main();
} catch (e) {
  console.error(`${process.argv[2]}: ${e?.message ?? e}`);
  process.exitCode = 1;
}
