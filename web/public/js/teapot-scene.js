// The render page's scene, in millimetres: four Phong-shaded teapots at different depths (so the
// head-and-neck model's parallax shows), a point light and a floor grid. The viewer stands at
// VIEWER_POSITION_MM looking along −z.

import * as THREE from 'three';
import { TeapotGeometry } from 'three/addons/geometries/TeapotGeometry.js';

export const VIEWER_POSITION_MM = Object.freeze([0, 0, 600]);

export function createTeapotScene() {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x15191e);
  const geometry = new TeapotGeometry(70, 12);
  const teapots = [
    { color: 0xd84315, position: [-220, -90, 0] },
    { color: 0x2e7d32, position: [220, -90, 0] },
    { color: 0x1565c0, position: [-130, 110, -500] },
    { color: 0xf9a825, position: [200, 80, -1100] },
  ];
  for (const t of teapots) {
    const mesh = new THREE.Mesh(geometry, new THREE.MeshPhongMaterial({ color: t.color, specular: 0x555555, shininess: 60 }));
    mesh.position.set(...t.position);
    mesh.rotation.y = 0.6;
    scene.add(mesh);
  }
  const light = new THREE.PointLight(0xffffff, 3, 0, 0); // decay 0: the scene is lit evenly in mm units
  light.position.set(200, 500, 600);
  scene.add(light);
  scene.add(new THREE.AmbientLight(0xffffff, 0.35));
  const grid = new THREE.GridHelper(20000, 100, 0x44515e, 0x2a333c);
  grid.position.y = -250;
  scene.add(grid);
  return scene;
}
