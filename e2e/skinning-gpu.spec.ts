/**
 * GPU skinning against its CPU reference: the kit page (e2e/kit/skinning.ts)
 * skins vertices in the vertex shader (src/render/gpu/skinning.glsl, the
 * code path of the lbs-vs-dqs figures) and reads the positions back from a
 * Float32 target; the same vertices and the same Float32 bones go through
 * skinLBS / skinDQS (src/core/skinning.ts, Float64 arithmetic) here in Node.
 *
 * Tolerance: max |gpu − cpu| ≤ EPS32 · max(1, largest |coordinate|): a few
 * Float32 operations on coordinates of that size (measured: about 3e-7).
 * Twists are tested at 179° and 181°, not at 180°, where the DQS blend is
 * discontinuous and Float32 and Float64 may choose different signs.
 */
import type { Page } from '@playwright/test';
import { toMat4, fromRotationTranslation } from '../src/core/dualquat';
import { createRandom } from '../src/core/random';
import { skinDQS, skinLBS } from '../src/core/skinning';
import { EPS32 } from '../src/core/tolerance';
import { BONES, boneMatrices, buildLimb } from '../lessons/lbs-vs-dqs/model';
import type { KitSkinning, SkinInput } from './kit/skinning';
import { expect, test } from './helpers';

const URL = 'e2e/kit/skinning.html';
const SEED = 20261216;

async function openKit(page: Page): Promise<KitSkinning['renderable']> {
  await page.goto(URL);
  await page.waitForFunction(() => window.__kitSkinning !== undefined);
  return page.evaluate(() => window.__kitSkinning!.renderable);
}

/** The CPU reference on the bones the GPU got (Float32 bones, Float64 arithmetic). */
function reference(input: SkinInput, matrices: number[], dualQuats: number[]): Float64Array {
  const rest = Float32Array.from(input.positions);
  const joints = Uint16Array.from(input.joints);
  const weights = Float32Array.from(input.weights);
  const out = new Float64Array(rest.length);
  return input.method === 'lbs'
    ? skinLBS(out, rest, joints, weights, Float32Array.from(matrices))
    : skinDQS(out, rest, joints, weights, Float32Array.from(dualQuats));
}

function compare(gpu: number[], cpu: Float64Array): { maxAbs: number; bound: number } {
  let maxAbs = 0, size = 1;
  for (let i = 0; i < cpu.length; i++) {
    const d = Math.abs(gpu[i] - cpu[i]);
    maxAbs = d > maxAbs || Number.isNaN(d) ? d : maxAbs;
    size = Math.max(size, Math.abs(cpu[i]));
  }
  return { maxAbs, bound: EPS32 * size };
}

/** Seeded rigid bones: Shoemake rotations and translations in [−1, 1]³, 16 numbers each. */
function randomBones(seed: number, count: number): number[] {
  const r = createRandom(seed);
  const out: number[] = [];
  const m = new Float64Array(16);
  const dq = new Float64Array(8);
  for (let j = 0; j < count; j++) {
    const u1 = r.next(), u2 = r.next(), u3 = r.next();
    const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
    const q = [a * Math.sin(2 * Math.PI * u2), a * Math.cos(2 * Math.PI * u2), b * Math.sin(2 * Math.PI * u3), b * Math.cos(2 * Math.PI * u3)];
    toMat4(m, fromRotationTranslation(dq, q, [r.range(-1, 1), r.range(-1, 1), r.range(-1, 1)]));
    // toMat4 writes 0/1 in the bottom row exactly: the matrix is rigid for fromMat4.
    out.push(...m);
  }
  return out;
}

/** Seeded influences: 1 to 4 distinct bones per vertex, convex Float32 weights by decreasing size, zeros after. */
function randomInfluences(seed: number, n: number, bones: number): { joints: number[]; weights: number[] } {
  const r = createRandom(seed);
  const joints: number[] = [], weights: number[] = [];
  for (let i = 0; i < n; i++) {
    const k = 1 + r.int(4);
    const picked: number[] = [];
    while (picked.length < k) {
      const j = r.int(bones);
      if (!picked.includes(j)) picked.push(j);
    }
    const raw = picked.map(() => r.range(0.05, 1)).sort((x, y) => y - x);
    const sum = raw.reduce((s, x) => s + x, 0);
    const w = raw.map((x) => Math.fround(x / sum));
    for (let s = 0; s < 4; s++) {
      joints.push(s < k ? picked[s] : 0);
      weights.push(s < k ? w[s] : 0);
    }
  }
  return { joints, weights };
}

test.describe('GPU skinning matches its CPU reference', () => {
  test(`LBS and DQS in the vertex shader against skinLBS / skinDQS: the lesson's limb at 179° and 181°, seeded bones (seed ${SEED})`, async ({ page }) => {
    const renderable = await openKit(page);
    expect(renderable, 'Float32 render targets (EXT_color_buffer_float)').toContain('float');
    const base = await page.evaluate(() => window.__kitSkinning!.memory());
    const limb = buildLimb(1.6);
    const positions = Array.from(limb.positions);
    const run = async (input: SkinInput, what: string) => {
      const out = await page.evaluate((i) => window.__kitSkinning!.skin(i), input);
      expect(out.positions).toHaveLength(input.positions.length);
      const cpu = reference(input, out.matrices, out.dualQuats);
      const { maxAbs, bound } = compare(out.positions, cpu);
      console.log(`${what}: max |GPU − CPU| ${maxAbs.toExponential(2)} (bound ${bound.toExponential(2)})`);
      expect(maxAbs, `${what}: max |GPU − CPU| = ${maxAbs}`).toBeLessThanOrEqual(bound);
      return { gpu: out.positions, cpu };
    };

    await test.step('the limb of the lesson, twisted by 179° and 181° (and bent by 40°)', async () => {
      const m = new Float64Array(16 * BONES);
      for (const [twist, bend] of [[179, 0], [181, 0], [179, 40], [181, 40]]) {
        for (const method of ['lbs', 'dqs'] as const) {
          const input = { method, positions, joints: Array.from(limb.joints), weights: Array.from(limb.weights), matrices: Array.from(boneMatrices(m, twist, bend)) };
          await run(input, `limb ${method} twist ${twist}° bend ${bend}°`);
        }
      }
    });

    await test.step('seeded rigid bones, 1 to 4 influences per vertex; DQS unchanged when bones’ dual quaternions are negated', async () => {
      const bones = 6;
      const matrices = randomBones(SEED, bones);
      const { joints, weights } = randomInfluences(SEED + 1, limb.vertexCount, bones);
      await run({ method: 'lbs', positions, joints, weights, matrices }, 'seeded LBS');
      const plain = await run({ method: 'dqs', positions, joints, weights, matrices }, 'seeded DQS');
      // Antipodality on the GPU: the blend flips the negated bones back, so the positions stay.
      const flipped = await run({ method: 'dqs', positions, joints, weights, matrices, negate: [0, 3, 4] }, 'seeded DQS, bones 0, 3, 4 negated');
      const { maxAbs, bound } = compare(flipped.gpu, plain.cpu);
      expect(maxAbs, 'negated dual quaternions give the same skinned positions').toBeLessThanOrEqual(bound);
    });

    expect(await page.evaluate(() => window.__kitSkinning!.memory())).toEqual(base);
  });
});
