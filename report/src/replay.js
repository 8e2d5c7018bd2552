// The 3D replay of replay.json (docs/report.md) with three.js: bodies, plane, path, task-frame
// axes and the contact force as an arrow ending at the centre of pressure. World is z-up.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const DEFAULT_COLOURS = ['#8a9bb0', '#d08770', '#a3be8c', '#b48ead', '#ebcb8b', '#88c0d0'];

function webglAvailable() {
  try {
    const c = document.createElement('canvas');
    return !!(window.WebGLRenderingContext && (c.getContext('webgl2') || c.getContext('webgl')));
  } catch (e) {
    return false;
  }
}

function shapeGeometry(body) {
  const s = body.size || [0.05, 0.05, 0.05];
  switch (body.shape) {
    case 'cylinder': {
      const g = new THREE.CylinderGeometry(s[0], s[0], Math.max(s[1], 1e-4), 24);
      g.rotateX(Math.PI / 2); // three's cylinders run along y; ours along z
      return g;
    }
    case 'capsule': {
      const g = new THREE.CapsuleGeometry(s[0], Math.max(s[1], 1e-4), 6, 16);
      g.rotateX(Math.PI / 2);
      return g;
    }
    case 'sphere':
      return new THREE.SphereGeometry(s[0], 20, 14);
    default:
      return new THREE.BoxGeometry(Math.max(s[0], 1e-4), Math.max(s[1], 1e-4), Math.max(s[2], 1e-4));
  }
}

function setPose(object, p) {
  object.position.set(p[0], p[1], p[2]);
  object.quaternion.set(p[3], p[4], p[5], p[6]);
}

/** Index of the last frame with time ≤ t (binary search). */
export function frameAt(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0) return -1;
  if (t <= times[0]) return 0;
  if (t >= times[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Builds the replay in `container`; returns {setTime(t), range, frame()} or a stub when there is
 * nothing to show (no replay.json, or no WebGL: the message says which).
 */
export function renderReplay(container, replay) {
  const state = { frame: -1 };
  const stub = (message) => {
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = message;
    container.replaceChildren(p);
    container.style.height = 'auto';
    return { setTime() {}, range: null, frame: () => state.frame, available: false };
  };
  if (!replay || !replay.frames || !replay.frames.t || replay.frames.t.length === 0) {
    return stub('no 3D replay: this run is not simulated, or it recorded no replay.json');
  }
  if (!webglAvailable()) return stub('3D replay: this browser has no WebGL');

  const frames = replay.frames;
  const times = frames.t;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const width = () => container.clientWidth || 800;
  const height = () => container.clientHeight || 460;
  renderer.setSize(width(), height());
  container.replaceChildren(renderer.domElement);
  const legend = document.createElement('div');
  legend.className = 'legend';
  legend.textContent = 'drag: orbit · wheel: zoom · right-drag: pan — task frame x red, y green, z blue; contact force orange';
  container.append(legend);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#eef1f5');
  scene.add(new THREE.HemisphereLight('#ffffff', '#667788', 2.2));
  const sun = new THREE.DirectionalLight('#ffffff', 1.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);

  // Bodies: a group per body frame holding its shape at the body's offset.
  const bodies = replay.bodies.map((b, i) => {
    const group = new THREE.Group();
    const material = new THREE.MeshStandardMaterial({
      color: b.color || DEFAULT_COLOURS[i % DEFAULT_COLOURS.length], roughness: 0.6, metalness: 0.1,
    });
    const mesh = new THREE.Mesh(shapeGeometry(b), material);
    if (Array.isArray(b.offset) && b.offset.length === 7) setPose(mesh, b.offset);
    group.add(mesh);
    group.name = b.name;
    scene.add(group);
    return group;
  });

  const bounds = new THREE.Box3();
  const grow = (x, y, z) => bounds.expandByPoint(new THREE.Vector3(x, y, z));
  const nb = replay.bodies.length;
  for (let f = 0; f < frames.poses.length; f += Math.max(1, Math.floor(frames.poses.length / 50))) {
    const row = frames.poses[f];
    for (let b = 0; b < nb; ++b) grow(row[7 * b], row[7 * b + 1], row[7 * b + 2]);
  }

  if (replay.plane) {
    const half = replay.plane.half_size || 0.5;
    const n = new THREE.Vector3(...replay.plane.normal).normalize();
    const q = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
    const plane = new THREE.Mesh(
      new THREE.PlaneGeometry(2 * half, 2 * half),
      new THREE.MeshStandardMaterial({ color: '#c9d1d9', side: THREE.DoubleSide, transparent: true, opacity: 0.85 }),
    );
    plane.position.set(...replay.plane.point);
    plane.quaternion.copy(q);
    scene.add(plane);
    const grid = new THREE.GridHelper(2 * half, 20, '#8c959f', '#afb8c1');
    grid.rotateX(Math.PI / 2); // GridHelper lies in xz; the plane's own frame has z as normal
    grid.position.set(0, 0, 1e-4);
    plane.add(grid);
    grow(...replay.plane.point);
  }

  if (Array.isArray(replay.path) && replay.path.length > 1) {
    const g = new THREE.BufferGeometry().setFromPoints(replay.path.map((p) => new THREE.Vector3(p[0], p[1], p[2] + 5e-4)));
    scene.add(new THREE.Line(g, new THREE.LineBasicMaterial({ color: '#0969da' })));
    for (const p of replay.path) grow(...p);
  }

  const axis_length = replay.axis_length || 0.1;
  const task_frame = new THREE.Group();
  const axis = (dir, colour) => new THREE.ArrowHelper(dir, new THREE.Vector3(), axis_length, colour, 0.2 * axis_length, 0.1 * axis_length);
  task_frame.add(axis(new THREE.Vector3(1, 0, 0), 0xcf222e), axis(new THREE.Vector3(0, 1, 0), 0x1a7f37), axis(new THREE.Vector3(0, 0, 1), 0x0969da));
  task_frame.visible = false;
  // Axes and force are drawn over the bodies: they sit inside the payload.
  const onTop = (object) => object.traverse((o) => {
    if (o.material) { o.material.depthTest = false; o.material.transparent = true; }
    o.renderOrder = 10;
  });
  onTop(task_frame);
  scene.add(task_frame);

  // The force arrow's length: the largest force of the run drawn as 1.5 axis lengths.
  let f_max = 0;
  for (const c of frames.contact || []) if (c) f_max = Math.max(f_max, Math.hypot(c[3], c[4], c[5]));
  const force_scale = f_max > 0 ? (1.5 * axis_length) / f_max : 0;
  const force = new THREE.ArrowHelper(new THREE.Vector3(0, 0, -1), new THREE.Vector3(), 0.1, 0xe16f24, 0.03, 0.018);
  force.visible = false;
  onTop(force);
  scene.add(force);

  if (bounds.isEmpty()) grow(0, 0, 0);
  const centre = bounds.getCenter(new THREE.Vector3());
  const size = Math.max(bounds.getSize(new THREE.Vector3()).length(), 0.3);
  const camera = new THREE.PerspectiveCamera(40, width() / height(), size / 100, size * 50);
  camera.up.set(0, 0, 1);
  camera.position.set(centre.x + 0.7 * size, centre.y - 1.05 * size, centre.z + 0.65 * size);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  const render = () => renderer.render(scene, camera);
  controls.addEventListener('change', render);
  window.addEventListener('resize', () => {
    renderer.setSize(width(), height());
    camera.aspect = width() / height();
    camera.updateProjectionMatrix();
    render();
  });

  const dir = new THREE.Vector3();
  const setTime = (t) => {
    const f = frameAt(times, t);
    if (f === state.frame) return;
    state.frame = f;
    const row = frames.poses[f];
    for (let b = 0; b < nb; ++b) setPose(bodies[b], row.slice(7 * b, 7 * b + 7));
    const tf = frames.task_frame ? frames.task_frame[f] : null;
    task_frame.visible = !!tf;
    if (tf) setPose(task_frame, tf);
    const c = frames.contact ? frames.contact[f] : null;
    const magnitude = c ? Math.hypot(c[3], c[4], c[5]) : 0;
    force.visible = !!c && magnitude > 0 && force_scale > 0;
    if (force.visible) {
      dir.set(c[3], c[4], c[5]).divideScalar(magnitude);
      const length = magnitude * force_scale;
      force.setDirection(dir);
      force.setLength(length, Math.min(0.3 * length, 0.03), Math.min(0.18 * length, 0.018));
      force.position.set(c[0] - dir.x * length, c[1] - dir.y * length, c[2] - dir.z * length);
    }
    render();
  };
  setTime(times[0]);
  return { setTime, range: { t0: times[0], t1: times[times.length - 1] }, frame: () => state.frame, available: true, renderer };
}
