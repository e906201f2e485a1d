// Plays a glTF file's first clip in three.js (npm package three, pinned by make deps) and prints
// every bone's world position at the given times after the clip's first key (Polyp's clock starts
// there), as three.js computes them, with the bind position of each (from the skin's inverse bind
// matrices), every 5th vertex skinned in the world, the model's size and the first key's time:
//   node three_pose.mjs FILE.gltf|FILE.glb T1,T2,...
//   -> {"size": S, "start": T0, "bones": [{"name": N, "node": I, "bind": [x,y,z], "at": [[x,y,z], ...]}, ...],
//       "vertices": [{"rest": [x,y,z], "at": [[x,y,z], ...]}, ...]}
// Buffers beside the file are read from its folder; textures are not decoded (no DOM here).
// Compressed files are decoded as in a browser: meshopt by three.js's MeshoptDecoder, Draco by
// three.js's draco_decoder.js (in this thread: node has no web workers for DRACOLoader).
// Exit status: 0 when printed, 2 when three.js is missing or could not load the file.
import fs from 'fs';
import {createRequire} from 'module';
import path from 'path';

const modules = process.env.POLYP_NODE_MODULES || path.resolve('build/npm/node_modules');
let THREE, GLTFLoader, GLTFParser, MeshoptDecoder, DracoDecoderModule;
try {
  THREE = await import(path.join(modules, 'three/build/three.module.js'));
  ({GLTFLoader} = await import(path.join(modules, 'three/examples/jsm/loaders/GLTFLoader.js')));
  ({MeshoptDecoder} = await import(path.join(modules, 'three/examples/jsm/libs/meshopt_decoder.module.js')));
  // An emscripten script, not a module: evaluated for the factory it defines.
  const draco = fs.readFileSync(path.join(modules, 'three/examples/jsm/libs/draco/draco_decoder.js'), 'utf8');
  const decoder = path.join(modules, 'three/examples/jsm/libs/draco/draco_decoder.js');
  DracoDecoderModule = new Function('module', 'exports', 'require', '__dirname', '__filename',
                                    draco + '\nreturn DracoDecoderModule;')(
      undefined, undefined, createRequire(decoder), path.dirname(decoder), decoder);
} catch (e) {
  console.error('three is not installed (make deps installs it into build/npm): ' + e.message);
  process.exit(2);
}

// three.js's file loader reports progress with the browser's ProgressEvent.
globalThis.ProgressEvent ??= class extends Event {
  constructor(type, init = {}) {
    super(type);
    Object.assign(this, init);
  }
};

const [file, timeList] = process.argv.slice(2);
const times = (timeList || '0').split(',').map(Number);
const folder = path.dirname(path.resolve(file));

const manager = new THREE.LoadingManager();
// Relative URIs (buffers beside the file) become data URIs of the file's bytes: node's fetch
// reads no file:// addresses.
manager.setURLModifier((url) => {
  if (url.startsWith('data:')) return url;
  const bytes = fs.readFileSync(path.join(folder, decodeURIComponent(url)));
  return 'data:application/octet-stream;base64,' + bytes.toString('base64');
});
/// DRACOLoader's decoding (its worker's), done in this thread with three.js's own decoder.
class NodeDracoLoader {
  preload() {
    return this;
  }
  async decodeDracoFile(buffer, callback, attributeIDs, attributeTypes, colorSpace, onError = () => {}) {
    try {
      this.draco ??= await DracoDecoderModule();
      const draco = this.draco;
      const decoder = new draco.Decoder();
      const array = new Int8Array(buffer);
      const mesh = new draco.Mesh();
      const status = decoder.DecodeArrayToMesh(array, array.byteLength, mesh);
      if (!status.ok() || mesh.ptr === 0) throw new Error('Draco decoding failed: ' + status.error_msg());
      const geometry = new THREE.BufferGeometry();
      const indices = mesh.num_faces() * 3;
      let ptr = draco._malloc(indices * 4);
      decoder.GetTrianglesUInt32Array(mesh, indices * 4, ptr);
      geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(draco.HEAPF32.buffer, ptr, indices).slice(), 1));
      draco._free(ptr);
      const types = {Float32Array: draco.DT_FLOAT32, Int8Array: draco.DT_INT8, Int16Array: draco.DT_INT16,
                     Int32Array: draco.DT_INT32, Uint8Array: draco.DT_UINT8, Uint16Array: draco.DT_UINT16,
                     Uint32Array: draco.DT_UINT32};
      for (const name in attributeIDs) {
        const Type = globalThis[attributeTypes[name]];
        const attribute = decoder.GetAttributeByUniqueId(mesh, attributeIDs[name]);
        const values = mesh.num_points() * attribute.num_components();
        ptr = draco._malloc(values * Type.BYTES_PER_ELEMENT);
        decoder.GetAttributeDataArrayForAllPoints(mesh, attribute, types[attributeTypes[name]],
                                                  values * Type.BYTES_PER_ELEMENT, ptr);
        const data = new Type(draco.HEAPF32.buffer, ptr, values).slice();
        draco._free(ptr);
        geometry.setAttribute(name, new THREE.BufferAttribute(data, attribute.num_components()));
      }
      draco.destroy(mesh);
      draco.destroy(decoder);
      callback(geometry);
    } catch (e) {
      onError(e);
    }
  }
}

const loader = new GLTFLoader(manager);
loader.setMeshoptDecoder(MeshoptDecoder);
loader.setDRACOLoader(new NodeDracoLoader());
// No images in node: every texture is an empty one, named by its index, so a material says
// which texture it would show (poses do not depend on them).
loader.register((parser) => {
  parser.loadTexture = (index) => Promise.resolve(Object.assign(new THREE.Texture(), {name: `texture_${index}`}));
  return {name: 'polyp_no_textures'};
});

const bytes = fs.readFileSync(file);
const data = file.endsWith('.glb') ? bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length)
                                   : bytes.toString('utf8');
loader.parse(data, '', (gltf) => {
  const root = gltf.scene;
  const clip = gltf.animations[0];
  const mixer = new THREE.AnimationMixer(root);
  if (clip) mixer.clipAction(clip).play();
  const bones = [];
  const seen = new Set();
  const meshes = [];
  root.updateMatrixWorld(true);
  root.traverse((o) => {
    if (!o.isSkinnedMesh) return;
    meshes.push(o);
    o.skeleton.bones.forEach((b, i) => {
      if (seen.has(b)) return;
      seen.add(b);
      const bind = new THREE.Matrix4().copy(o.skeleton.boneInverses[i]).invert();
      // The bind frame in world space: three.js skins in the mesh's bind space (its bindMatrix).
      bind.premultiply(o.bindMatrix);
      const node = gltf.parser.associations.get(b)?.nodes;
      const name = node === undefined ? b.name : gltf.parser.json.nodes[node].name;
      bones.push({bone: b, name, node, bind: new THREE.Vector3().setFromMatrixPosition(bind).toArray(), at: []});
    });
  });
  const start = clip ? Math.min(...clip.tracks.map((k) => k.times[0])) : 0;
  // Every 5th vertex of each skinned mesh: its position as stored, and skinned in the world.
  const vertices = [];
  for (const o of meshes) {
    const position = o.geometry.attributes.position;
    // Its texture coordinates as the material's base-colour map reads them (KHR_texture_transform
    // applied), and which texture that map is.
    const uv = o.geometry.attributes.uv;
    const map = o.material && o.material.map;
    if (map) map.updateMatrix();
    // The vertices its triangles use (primitives may share one vertex buffer), every 5th.
    const index = o.geometry.index;
    const used = index ? [...new Set(index.array)].sort((a, b) => a - b) : [...Array(position.count).keys()];
    for (let k = 0; k < used.length; k += 5) {
      const i = used[k];
      const st = uv ? new THREE.Vector2(uv.getX(i), uv.getY(i)) : null;
      if (st && map) st.applyMatrix3(map.matrix);
      vertices.push({mesh: o, index: i, rest: new THREE.Vector3().fromBufferAttribute(position, i).toArray(), at: [],
                     uv: st ? st.toArray() : null, map: map ? map.name : null});
    }
  }
  for (const t of times) {
    mixer.setTime(start + t);
    root.updateMatrixWorld(true);
    for (const b of bones) b.at.push(new THREE.Vector3().setFromMatrixPosition(b.bone.matrixWorld).toArray());
    for (const v of vertices) {
      v.mesh.skeleton.update();
      const p = v.mesh.getVertexPosition(v.index, new THREE.Vector3()).applyMatrix4(v.mesh.matrixWorld);
      v.at.push(p.toArray());
    }
  }
  const box = new THREE.Box3().setFromObject(root);
  const size = box.getSize(new THREE.Vector3()).length();
  console.log(JSON.stringify({size, start, bones: bones.map(({name, node, bind, at}) => ({name, node, bind, at})),
                                vertices: vertices.map(({rest, at, uv, map}) => ({rest, at, uv, map}))}));
}, (error) => {
  console.error('three.js could not load ' + file + ': ' + error);
  process.exit(2);
});
