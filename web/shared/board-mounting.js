// How the VRduino sits on the head: the one place that turns the board's orientation into the
// head's. The board streams q_board (board axes → y-up world); the render page needs q_head
// (head axes → world, the head looking along −z at rest). A mounting is the rotation m that takes
// board axes to head axes, and q_head = m ⊗ q_board ⊗ m⁻¹ (the world is relabelled the same way, so
// a board at rest gives a head at rest).
//
// The course's HMD has the board taped to its front, facing forward: board z (out of the face)
// points where the wearer looks (head −z), board x to the wearer's left (head −x), board y up. That is
// a half turn about y, m = Ry(180°). The alternative, board axes = head axes, is a board held in the
// hand (or mounted on the HMD facing the wearer). The visualizer shows the board itself and does not
// use this file.

import { conjugate, multiply, normalize } from './quaternion.js';

export const MOUNTINGS = Object.freeze({
  front: Object.freeze({
    name: 'front',
    boardToHead: Object.freeze([0, 0, 1, 0]), // Ry(180°)
    description: 'front of the HMD, facing forward (the course): q_head = Ry(180°)·q·Ry(180°)⁻¹',
  }),
  hand: Object.freeze({
    name: 'hand',
    boardToHead: Object.freeze([1, 0, 0, 0]),
    description: 'board axes = head axes (board in the hand or facing the wearer): q_head = q',
  }),
});

/** Other names accepted for a mounting (URL option ?mount=NAME). */
const ALIASES = Object.freeze({ identity: 'hand', course: 'front' });

export const DEFAULT_MOUNTING = MOUNTINGS.front;

/** The mounting called `name` (or an alias), or null when there is none of that name. */
export function mountingByName(name) {
  const key = Object.hasOwn(ALIASES, name) ? ALIASES[name] : name;
  return Object.hasOwn(MOUNTINGS, key) ? MOUNTINGS[key] : null;
}

/** Every accepted name, for messages. */
export function mountingNames() {
  return [...Object.keys(MOUNTINGS), ...Object.keys(ALIASES)];
}

/** Head orientation from the board orientation: m ⊗ q_board ⊗ m⁻¹ (unit quaternions). */
export function headFromBoard(qBoard, mounting = DEFAULT_MOUNTING) {
  const m = mounting.boardToHead;
  return normalize(multiply(multiply(m, qBoard), conjugate(m)));
}
