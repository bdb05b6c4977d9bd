// The interactive view of report.html: one canvas per output (truth, network, each
// postprocess, each trained variant) of a chosen test sample, one camera shared by all of
// them, so that orbiting any view turns every view. The data comes from the page itself
// (a <script type="application/json" id="coerce-data"> element written by coerce), so the
// page works from file:// with no server and no network.
//
// Data layout (every array little-endian, base64):
//   cloth: { faces: u32[3F], uvs: f32[2V] }       the cloth split at pattern seams (V vertices)
//   bodyFaces: u32[3G]
//   checker: { squareMetres }
//   samples: [{ name, body: f32[3B] | null, views: [{ label, positions: f32[3V], colors: u8[3V] }] }]
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}
const f32 = (b64) => new Float32Array(bytes(b64).buffer);
const u32 = (b64) => new Uint32Array(bytes(b64).buffer);

// sRGB bytes (the PNG colour scale) to the linear floats three.js shades with
function linearColors(b64) {
  const c = bytes(b64);
  const out = new Float32Array(c.length);
  const color = new THREE.Color();
  for (let i = 0; i < c.length; i += 3) {
    color.setRGB(c[i] / 255, c[i + 1] / 255, c[i + 2] / 255, THREE.SRGBColorSpace);
    out[i] = color.r;
    out[i + 1] = color.g;
    out[i + 2] = color.b;
  }
  return out;
}

// the checkerboard of the PNG close-ups, one texel per square, repeated
function checkerTexture() {
  const light = [242, 242, 235, 255];
  const dark = [64, 89, 153, 255];
  const data = new Uint8Array([...light, ...dark, ...dark, ...light]);
  const tex = new THREE.DataTexture(data, 2, 2, THREE.RGBAFormat);
  tex.colorSpace = THREE.SRGBColorSpace;
  tex.wrapS = tex.wrapT = THREE.RepeatWrapping;
  tex.magFilter = THREE.NearestFilter;
  tex.minFilter = THREE.NearestFilter;
  tex.needsUpdate = true;
  return tex;
}

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function legend() {
  const box = el('div', { class: 'coerce-legend' });
  box.append(el('span', {}, 'edge length / rest length:'));
  const bar = el('span', { class: 'coerce-legend-bar' });
  bar.style.cssText =
    'display:inline-block;width:180px;height:12px;margin:0 6px;vertical-align:middle;border:1px solid #888;background:linear-gradient(to right,#0000ff,#ffffff,#ff0000)';
  box.append(el('span', {}, '0.75'), bar, el('span', {}, '1.25'));
  box.append(el('span', { style: 'margin-left:12px' }, 'white = rest length, red = stretched, blue = compressed'));
  return box;
}

function start(root, data) {
  const clothFaces = u32(data.cloth.faces);
  const clothUvs = f32(data.cloth.uvs);
  const bodyFaces = data.bodyFaces ? u32(data.bodyFaces) : null;
  const scale = 1 / (2 * data.checker.squareMetres);
  const uvs = clothUvs.map((v) => v * scale);
  const tex = checkerTexture();

  const controlsBar = el('div', { class: 'coerce-controls' });
  const select = el('select', { id: 'coerce-sample' });
  data.samples.forEach((s, i) => select.append(el('option', { value: String(i) }, s.name)));
  const checker = el('input', { type: 'checkbox', id: 'coerce-checker' });
  const showBody = el('input', { type: 'checkbox', id: 'coerce-body' });
  showBody.checked = true;
  const lab = (input, text) => {
    const l = el('label', { style: 'margin-left:12px' });
    l.append(input, document.createTextNode(' ' + text));
    return l;
  };
  controlsBar.append(el('label', { for: 'coerce-sample' }, 'sample '), select, lab(checker, 'checkerboard'), lab(showBody, 'body'));
  const grid = el('div', { class: 'coerce-grid' });
  grid.style.cssText = 'display:flex;flex-wrap:wrap;gap:8px;margin-top:8px';
  root.append(controlsBar, legend(), grid);

  const camera = new THREE.PerspectiveCamera(30, 3 / 4, 0.01, 100);
  const target = new THREE.Vector3();

  const clothMaterial = new THREE.MeshStandardMaterial({ vertexColors: true, side: THREE.DoubleSide, roughness: 0.9, metalness: 0 });
  const bodyMaterial = new THREE.MeshStandardMaterial({ color: 0x9a9a9a, roughness: 0.8, metalness: 0 });
  const nViews = Math.max(...data.samples.map((s) => s.views.length));
  const views = [];
  // a key light from just above the camera, wherever the camera has been turned
  const renderAll = () =>
    views.forEach((v) => {
      const up = camera.up.clone().multiplyScalar(0.3 * camera.position.distanceTo(target));
      v.light.position.copy(camera.position).add(up);
      v.light.target.position.copy(target);
      v.renderer.render(v.scene, camera);
    });
  for (let k = 0; k < nViews; k++) {
    const cell = el('figure', { class: 'coerce-view' });
    cell.style.cssText = 'margin:0;text-align:center';
    const canvas = el('canvas', { width: '300', height: '400' });
    canvas.style.cssText = 'width:300px;height:400px;border:1px solid #ccc;cursor:grab;touch-action:none';
    const caption = el('figcaption', {}, '');
    cell.append(canvas, caption);
    grid.append(cell);
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(300, 400, false);
    renderer.setClearColor(0xffffff, 1);
    const scene = new THREE.Scene();
    scene.add(new THREE.HemisphereLight(0xffffff, 0x666666, 1.2));
    const light = new THREE.DirectionalLight(0xffffff, 2.2);
    scene.add(light, light.target);
    const cloth = new THREE.Mesh(new THREE.BufferGeometry(), clothMaterial);
    const body = new THREE.Mesh(new THREE.BufferGeometry(), bodyMaterial);
    scene.add(cloth, body);
    const controls = new OrbitControls(camera, canvas);
    controls.target = target;
    controls.enableDamping = false;
    controls.addEventListener('change', renderAll);
    views.push({ canvas, caption, renderer, scene, light, cloth, body, controls, cell, label: '' });
  }

  function setSample(i) {
    const s = data.samples[i];
    const box = new THREE.Box3();
    let bodyGeometry = null;
    if (s.body && bodyFaces) {
      bodyGeometry = new THREE.BufferGeometry();
      bodyGeometry.setAttribute('position', new THREE.BufferAttribute(f32(s.body), 3));
      bodyGeometry.setIndex(new THREE.BufferAttribute(bodyFaces, 1));
      bodyGeometry.computeVertexNormals();
    }
    views.forEach((v, k) => {
      const view = s.views[k];
      v.cell.style.display = view ? '' : 'none';
      if (!view) return;
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(f32(view.positions), 3));
      g.setAttribute('color', new THREE.BufferAttribute(linearColors(view.colors), 3));
      g.setAttribute('uv', new THREE.BufferAttribute(uvs, 2));
      g.setIndex(new THREE.BufferAttribute(clothFaces, 1));
      g.computeVertexNormals();
      v.cloth.geometry.dispose();
      v.cloth.geometry = g;
      v.body.geometry = bodyGeometry || new THREE.BufferGeometry();
      v.label = view.label;
      v.caption.textContent = view.label;
      if (k === 0) {
        g.computeBoundingBox();
        box.copy(g.boundingBox);
      }
    });
    // frame the first view's cloth from the front (+z), the body facing the camera
    const c = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3());
    target.copy(c);
    const d = (0.6 * Math.max(size.y, size.x * 4 / 3)) / Math.tan((camera.fov * Math.PI) / 360);
    camera.position.set(c.x, c.y, c.z + d);
    camera.near = d / 50;
    camera.far = d * 50;
    camera.updateProjectionMatrix();
    views.forEach((v) => v.controls.update());
    renderAll();
  }
  function setChecker(on) {
    clothMaterial.vertexColors = !on;
    clothMaterial.map = on ? tex : null;
    clothMaterial.needsUpdate = true;
    checker.checked = on;
    renderAll();
  }
  function setBody(on) {
    views.forEach((v) => (v.body.visible = on));
    showBody.checked = on;
    renderAll();
  }
  select.addEventListener('change', () => setSample(Number(select.value)));
  checker.addEventListener('change', () => setChecker(checker.checked));
  showBody.addEventListener('change', () => setBody(showBody.checked));
  setSample(0);
  return { camera, target, views, setSample, setChecker, setBody, renderAll, ready: true };
}

function main() {
  const root = document.getElementById('coerce-viewer');
  const src = document.getElementById('coerce-data');
  if (!root || !src) return;
  try {
    window.coerceViewer = start(root, JSON.parse(src.textContent));
  } catch (e) {
    root.append(el('p', { style: 'color:#b00' }, 'The 3D view could not start: ' + e.message));
    window.coerceViewer = { ready: false, error: String(e) };
  }
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', main);
else main();
