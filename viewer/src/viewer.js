// The plan viewer of `fold-plan --html`: reads the scene that fold-plan wrote into the
// page (<script type="application/json" id="fold-plan-scene">) and plays it with three.js.
// The same bundle draws a volume's feasible set (`sweep volume --html`, startVolume).
// Built into ../assets/viewer.bundle.js by `npm run build` (esbuild); the bundle is what
// the binary inlines, so the page needs no network.
//
// Scene (all SI, the robot's root frame, z up):
//   links[k]            name of a link that carries collision geometry
//   bodies[]            { link: k, positions: [x, y, z, ...] in the link frame, indices }
//   env[]               { name, positions in the root frame, indices }
//   times[i]            time of state i, s
//   steps[]             { name, from, to }: state index range of each step (to exclusive)
//   poses[i]            [x, y, z, qx, qy, qz, qw] per link k, concatenated
//   grippers[]          { name, path: [x, y, z] per state }
//   garment             { fold_frame: [x, y, z, qx, qy, qz, qw], width, points (samples
//                         per polyline), fixed_points (the first ones: the part that
//                         stays on the table), shape ("equilibrium" or "chord"),
//                         frames[i]: [x0, z0, x1, z1, ...] in the fold plane,
//                         later[]: { from, fold_frame, width }: a fold sequence's later
//                         folds, each from its first state on }
//   title, summary      text for the header
import {
  AmbientLight,
  Box3,
  BoxGeometry,
  BufferAttribute,
  BufferGeometry,
  Color,
  DirectionalLight,
  DoubleSide,
  EdgesGeometry,
  Group,
  HemisphereLight,
  Line,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Points,
  PointsMaterial,
  Quaternion,
  Scene,
  Sphere,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
} from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const GRIPPER_COLOURS = [0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e];
/// Drawing offset of the garment above the table top, m.
const LIFT = 0.002;

function geometryOf(item) {
  const g = new BufferGeometry();
  g.setAttribute("position", new BufferAttribute(new Float32Array(item.positions), 3));
  g.setIndex(item.indices);
  g.computeVertexNormals();
  return g;
}

/// The state interval [i, i + 1] holding time t and the fraction into it.
function locate(times, t) {
  const n = times.length;
  if (n === 1 || t <= times[0]) return [0, 0];
  if (t >= times[n - 1]) return [n - 2, 1];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[hi] - times[lo];
  return [lo, span > 0 ? (t - times[lo]) / span : 0];
}

/// A renderer whose canvas fills `host`.
function stage(host) {
  const renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  host.appendChild(renderer.domElement);
  return renderer;
}

/// Keeps the canvas the size of `host` and draws every frame (`before(ms)` first); the
/// body gets data-ready once two frames are drawn (what the browser test waits for).
function animate(host, renderer, world, camera, controls, before) {
  function resize() {
    const w = host.clientWidth;
    const h = host.clientHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = `${w}px`;
    renderer.domElement.style.height = `${h}px`;
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
  window.addEventListener("resize", resize);
  resize();
  let frames = 0;
  function frame(ms) {
    if (before) before(ms);
    controls.update();
    renderer.render(world, camera);
    frames += 1;
    if (frames === 2) document.body.dataset.ready = "true";
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
}

function start(scene) {
  const canvasHost = document.getElementById("view");
  const renderer = stage(canvasHost);

  const world = new Scene();
  world.background = new Color(0xf4f4f0);
  world.add(new HemisphereLight(0xffffff, 0x886644, 1.6));
  world.add(new AmbientLight(0xffffff, 0.4));
  const sun = new DirectionalLight(0xffffff, 1.8);
  sun.position.set(2, -1.5, 4);
  world.add(sun);

  // Robot links.
  const robotMaterial = new MeshStandardMaterial({
    color: 0x9aa7b8,
    metalness: 0.1,
    roughness: 0.7,
    flatShading: true,
  });
  const linkGroups = scene.links.map(() => {
    const g = new Group();
    g.matrixAutoUpdate = false;
    world.add(g);
    return g;
  });
  for (const b of scene.bodies) {
    linkGroups[b.link].add(new Mesh(geometryOf(b), robotMaterial));
  }
  // Environment (the table and any fixed objects).
  const envMaterial = new MeshStandardMaterial({ color: 0xc8a878, roughness: 0.9 });
  for (const e of scene.env) {
    world.add(new Mesh(geometryOf(e), envMaterial));
  }

  // Gripper paths: the whole path faint, the part travelled so far bright, a marker at
  // the tool centre point.
  const grippers = scene.grippers.map((gr, k) => {
    const colour = GRIPPER_COLOURS[k % GRIPPER_COLOURS.length];
    const pts = new Float32Array(gr.path.flat());
    const geo = new BufferGeometry();
    geo.setAttribute("position", new BufferAttribute(pts, 3));
    const full = new Line(
      geo,
      new LineBasicMaterial({ color: colour, transparent: true, opacity: 0.3 }),
    );
    const done = new Line(geo.clone(), new LineBasicMaterial({ color: colour }));
    const marker = new Mesh(
      new SphereGeometry(0.012, 16, 12),
      new MeshStandardMaterial({ color: colour }),
    );
    world.add(full, done, marker);
    return { done, marker, path: gr.path };
  });

  // The garment: one ribbon along the fold-plane polyline, across its width.
  const gm = scene.garment;
  const frameMatrix = (f) =>
    new Matrix4().compose(
      new Vector3(f[0], f[1], f[2]),
      new Quaternion(f[3], f[4], f[5], f[6]),
      new Vector3(1, 1, 1),
    );
  const foldFrame = frameMatrix(gm.fold_frame);
  // A fold sequence: each later fold's strip lies in its own fold frame from its first
  // state on.
  const segments = [{ from: 0, width: gm.width, matrix: foldFrame }].concat(
    (gm.later || []).map((s) => ({ from: s.from, width: s.width, matrix: frameMatrix(s.fold_frame) })),
  );
  const segmentAt = (i) => segments.filter((s) => s.from <= i).pop();
  const np = gm.points;
  const ribbonPos = new Float32Array(np * 2 * 3);
  const ribbonCol = new Float32Array(np * 2 * 3);
  const fixedColour = new Color(0x3c3ca0);
  const heldColour = new Color(0x5aa0e6);
  const ribbonIdx = [];
  for (let i = 0; i < np; i++) {
    const c = i < gm.fixed_points ? fixedColour : heldColour;
    for (let s = 0; s < 2; s++) {
      ribbonCol.set([c.r, c.g, c.b], (2 * i + s) * 3);
    }
    if (i + 1 < np) {
      const a = 2 * i;
      ribbonIdx.push(a, a + 1, a + 2, a + 1, a + 3, a + 2);
    }
  }
  const ribbonGeo = new BufferGeometry();
  ribbonGeo.setAttribute("position", new BufferAttribute(ribbonPos, 3));
  ribbonGeo.setAttribute("color", new BufferAttribute(ribbonCol, 3));
  ribbonGeo.setIndex(ribbonIdx);
  const ribbon = new Mesh(
    ribbonGeo,
    new MeshStandardMaterial({ vertexColors: true, side: DoubleSide, roughness: 0.95 }),
  );
  ribbon.matrixAutoUpdate = false;
  ribbon.matrix.copy(foldFrame);
  world.add(ribbon);

  // Camera: framing the robot (at its first state) and the table, from the front
  // right, above the table; the orbit turns about the garment's folding line.
  const camera = new PerspectiveCamera(40, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = true;
  function frameAll() {
    const box = new Box3().setFromObject(world);
    const sphere = box.getBoundingSphere(new Sphere());
    const target = new Vector3().setFromMatrixPosition(foldFrame).lerp(sphere.center, 0.5);
    const dist = (0.8 * sphere.radius) / Math.sin((camera.fov * Math.PI) / 360);
    const dir = new Vector3(1.0, -0.9, 0.75).normalize();
    camera.position.copy(target).addScaledVector(dir, dist);
    camera.near = dist / 100;
    camera.far = dist * 10;
    camera.updateProjectionMatrix();
    controls.target.copy(target);
    controls.update();
  }

  // Playback.
  const times = scene.times;
  const duration = times[times.length - 1];
  const slider = document.getElementById("time");
  const play = document.getElementById("play");
  const label = document.getElementById("clock");
  const stepName = (i) => {
    const s = scene.steps.find((x) => i >= x.from && i < x.to);
    return s ? s.name : "";
  };
  const pa = new Vector3();
  const pb = new Vector3();
  const qa = new Quaternion();
  const qb = new Quaternion();
  const one = new Vector3(1, 1, 1);
  let now = 0;

  function show(t) {
    now = Math.min(Math.max(t, 0), duration);
    const [i, f] = locate(times, now);
    const j = Math.min(i + 1, times.length - 1);
    const A = scene.poses[i];
    const B = scene.poses[j];
    linkGroups.forEach((g, k) => {
      const o = 7 * k;
      pa.set(A[o], A[o + 1], A[o + 2]);
      pb.set(B[o], B[o + 1], B[o + 2]);
      qa.set(A[o + 3], A[o + 4], A[o + 5], A[o + 6]);
      qb.set(B[o + 3], B[o + 4], B[o + 5], B[o + 6]);
      pa.lerp(pb, f);
      qa.slerp(qb, f);
      g.matrix.compose(pa, qa, one);
    });
    for (const gr of grippers) {
      gr.done.geometry.setDrawRange(0, i + 2);
      const a = gr.path[i];
      const b = gr.path[j];
      gr.marker.position.set(
        a[0] + f * (b[0] - a[0]),
        a[1] + f * (b[1] - a[1]),
        a[2] + f * (b[2] - a[2]),
      );
    }
    const seg = segmentAt(f < 0.5 ? i : j);
    // No blend across a join of two folds: their polylines lie in different frames.
    const GA = gm.frames[segmentAt(i) === seg ? i : j];
    const GB = gm.frames[segmentAt(j) === seg ? j : i];
    const w = seg.width / 2;
    ribbon.matrix.copy(seg.matrix);
    for (let k = 0; k < np; k++) {
      const x = GA[2 * k] + f * (GB[2 * k] - GA[2 * k]);
      const z = GA[2 * k + 1] + f * (GB[2 * k + 1] - GA[2 * k + 1]);
      // Drawn LIFT above its true height, so that the layer on the table is not lost in
      // the table top's depth.
      ribbonPos.set([x, -w, z + LIFT, x, w, z + LIFT], 2 * k * 3);
    }
    ribbonGeo.attributes.position.needsUpdate = true;
    ribbonGeo.computeVertexNormals();
    ribbonGeo.computeBoundingSphere();
    slider.value = String(Math.round((1000 * now) / (duration || 1)));
    label.textContent = `t = ${now.toFixed(2)} s of ${duration.toFixed(2)} s · ${stepName(
      f < 0.5 ? i : j,
    )}`;
  }

  let playing = false;
  let last = null;
  play.addEventListener("click", () => {
    playing = !playing;
    if (playing && now >= duration) now = 0;
    play.textContent = playing ? "pause" : "play";
    last = null;
  });
  slider.addEventListener("input", () => {
    show((Number(slider.value) / 1000) * duration);
  });

  show(0);
  world.updateMatrixWorld(true);
  frameAll();
  const hash = /t=([0-9.]+)/.exec(window.location.hash);
  if (hash) show(Number(hash[1]));
  animate(canvasHost, renderer, world, camera, controls, (ms) => {
    if (!playing) return;
    if (last !== null) {
      const t = now + (ms - last) / 1000;
      if (t >= duration) {
        playing = false;
        play.textContent = "play";
      }
      show(t);
    }
    last = ms;
  });
  window.foldPlanViewer = { show, duration, get time() { return now; } };
}

// The feasible set of `sweep volume --html`: the box of (x_f, near side, yaw) drawn as a
// cube (each axis scaled to one unit), per case the inside leaves as solid green boxes
// and the boundary leaves (where the set's surface lies, to the finest cell) as orange
// translucent ones, the planned points as dots; a menu picks the case.
//
// Scene: kind "volume", axes[3] { name, start, step, steps } (display units), cases[]
// { label, inside: [lo0, lo1, lo2, hi0, hi1, hi2, ...], boundary: (same),
//   points: [i, j, k, plans (0/1), ...] }, title, summary.
function startVolume(scene) {
  const host = document.getElementById("view");
  const renderer = stage(host);
  const world = new Scene();
  world.background = new Color(0xf4f4f0);
  world.add(new HemisphereLight(0xffffff, 0x888888, 1.5));
  const sun = new DirectionalLight(0xffffff, 1.5);
  sun.position.set(2, -1.5, 3);
  world.add(sun);
  const span = scene.axes.map((a) => Math.max(a.steps, 1));
  // Lattice index -> cube coordinate (0..1 per axis; yaw up).
  const at = (i, a) => (a.steps > 0 ? i / a.steps : 0.5);
  const frame = new LineSegments(
    new EdgesGeometry(new BoxGeometry(1, 1, 1)),
    new LineBasicMaterial({ color: 0x444444 }),
  );
  frame.position.set(0.5, 0.5, 0.5);
  world.add(frame);
  const groups = scene.cases.map((c) => {
    const g = new Group();
    const add = (flat, material) => {
      for (let n = 0; n + 5 < flat.length; n += 6) {
        const lo = [0, 1, 2].map((a) => at(flat[n + a], scene.axes[a]));
        const hi = [0, 1, 2].map((a) =>
          scene.axes[a].steps > 0 ? at(flat[n + 3 + a], scene.axes[a]) : 0.5 + 0.5 / span[a],
        );
        const size = [0, 1, 2].map((a) => Math.max(hi[a] - lo[a], 0.5 / span[a]));
        const box = new Mesh(new BoxGeometry(size[0], size[1], size[2]), material);
        box.position.set(lo[0] + size[0] / 2, lo[1] + size[1] / 2, lo[2] + size[2] / 2);
        g.add(box);
      }
    };
    add(c.inside, new MeshStandardMaterial({ color: 0x5aaa5a, roughness: 0.8 }));
    add(
      c.boundary,
      new MeshStandardMaterial({ color: 0xf0a03c, transparent: true, opacity: 0.45, depthWrite: false }),
    );
    const n = c.points.length / 4;
    const pos = new Float32Array(3 * n);
    const col = new Float32Array(3 * n);
    const yes = new Color(0x146414);
    const no = new Color(0xa02828);
    for (let k = 0; k < n; k++) {
      const q = c.points.slice(4 * k, 4 * k + 4);
      pos.set([0, 1, 2].map((a) => at(q[a], scene.axes[a])), 3 * k);
      const cc = q[3] ? yes : no;
      col.set([cc.r, cc.g, cc.b], 3 * k);
    }
    const geo = new BufferGeometry();
    geo.setAttribute("position", new BufferAttribute(pos, 3));
    geo.setAttribute("color", new BufferAttribute(col, 3));
    g.add(new Points(geo, new PointsMaterial({ size: 5, sizeAttenuation: false, vertexColors: true })));
    g.visible = false;
    world.add(g);
    return g;
  });
  const pick = document.getElementById("case");
  scene.cases.forEach((c, k) => {
    const o = document.createElement("option");
    o.value = String(k);
    o.textContent = c.label;
    pick.appendChild(o);
  });
  const showCase = (k) => groups.forEach((g, j) => (g.visible = j === k));
  pick.addEventListener("change", () => showCase(Number(pick.value)));
  const last = scene.cases.length - 1;
  pick.value = String(last);
  showCase(last);

  const camera = new PerspectiveCamera(40, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  camera.position.set(2.2, -1.6, 1.6);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0.5, 0.5, 0.5);
  controls.enableDamping = true;
  controls.update();
  animate(host, renderer, world, camera, controls, null);
  window.foldPlanViewer = { showCase, cases: scene.cases.length };
}

function main() {
  const el = document.getElementById("fold-plan-scene");
  const scene = JSON.parse(el.textContent);
  document.getElementById("title").textContent = scene.title;
  document.getElementById("summary").textContent = scene.summary;
  try {
    if (scene.kind === "volume") startVolume(scene);
    else start(scene);
  } catch (e) {
    document.getElementById("summary").textContent = `the viewer failed: ${e}`;
    document.body.dataset.error = String(e);
    throw e;
  }
}

main();
