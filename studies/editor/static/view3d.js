// The 3-D stick figure: joints as spheres (the selected one red, the rest blue, as in the
// thesis's interface, 7.4), bones as lines, a floor grid; orbit and zoom with the mouse;
// a click on a joint selects it.
import {
  AmbientLight, BufferAttribute, BufferGeometry, Color, DirectionalLight, GridHelper, Group,
  LineBasicMaterial, LineSegments, Mesh, MeshLambertMaterial, OrbitControls, PerspectiveCamera,
  Raycaster, Scene, SphereGeometry, Vector2, Vector3, WebGLRenderer,
} from './vendor/three.bundle.min.js';

const BLUE = 0x2f6fd0, RED = 0xe02020;

export class FigureView {
  constructor(canvas, clip, onPick) {
    this.canvas = canvas;
    this.clip = clip;
    this.onPick = onPick;
    this.renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(1);
    this.scene = new Scene();
    this.scene.background = new Color(0xf4f5f7);
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.4);
    sun.position.set(1, 2, 3);
    this.scene.add(sun);
    this.figure = new Group();
    if (clip.up_axis === 'z') this.figure.rotation.x = -Math.PI / 2;
    this.scene.add(this.figure);
    const h = clip.height;
    const sphere = new SphereGeometry(h * 0.017, 16, 12);
    this.spheres = clip.joints.map((jt, j) => {
      const m = new Mesh(sphere, new MeshLambertMaterial({ color: BLUE }));
      m.userData.joint = j;
      this.figure.add(m);
      return m;
    });
    this.bones = [];
    clip.joints.forEach((jt, j) => { if (jt.parent >= 0) this.bones.push([jt.parent, j]); });
    this.tipOwners = [];
    clip.joints.forEach((jt, j) => { if (jt.end_site) this.tipOwners.push(j); });
    const nSeg = this.bones.length + this.tipOwners.length;
    this.lineGeometry = new BufferGeometry();
    this.lineGeometry.setAttribute('position', new BufferAttribute(new Float32Array(nSeg * 6), 3));
    this.figure.add(new LineSegments(this.lineGeometry, new LineBasicMaterial({ color: 0x333333 })));
    this.camera = new PerspectiveCamera(35, 1, h * 0.05, h * 40);
    this.controls = new OrbitControls(this.camera, canvas);
    this.selected = -1;
    this.raycaster = new Raycaster();
    this.resize();
    this._pickHandlers();
  }

  // Centre the camera on the figure (first frame), seen from the front-right and a little above.
  frame(positions) {
    this.resize();
    const c = new Vector3();
    positions.joints.forEach((p) => c.add(new Vector3(...p)));
    c.divideScalar(positions.joints.length);
    this.figure.localToWorld(c);
    const h = this.clip.height;
    const dir = new Vector3(...this.clip.facing).applyEuler(this.figure.rotation);
    dir.y = 0;
    dir.normalize();
    const side = new Vector3(dir.z, 0, -dir.x);
    this.camera.position.copy(c).addScaledVector(dir, h * 2.1).addScaledVector(side, h * 0.7)
      .add(new Vector3(0, h * 0.3, 0));
    this.controls.target.copy(c);
    this.controls.update();
    const grid = new GridHelper(h * 4, 16, 0xb8bcc4, 0xd6d9de);
    grid.position.set(c.x, this.floorY(positions), c.z);
    this.scene.add(grid);
  }

  floorY(positions) {
    const v = new Vector3();
    let low = Infinity;
    positions.joints.forEach((p) => { v.set(...p); this.figure.localToWorld(v); low = Math.min(low, v.y); });
    return low;
  }

  resize() {
    const w = this.canvas.clientWidth, h = this.canvas.clientHeight;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  select(j) {
    if (this.selected >= 0) this.spheres[this.selected].material.color.setHex(BLUE);
    this.selected = j;
    if (j >= 0) this.spheres[j].material.color.setHex(RED);
  }

  update(positions) {
    positions.joints.forEach((p, j) => this.spheres[j].position.set(p[0], p[1], p[2]));
    const a = this.lineGeometry.attributes.position.array;
    let k = 0;
    const put = (p) => { a[k++] = p[0]; a[k++] = p[1]; a[k++] = p[2]; };
    this.bones.forEach(([p, c]) => { put(positions.joints[p]); put(positions.joints[c]); });
    this.tipOwners.forEach((j, i) => { put(positions.joints[j]); put(positions.tips[i]); });
    this.lineGeometry.attributes.position.needsUpdate = true;
    this.figure.updateMatrixWorld(true);
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // Where joint j is drawn, in CSS pixels of the page.
  screenPosition(j) {
    const v = this.spheres[j].getWorldPosition(new Vector3()).project(this.camera);
    const r = this.canvas.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
  }

  _pickHandlers() {
    let down = null;
    this.canvas.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    this.canvas.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return;  // an orbit drag
      const r = this.canvas.getBoundingClientRect();
      const ndc = new Vector2((e.clientX - r.left) / r.width * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
      this.raycaster.setFromCamera(ndc, this.camera);
      const hit = this.raycaster.intersectObjects(this.spheres, false)[0];
      if (hit) this.onPick(hit.object.userData.joint);
    });
  }
}
