// Side-by-side stereo: the left eye on the left half of the canvas, the right eye on the right
// half, each with its own view matrix and off-axis projection; optionally each eye's image goes
// through the lens pre-distortion.

import * as THREE from 'three';
import { LensDistortionPass, lensGeometry } from './lens-distortion.js';

export class StereoView {
  /**
   * @param antialias               multisampling (costly on software renderers)
   * @param preserveDrawingBuffer   keep the last frame readable (for pixel checks in tests)
   */
  constructor(canvasParent, displayParameters, { antialias = true, preserveDrawingBuffer = false } = {}) {
    this.p = displayParameters;
    this.renderer = new THREE.WebGLRenderer({ antialias, preserveDrawingBuffer });
    this.renderer.setPixelRatio(devicePixelRatio);
    this.renderer.autoClear = false;
    canvasParent.append(this.renderer.domElement);
    this.cameras = { left: makeCamera(), right: makeCamera() };
    this.lens = new LensDistortionPass();
  }

  setSize(width, height) {
    this.renderer.setSize(width, height);
  }

  /** view and projection: column-major 16-arrays per eye. */
  setEye(eye, view, projection) {
    const c = this.cameras[eye];
    c.matrixWorldInverse.fromArray(view);
    c.matrixWorld.copy(c.matrixWorldInverse).invert();
    c.projectionMatrix.fromArray(projection);
    c.projectionMatrixInverse.copy(c.projectionMatrix).invert();
  }

  render(scene, { lens = false, k1 = 0, k2 = 0 } = {}) {
    const r = this.renderer;
    const size = r.getSize(new THREE.Vector2());
    const half = Math.floor(size.x / 2);
    r.setScissorTest(false);
    r.setRenderTarget(null);
    r.clear();
    r.setScissorTest(true);
    for (const [eye, x] of [['left', 0], ['right', half]]) {
      if (lens) {
        const pr = r.getPixelRatio();
        const target = this.lens.target(eye, Math.max(1, Math.round(half * pr)), Math.max(1, Math.round(size.y * pr)));
        r.setRenderTarget(target);
        r.setScissorTest(false);
        r.clear();
        r.render(scene, this.cameras[eye]);
        r.setRenderTarget(null);
        r.setScissorTest(true);
        r.setViewport(x, 0, half, size.y);
        r.setScissor(x, 0, half, size.y);
        this.lens.draw(r, eye, target.texture, lensGeometry(eye, this.p), k1, k2);
      } else {
        r.setViewport(x, 0, half, size.y);
        r.setScissor(x, 0, half, size.y);
        r.clear();
        r.render(scene, this.cameras[eye]);
      }
    }
  }
}

function makeCamera() {
  const c = new THREE.PerspectiveCamera();
  c.matrixAutoUpdate = false;
  c.matrixWorldAutoUpdate = false;
  return c;
}
