// The parts of three.js the editor uses, bundled and minified into static/vendor by
// scripts/build_editor_assets.sh (only what is imported here ends up in the bundle).
export {
  BufferAttribute, BufferGeometry, Color, DirectionalLight, AmbientLight, GridHelper, Group,
  LineBasicMaterial, LineSegments, Mesh, MeshLambertMaterial, PerspectiveCamera, Raycaster,
  Scene, SphereGeometry, Vector2, Vector3, WebGLRenderer,
} from 'three';
export { OrbitControls } from 'three/addons/controls/OrbitControls.js';
