/**
 * Skinning on the GPU: the bones as uniform arrays, a material that skins
 * in the vertex shader (LBS or DQS, skinning.glsl) and a readback of the
 * skinned positions through the same shader code, for the tests and the
 * figures' "measured on the GPU" numbers.
 *
 * The bones' dual quaternions are made on the CPU (dualQuatsFromMatrices,
 * Float64) and uploaded as Float32, next to the Float32 matrices, so the
 * CPU reference (src/core/skinning.ts) can blend exactly the numbers the
 * GPU blends.
 */
import {
  BufferGeometry,
  GLSL3,
  NoBlending,
  OrthographicCamera,
  Points,
  RawShaderMaterial,
  Vector3,
  type IUniform,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';
import { dualQuatsFromMatrices } from '../../core/skinning';
import { FloatReadback } from './readback';
import { createTarget, targetSupport } from './targets';
import chunk from './skinning.glsl?raw';
import skinnedVertex from './skinned.vert.glsl?raw';
import skinnedFragment from './skinned.frag.glsl?raw';
import readbackVertex from './skin-readback.vert.glsl?raw';
import readbackFragment from './skin-readback.frag.glsl?raw';

export type SkinningMethod = 'lbs' | 'dqs';

/**
 * Size of the shaders' bone arrays: every skinned material declares this
 * many bones, whatever its skeleton has, so all figures share two compiled
 * programs (a draw uploads only the bones it has). 32 bones take 128 of the
 * 256 vertex uniform vectors WebGL2 guarantees for LBS, 64 for DQS.
 */
export const MAX_GPU_BONES = 32;

/** Points per row of the readback target. */
export const READBACK_WIDTH = 64;

/**
 * The bones of one skeleton as the shaders get them: `matrices` (16 Float32
 * per bone) and `dualQuats` (8 per bone), both written by {@link set}; the
 * materials hold these very arrays as uniform values.
 */
export class BoneUniforms {
  readonly matrices: Float32Array;
  readonly dualQuats: Float32Array;
  /** Bumped by every set(), so a reader can tell the bones changed. */
  version = 0;
  private readonly dq64: Float64Array;

  constructor(readonly count: number) {
    if (!(Number.isInteger(count) && count > 0 && count <= MAX_GPU_BONES)) {
      throw new RangeError(`BoneUniforms: ${count} bones; the shaders take a whole number from 1 to ${MAX_GPU_BONES}`);
    }
    this.matrices = new Float32Array(16 * count);
    this.dualQuats = new Float32Array(8 * count);
    this.dq64 = new Float64Array(8 * count);
  }

  /**
   * From the rigid skinning matrices C_j (16 per bone, Float64): the matrices
   * rounded to Float32, and the dual quaternions made from the Float64
   * matrices, then rounded. No allocation.
   * @throws RangeError from dualQuatsFromMatrices for a bone that is not rigid
   */
  set(matrices: ArrayLike<number>): void {
    if (matrices.length !== 16 * this.count) {
      throw new RangeError(`BoneUniforms.set: ${matrices.length} numbers for ${this.count} bones (16 each)`);
    }
    dualQuatsFromMatrices(this.dq64, matrices);
    for (let i = 0; i < this.matrices.length; i++) this.matrices[i] = matrices[i];
    this.dualQuats.set(this.dq64);
    this.version++;
  }
}

/** The vertex shader of a method: the defines, the shared chunk, then the main. */
function vertexSource(main: string): string {
  return `${chunk}\n${main}`;
}

function uniformsFor(method: SkinningMethod, bones: BoneUniforms): Record<string, IUniform> {
  return method === 'dqs' ? { boneDualQuats: { value: bones.dualQuats } } : { boneMatrices: { value: bones.matrices } };
}

function definesFor(method: SkinningMethod): Record<string, number> {
  return method === 'dqs' ? { BONE_COUNT: MAX_GPU_BONES, SKIN_DQS: 1 } : { BONE_COUNT: MAX_GPU_BONES };
}

/** Palette colour 0xrrggbb as the shader's vec3, not converted (the raw shader writes it as is). */
function rgb(out: Vector3, hex: number): Vector3 {
  return out.set(((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255);
}

export interface SkinnedMaterialOptions {
  /** Palette colours of the limb and of its stripes. */
  color: number;
  stripeColor: number;
  /** Stripes around the limb (u runs 0…1 around it). */
  stripes?: number;
}

/**
 * The material of a skinned mesh (attributes position, normal, uv,
 * skinIndex, skinWeight), skinning by `method` with `bones`. It holds
 * bones' arrays as its uniform values, so bones.set() is all an update
 * takes (three.js sends uniforms at each draw of a material: 16 or 32
 * floats per bone, nothing recomputed).
 */
export function createSkinnedMaterial(method: SkinningMethod, bones: BoneUniforms, o: SkinnedMaterialOptions): RawShaderMaterial {
  return new RawShaderMaterial({
    name: `Skinned${method.toUpperCase()}`,
    glslVersion: GLSL3,
    defines: definesFor(method),
    vertexShader: vertexSource(skinnedVertex),
    fragmentShader: skinnedFragment,
    uniforms: {
      ...uniformsFor(method, bones),
      baseColor: { value: rgb(new Vector3(), o.color) },
      stripeColor: { value: rgb(new Vector3(), o.stripeColor) },
      stripes: { value: o.stripes ?? 8 },
    },
  });
}

/**
 * Reads the skinned positions back from the GPU: every vertex drawn as one
 * point into a Float32 target by the readback shader (the same skinning
 * code as the display), read with FloatReadback. Allocates its target and
 * geometry once; `read` allocates nothing.
 */
export class SkinReadback {
  readonly width = READBACK_WIDTH;
  readonly height: number;
  /** null where the browser cannot render to Float32 targets (no EXT_color_buffer_float). */
  readonly target: WebGLRenderTarget | null;
  private readonly points: Points;
  private readonly geometry = new BufferGeometry();
  private readonly material: RawShaderMaterial;
  private readonly camera = new OrthographicCamera();
  private readonly readback = new FloatReadback();

  /**
   * @param source the skinned mesh's geometry: its position, skinIndex and skinWeight attributes are shared, not copied
   */
  constructor(renderer: WebGLRenderer, source: BufferGeometry, readonly method: SkinningMethod, bones: BoneUniforms) {
    const count = source.getAttribute('position').count;
    this.height = Math.max(1, Math.ceil(count / this.width));
    for (const name of ['position', 'skinIndex', 'skinWeight']) this.geometry.setAttribute(name, source.getAttribute(name));
    this.material = new RawShaderMaterial({
      name: `SkinReadback${method.toUpperCase()}`,
      glslVersion: GLSL3,
      defines: definesFor(method),
      vertexShader: vertexSource(readbackVertex),
      fragmentShader: readbackFragment,
      uniforms: { ...uniformsFor(method, bones), width: { value: this.width }, height: { value: this.height } },
      depthTest: false,
      depthWrite: false,
      blending: NoBlending,
    });
    this.points = new Points(this.geometry, this.material);
    this.points.frustumCulled = false;
    this.target = targetSupport(renderer, 'float').precision === 'float' ? createTarget(this.width, this.height, 'float') : null;
  }

  /**
   * Skins every vertex on the GPU and returns the positions, RGBA per vertex
   * (xyz, then 1) in vertex order; the array is reused by the next call.
   * null without a Float32 target or with the context lost.
   */
  read(renderer: WebGLRenderer): Float32Array | null {
    if (!this.target || renderer.getContext().isContextLost()) return null;
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    renderer.render(this.points, this.camera);
    renderer.setRenderTarget(previous);
    return this.readback.read(renderer, this.target);
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
    this.target?.dispose();
  }
}
