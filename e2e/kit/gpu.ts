/**
 * Kit test page for GPU passes (built only with COURSE_KIT_PAGES=1): runs the
 * TAA resolve pass and the jittered ping-pong chain on inputs sent by
 * e2e/gpu.spec.ts and hands back float readbacks, which the spec compares
 * with the CPU reference in src/core. Everything made is disposed again.
 */
import {
  BufferGeometry,
  DataTexture,
  DoubleSide,
  Float32BufferAttribute,
  FloatType,
  GLSL3,
  Mesh,
  NearestFilter,
  OrthographicCamera,
  RawShaderMaterial,
  RGBAFormat,
  Scene,
} from 'three';
import { createTaaResolvePass, createTarget, FloatReadback, renderablePrecisions, TaaChain, targetSupport, type TargetPrecision } from '../../src/render/gpu';
import { kitRenderer } from './_renderer';

export interface PassInput {
  width: number;
  height: number;
  current: number[];
  history: number[];
  alpha: number;
  precision: TargetPrecision;
}

export interface ChainInput {
  width: number;
  height: number;
  frames: number;
  alpha: number;
  precision: TargetPrecision;
  /** Triangle corners in pixels (x, y) × 3, y up from the bottom edge. */
  corners: number[];
  /** RGBA per corner × 3, interpolated across the triangle. */
  colors: number[];
}

export interface KitGpu {
  renderable: TargetPrecision[];
  memory(): { geometries: number; textures: number; programs: number };
  runPass(input: PassInput): { precision: TargetPrecision; fallback: string | null; output: number[] };
  runChain(input: ChainInput): {
    precision: TargetPrecision;
    offsets: number[][];
    currents: number[][];
    histories: number[][];
    /** After setSize(width + 2, height + 1) and one more frame. */
    resized: { frame: number; width: number; height: number; current: number[]; history: number[] };
  };
}

declare global {
  interface Window {
    __kit?: KitGpu;
  }
}

const renderer = kitRenderer();
renderer.setClearColor(0x000000, 0);
const readback = new FloatReadback();

function floatTexture(data: number[], width: number, height: number): DataTexture {
  const t = new DataTexture(new Float32Array(data), width, height, RGBAFormat, FloatType);
  t.minFilter = t.magFilter = NearestFilter;
  t.generateMipmaps = false;
  t.needsUpdate = true;
  return t;
}

const sceneVertex = `precision highp float;
uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
in vec3 position;
in vec4 color;
out vec4 vColor;
void main() {
  vColor = color;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}`;
const sceneFragment = `precision highp float;
in vec4 vColor;
out vec4 outColor;
void main() { outColor = vColor; }`;

window.__kit = {
  renderable: renderablePrecisions(renderer),
  memory: () => ({ ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 }),

  runPass({ width, height, current, history, alpha, precision }) {
    const support = targetSupport(renderer, precision);
    const cur = floatTexture(current, width, height);
    const hist = floatTexture(history, width, height);
    const target = createTarget(width, height, support.precision);
    const pass = createTaaResolvePass();
    pass.uniforms.currentFrame.value = cur;
    pass.uniforms.history.value = hist;
    pass.uniforms.alpha.value = alpha;
    pass.render(renderer, target);
    const output = Array.from(readback.read(renderer, target));
    pass.dispose();
    target.dispose();
    cur.dispose();
    hist.dispose();
    return { precision: support.precision, fallback: support.fallback, output };
  },

  runChain({ width, height, frames, alpha, precision, corners, colors }) {
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute([corners[0], corners[1], 0, corners[2], corners[3], 0, corners[4], corners[5], 0], 3));
    geometry.setAttribute('color', new Float32BufferAttribute(colors, 4));
    const material = new RawShaderMaterial({ glslVersion: GLSL3, vertexShader: sceneVertex, fragmentShader: sceneFragment, side: DoubleSide });
    const scene = new Scene();
    scene.add(new Mesh(geometry, material));
    // One world unit = one pixel, y up from the bottom edge.
    const camera = new OrthographicCamera(0, width, height, 0, -1, 1);
    const chain = new TaaChain(renderer, width, height, { precision, alpha });
    const copy = () => Array.from(readback.read(renderer, chain.current));
    const offsets: number[][] = [];
    const currents: number[][] = [];
    const histories: number[][] = [];
    const before = camera.projectionMatrix.elements.slice();
    for (let f = 0; f < frames; f++) {
      const out = chain.render(renderer, scene, camera);
      offsets.push(Array.from(chain.offset));
      currents.push(copy());
      histories.push(Array.from(readback.read(renderer, out)));
    }
    if (camera.projectionMatrix.elements.some((v, i) => v !== before[i])) throw new Error('the jitter was not undone');
    chain.setSize(width + 2, height + 1);
    camera.right = width + 2;
    camera.top = height + 1;
    camera.updateProjectionMatrix();
    const frame = chain.frame;
    const out = chain.render(renderer, scene, camera);
    const resized = { frame, width: out.width, height: out.height, current: copy(), history: Array.from(readback.read(renderer, out)) };
    chain.dispose();
    geometry.dispose();
    material.dispose();
    return { precision: chain.support.precision, offsets, currents, histories, resized };
  },
};
