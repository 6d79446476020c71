/**
 * Kit test page for GPU skinning (built only with COURSE_KIT_PAGES=1): skins
 * the vertices sent by e2e/skinning-gpu.spec.ts on the GPU with the lesson's
 * shaders (src/render/gpu/skinning.glsl through SkinReadback) and hands back
 * the positions read from a Float32 target, with the Float32 bones that were
 * uploaded, so the spec can run the CPU reference (src/core/skinning.ts) on
 * exactly the same numbers (window.__kitSkinning). Everything made is disposed again.
 */
import { BufferGeometry, Float32BufferAttribute, Uint16BufferAttribute } from 'three';
import { renderablePrecisions, type TargetPrecision } from '../../src/render/gpu';
import { BoneUniforms, SkinReadback, type SkinningMethod } from '../../src/render/gpu/skinning';
import { kitRenderer } from './_renderer';

export interface SkinInput {
  method: SkinningMethod;
  /** Rest positions, 3 per vertex. */
  positions: number[];
  /** 4 joint indices and 4 weights per vertex. */
  joints: number[];
  weights: number[];
  /** Rigid skinning matrices, 16 per bone (column major, Float64). */
  matrices: number[];
  /** Bones whose uploaded dual quaternion is negated (the same motion: DQS must not change). */
  negate?: number[];
}

export interface SkinOutput {
  /** Skinned positions read back from the GPU, 3 per vertex. */
  positions: number[];
  /** The Float32 bones the shader got. */
  matrices: number[];
  dualQuats: number[];
}

export interface KitSkinning {
  renderable: TargetPrecision[];
  memory(): { geometries: number; textures: number; programs: number };
  skin(input: SkinInput): SkinOutput;
}

declare global {
  interface Window {
    __kitSkinning?: KitSkinning;
  }
}

const renderer = kitRenderer();

window.__kitSkinning = {
  renderable: renderablePrecisions(renderer),
  memory: () => ({ ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 }),

  skin({ method, positions, joints, weights, matrices, negate = [] }) {
    const n = positions.length / 3;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute(positions, 3));
    geometry.setAttribute('skinIndex', new Uint16BufferAttribute(joints, 4));
    geometry.setAttribute('skinWeight', new Float32BufferAttribute(weights, 4));
    const bones = new BoneUniforms(matrices.length / 16);
    bones.set(matrices);
    for (const j of negate) for (let i = 0; i < 8; i++) bones.dualQuats[8 * j + i] = -bones.dualQuats[8 * j + i];
    const readback = new SkinReadback(renderer, geometry, method, bones);
    const rgba = readback.read(renderer);
    if (!rgba) throw new Error('no Float32 render target (EXT_color_buffer_float) or the context is lost');
    const out: number[] = [];
    for (let i = 0; i < n; i++) out.push(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
    readback.dispose();
    geometry.dispose();
    return { positions: out, matrices: Array.from(bones.matrices), dualQuats: Array.from(bones.dualQuats) };
  },
};
