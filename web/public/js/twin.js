// A digital twin of the VRduino: a board-sized box (8.4 × 5 × 0.5, the course's units) with red,
// green and blue x, y, z axes, drawn `scale` times enlarged so it reads at the visualizer's distance.

import * as THREE from 'three';

export const BOARD_SIZE = Object.freeze([8.4, 5, 0.5]);

// Streamed orientations are shown turned 180° about y, so the board faces the viewer (course
// convention): displayed = R_y(180°) ⊗ q.
const TURN_Y180 = new THREE.Quaternion(0, 1, 0, 0);

export function createTwin({ color = 0x2e7d32, scale = 3 } = {}) {
  const group = new THREE.Group();
  const board = new THREE.Mesh(
    new THREE.BoxGeometry(...BOARD_SIZE),
    new THREE.MeshPhongMaterial({ color, shininess: 40 }),
  );
  group.add(board);
  const axisLength = 6;
  const axes = [
    [0xff0000, [axisLength / 2, 0, 0], [axisLength, 0.25, 0.25]],
    [0x00c000, [0, axisLength / 2, 0], [0.25, axisLength, 0.25]],
    [0x0060ff, [0, 0, axisLength / 2], [0.25, 0.25, axisLength]],
  ];
  for (const [c, pos, size] of axes) {
    const axis = new THREE.Mesh(new THREE.BoxGeometry(...size), new THREE.MeshBasicMaterial({ color: c }));
    axis.position.set(...pos);
    group.add(axis);
  }
  group.scale.setScalar(scale);
  group.userData.streamed = [1, 0, 0, 0]; // last applied orientation, [w, x, y, z]
  group.userData.updates = 0;
  return group;
}

/** Shows the streamed orientation q = [w, x, y, z] (sensor → world) on the twin. */
export function setTwinQuaternion(twin, q) {
  if (!q.every(Number.isFinite)) return false;
  const streamed = new THREE.Quaternion(q[1], q[2], q[3], q[0]).normalize();
  twin.quaternion.copy(TURN_Y180).multiply(streamed);
  twin.userData.streamed = [streamed.w, streamed.x, streamed.y, streamed.z];
  twin.userData.updates += 1;
  return true;
}

/** Shows Euler angles in degrees (pitch about x, yaw about y, roll about z; three.js order 'YXZ'). */
export function setTwinEuler(twin, pitchDeg, yawDeg, rollDeg) {
  const d = Math.PI / 180;
  const q = new THREE.Quaternion().setFromEuler(new THREE.Euler(pitchDeg * d, yawDeg * d, rollDeg * d, 'YXZ'));
  return setTwinQuaternion(twin, [q.w, q.x, q.y, q.z]);
}
