// Lens pre-distortion for the HMD: each eye's image is warped with the inverse of the lens'
// pincushion distortion, so it looks straight through the lens. Radial model about the lens centre:
// the output pixel at radius r shows the image at r·(1 + K1 r² + K2 r⁴), r in units of the half
// width of one eye's half of the screen (so K1, K2 do not depend on the pixel count).

import * as THREE from 'three';

const vertexShader = `
varying vec2 vUv;
void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }`;

const fragmentShader = `
uniform sampler2D image;
uniform vec2 lensCentre;   // in texture coordinates
uniform vec2 sizeInUnits;  // eye viewport size in units of the radial normalisation length
uniform float k1;
uniform float k2;
varying vec2 vUv;
void main() {
  vec2 d = (vUv - lensCentre) * sizeInUnits;
  float r2 = dot(d, d);
  vec2 source = lensCentre + (vUv - lensCentre) * (1.0 + k1 * r2 + k2 * r2 * r2);
  if (any(lessThan(source, vec2(0.0))) || any(greaterThan(source, vec2(1.0)))) {
    gl_FragColor = vec4(0.0, 0.0, 0.0, 1.0);
  } else {
    gl_FragColor = texture2D(image, source);
  }
  #include <colorspace_fragment>
}`;

/** Lens centre of an eye in its viewport's texture coordinates, and the viewport size in units. */
export function lensGeometry(eye, p) {
  const halfWidthMm = p.screenWidthMm / 2;
  const unitMm = p.screenWidthMm / 4;
  // The lens sits IPD/2 from the screen's centre line; the left eye's viewport ends at that line.
  const u = eye === 'left' ? 1 - p.ipdMm / 2 / halfWidthMm : p.ipdMm / 2 / halfWidthMm;
  return { centre: [u, 0.5], sizeInUnits: [halfWidthMm / unitMm, p.screenHeightMm / unitMm] };
}

export class LensDistortionPass {
  constructor() {
    this.material = new THREE.ShaderMaterial({
      uniforms: {
        image: { value: null }, lensCentre: { value: new THREE.Vector2() },
        sizeInUnits: { value: new THREE.Vector2() }, k1: { value: 0 }, k2: { value: 0 },
      },
      vertexShader,
      fragmentShader,
      depthTest: false,
      depthWrite: false,
    });
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.Mesh(new THREE.PlaneGeometry(2, 2), this.material));
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);
    this.targets = { left: null, right: null };
  }

  target(eye, width, height) {
    let t = this.targets[eye];
    if (!t || t.width !== width || t.height !== height) {
      if (t) t.dispose();
      t = new THREE.WebGLRenderTarget(width, height, { samples: 0 });
      this.targets[eye] = t;
    }
    return t;
  }

  /** Draws the eye's rendered image, pre-warped, into the renderer's current viewport. */
  draw(renderer, eye, texture, geometry, k1, k2) {
    const u = this.material.uniforms;
    u.image.value = texture;
    u.lensCentre.value.set(...geometry.centre);
    u.sizeInUnits.value.set(...geometry.sizeInUnits);
    u.k1.value = k1;
    u.k2.value = k2;
    renderer.render(this.scene, this.camera);
  }
}
