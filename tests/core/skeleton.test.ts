import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Bone, Matrix4 } from 'three';
import * as M4 from '../../src/core/mat4';
import * as V from '../../src/core/vec3';
import {
  checkParents,
  forwardKinematics,
  inverseBindMatrices,
  jointPositions,
  skinningMatrices,
} from '../../src/core/skeleton';
import { mulberry32 } from '../helpers/rng';
import { FC_PARAMS, SEED, expectClose } from '../helpers/tolerance';
import { shoemake } from '../helpers/quat';

// ---------------------------------------------------------------- helpers


/** Random rigid local matrices, 16 per joint, from a seeded generator. */
function randomLocals(n: number, rnd: () => number): Float64Array {
  const out = new Float64Array(16 * n);
  for (let j = 0; j < n; j++) {
    const q = shoemake(rnd(), rnd(), rnd());
    const m = M4.fromRotationTranslation(M4.create(), q, [rnd() * 2 - 1, rnd() * 2 - 1, rnd() * 2 - 1]);
    out.set(m, 16 * j);
  }
  return out;
}
const block = (a: Float64Array, j: number) => a.subarray(16 * j, 16 * j + 16);

/** The oracle: M_root(j) … M_parent(j) M_j, multiplied out by walking up to the root. */
function chainByHand(parents: ArrayLike<number>, local: Float64Array, j: number): Float64Array {
  let m = M4.copy(M4.create(), block(local, j)) as Float64Array;
  for (let p = parents[j]; p >= 0; p = parents[p]) m = M4.multiply(M4.create(), block(local, p), m) as Float64Array;
  return m;
}

/** Random parent arrays: parents[0] = −1, parents[j] in −1…j−1. */
const parentsArb = fc.integer({ min: 1, max: 12 }).chain((n) =>
  fc.tuple(...Array.from({ length: n }, (_, j) => (j === 0 ? fc.constant(-1) : fc.integer({ min: -1, max: j - 1 })))),
);

// ---------------------------------------------------------------- FK

describe('forwardKinematics', () => {
  it('a chain of three: world_2 = L0 L1 L2, multiplied out by hand', () => {
    const rnd = mulberry32(SEED);
    const local = randomLocals(3, rnd);
    const world = forwardKinematics(new Float64Array(48), [-1, 0, 1], local) as Float64Array;
    const l0 = block(local, 0);
    const l1 = block(local, 1);
    const l2 = block(local, 2);
    expectClose(block(world, 0), l0, 0);
    expectClose(block(world, 1), M4.multiply(M4.create(), l0, l1), 1e-15);
    expectClose(block(world, 2), M4.multiply(M4.create(), M4.multiply(M4.create(), l0, l1), l2), 1e-14);
  });
  it(`any tree agrees with the chain multiplied out by hand (seed ${SEED})`, () => {
    fc.assert(
      fc.property(parentsArb, fc.integer(), (parents, s) => {
        const local = randomLocals(parents.length, mulberry32(s));
        const world = forwardKinematics(new Float64Array(local.length), parents, local) as Float64Array;
        for (let j = 0; j < parents.length; j++) expectClose(block(world, j), chainByHand(parents, local, j), 1e-13);
      }),
      FC_PARAMS,
    );
  });
  it('out may alias local (in place, as per-frame code does)', () => {
    const local = randomLocals(5, mulberry32(SEED + 1));
    const parents = [-1, 0, 1, 0, 3];
    const expected = forwardKinematics(new Float64Array(80), parents, local);
    const inPlace = Float64Array.from(local);
    expect(forwardKinematics(inPlace, parents, inPlace)).toBe(inPlace);
    expectClose(inPlace, expected, 0);
  });
  it('agrees with three.js Bone.matrixWorld', () => {
    const rnd = mulberry32(SEED + 2);
    const parents = [-1, 0, 1, 1];
    const bones = parents.map(() => new Bone());
    const local = new Float64Array(64);
    parents.forEach((p, j) => {
      const q = shoemake(rnd(), rnd(), rnd());
      const t = [rnd(), rnd(), rnd()];
      bones[j].quaternion.set(q[0], q[1], q[2], q[3]);
      bones[j].position.set(t[0], t[1], t[2]);
      if (p >= 0) bones[p].add(bones[j]);
      local.set(M4.fromRotationTranslation(M4.create(), q, t), 16 * j);
    });
    bones[0].updateMatrixWorld(true);
    const world = forwardKinematics(new Float64Array(64), parents, local) as Float64Array;
    bones.forEach((b, j) => expectClose(block(world, j), b.matrixWorld.elements, 1e-14 * 10));
  });
  it('bad hierarchies: RangeError naming the joint', () => {
    const local = randomLocals(3, mulberry32(SEED));
    const out = new Float64Array(48);
    expect(() => forwardKinematics(out, [-1, 2, 0], local)).toThrow(/joint 1 has parent 2/);
    expect(() => forwardKinematics(out, [-1, 1, 0], local)).toThrow(/joint 1/); // its own parent
    expect(() => forwardKinematics(out, [0, 0, 1], local)).toThrow(/joint 0/);
    expect(() => forwardKinematics(out, [-1, 0.5, 1], local)).toThrow(RangeError);
    expect(() => forwardKinematics(out, [-1, -2, 1], local)).toThrow(RangeError);
    expect(() => forwardKinematics(out, [-1, 0, 1, 2], local)).toThrow(/local holds 48/);
    expect(checkParents(Int32Array.of(-1, 0, 0, -1, 3))).toBe(5);
  });
});

// ---------------------------------------------------------------- joint positions

describe('jointPositions: p_j = M₀ … M_j · 0, not M_j · p_{j−1}', () => {
  it('a quarter turn at the root, then one step along the bone', () => {
    // M₀ turns 90° about z; M₁ steps one unit along the parent's x axis.
    const local = new Float64Array(32);
    local.set(M4.fromRotation(M4.create(), [0, 0, 1], Math.PI / 2), 0);
    local.set(M4.fromTranslation(M4.create(), [1, 0, 0]), 16);
    const world = forwardKinematics(new Float64Array(32), [-1, 0], local);
    const p = jointPositions(new Float64Array(6), world);
    expectClose(p, [0, 0, 0, 0, 1, 0], 1e-15); // the step follows the turned frame: +y
    // The slides' order, p₁ = M₁ · p₀, ignores the root's turn and lands on +x instead.
    const p0 = V.transformMat4(V.create(), [0, 0, 0], local.subarray(0, 16));
    const slides = V.transformMat4(V.create(), p0, local.subarray(16, 32));
    expect(Array.from(slides)).toEqual([1, 0, 0]);
    expect(Math.abs(slides[0] - p[3])).toBeGreaterThan(0.5);
  });
  it('the translation column of each world matrix', () => {
    const local = randomLocals(4, mulberry32(SEED + 3));
    const world = forwardKinematics(new Float64Array(64), [-1, 0, 1, 2], local) as Float64Array;
    const p = jointPositions(new Float32Array(12), world);
    for (let j = 0; j < 4; j++) {
      const m = chainByHand([-1, 0, 1, 2], local, j);
      const o = M4.getTranslation(new Float64Array(3), m); // M₀…M_j · 0
      expectClose(p.subarray(3 * j, 3 * j + 3), o, 1e-6);
    }
    expect(() => jointPositions(new Float64Array(11), world)).toThrow(RangeError);
  });
});

// ---------------------------------------------------------------- skinning matrices

describe('skinningMatrices / inverseBindMatrices', () => {
  it('are the identity in the rest pose', () => {
    const parents = [-1, 0, 1];
    const local = randomLocals(3, mulberry32(SEED + 4));
    const rest = forwardKinematics(new Float64Array(48), parents, local);
    const inv = inverseBindMatrices(new Float64Array(48), rest);
    const c = skinningMatrices(new Float64Array(48), rest, inv) as Float64Array;
    for (let j = 0; j < 3; j++) expectClose(block(c, j), M4.create(), 1e-14);
  });
  it('C_j = world_j · inverseBind_j (three.js: bone.matrixWorld · boneInverse)', () => {
    const rnd = mulberry32(SEED + 5);
    const world = randomLocals(3, rnd);
    const inv = randomLocals(3, rnd);
    const c = skinningMatrices(new Float64Array(48), world, inv) as Float64Array;
    for (let j = 0; j < 3; j++) {
      const th = new Matrix4().fromArray(block(world, j)).multiply(new Matrix4().fromArray(block(inv, j)));
      expectClose(block(c, j), th.elements, 1e-14 * 10);
    }
    // out may alias either input
    const w2 = Float64Array.from(world);
    skinningMatrices(w2, w2, inv);
    expectClose(w2, c, 0);
    const i2 = Float64Array.from(inv);
    skinningMatrices(i2, world, i2);
    expectClose(i2, c, 0);
  });
  it('a singular rest matrix: RangeError naming the joint', () => {
    const rest = new Float64Array(32);
    rest.set(M4.create(), 0);
    rest.set(M4.fromScaling(M4.create(), [1, 0, 1]), 16);
    expect(() => inverseBindMatrices(new Float64Array(32), rest)).toThrow(/joint 1/);
    expect(() => skinningMatrices(new Float64Array(32), rest, new Float64Array(16))).toThrow(RangeError);
  });
});
