/**
 * The limb skinned on the GPU, LBS and DQS side by side (or one of them):
 * the same geometry drawn by two materials whose vertex shaders skin it
 * (src/render/gpu/skinning.glsl). On every change of the pose or the
 * weights, each method's positions are also read back from the GPU and
 * compared with the CPU reference (src/core/skinning.ts on the same Float32
 * bones): the headings show the joint radius measured on the GPU pixels and
 * the largest GPU − CPU difference.
 */
import { BufferAttribute, BufferGeometry, LineBasicMaterial, LineSegments, Mesh, type Vector3 } from 'three';
import { DEG } from '../../src/core/angles';
import { skinDQS, skinLBS } from '../../src/core/skinning';
import { figureScene, isFiniteNumbers, split, whole } from '../../src/render/figure';
import { BoneUniforms, createSkinnedMaterial, SkinReadback, type SkinningMethod } from '../../src/render/gpu/skinning';
import type { SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { View3D } from '../../src/render/view';
import { formatNumber } from '../../src/ui/format';
import type { Params } from './params';
import { BONES, boneMatrices, buildLimb, childWeight, HALF_LENGTH, jointRadiusRatio, METHOD_NAME, RADIUS, RINGS, ringX, SEGMENTS, writeWeights } from './model';

export type LimbMode = 'twist' | 'elbow';

/** Half-extents the twist figure keeps in view, across and up, and how much nearer its near end comes (the limb is 4 long, radius 0.5, seen at an angle). */
const TWIST_FIT = [2.3, 1.1];

const METHOD_COLOR: Record<SkinningMethod, number> = { lbs: palette.vermillion, dqs: palette.blue };
const METHOD_TINT: Record<SkinningMethod, number> = { lbs: palette.tintVermillion, dqs: palette.tintBlue };

/** Bone angles of a figure: the twist figure shows twist and bend, the elbow figure its bend alone. */
function pose(mode: LimbMode, p: Readonly<Params>): [number, number] {
  return mode === 'twist' ? [p.twist, p.bend] : [0, p.elbow];
}

/** Largest |gpu − cpu| over the vertices (gpu RGBA per vertex, cpu xyz). */
function maxDifference(gpu: Float32Array, cpu: Float64Array, n: number): number {
  let d = 0;
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < 3; c++) {
      const e = Math.abs(gpu[4 * i + c] - cpu[3 * i + c]);
      if (!(e <= d)) d = e; // a NaN from the GPU counts as the largest
    }
  }
  return d;
}

/**
 * Draw with my code: blendDualQuaternions on the twist figure's two bones,
 * once per ring (a ring's vertices share their weights), in bone order with
 * the ring's Float32 weights. Bone 0 is the identity; bone 1 is written as
 * the turn q_z(bend)·q_x(twist) from the half angles, so past a twist of 180°
 * its real part has w < 0 and the blend must choose the sign itself.
 */
export function blendCalls(p: Readonly<Params>): unknown[][] {
  const calls: unknown[][] = [];
  const bones = [[0, 0, 0, 1, 0, 0, 0, 0], bendTwistDualQuat(p.twist, p.bend)];
  for (let r = 0; r < RINGS; r++) {
    const w1 = Math.fround(childWeight(ringX(r), p.width));
    calls.push([bones, [Math.fround(1 - w1), w1]]);
  }
  return calls;
}

/** The dual quaternion of C₁ = R_z(bend) R_x(twist) (no translation) from the half angles, w < 0 past a twist of 180°. */
export function bendTwistDualQuat(twistDeg: number, bendDeg: number): number[] {
  const ct = Math.cos((twistDeg * DEG) / 2), st = Math.sin((twistDeg * DEG) / 2);
  const cb = Math.cos((bendDeg * DEG) / 2), sb = Math.sin((bendDeg * DEG) / 2);
  // cos 90° is 6e-17 in floating point: snapped to 0, so a twist of 360° is exactly −1, as a check's case writes it.
  return [cb * st, sb * st, sb * ct, cb * ct, 0, 0, 0, 0].map((x) => (Math.abs(x) < 1e-15 ? 0 : x));
}

/**
 * The student's blend applied to (x, y, z) as a unit dual quaternion, with no
 * normalizing of its own (as a shader that trusts its blend would): the
 * sandwich r p r* + 2 (d r*)_vec, so a real part shorter than 1 shrinks the
 * ring by |r|². Writes out[o…o+2]; false when v is not 8 finite numbers.
 */
function applyStudent(out: Float32Array, o: number, v: unknown, x: number, y: number, z: number): boolean {
  if (!isFiniteNumbers(v, 8)) return false;
  const [rx, ry, rz, rw, dx, dy, dz, dw] = v as number[];
  const dot = rx * x + ry * y + rz * z, k = rw * rw - (rx * rx + ry * ry + rz * rz);
  out[o] = k * x + 2 * dot * rx + 2 * rw * (ry * z - rz * y) + 2 * (rw * dx - dw * rx + (ry * dz - rz * dy));
  out[o + 1] = k * y + 2 * dot * ry + 2 * rw * (rz * x - rx * z) + 2 * (rw * dy - dw * ry + (rz * dx - rx * dz));
  out[o + 2] = k * z + 2 * dot * rz + 2 * rw * (rx * y - ry * x) + 2 * (rw * dz - dw * rz + (rx * dy - ry * dx));
  return true;
}

/** Every other ring and every fourth line along the limb: the student's limb as a purple cage. */
function cageIndex(): Uint32Array {
  const seg: number[] = [];
  for (let r = 0; r < RINGS; r += 2) for (let s = 0; s < SEGMENTS; s++) seg.push(r * SEGMENTS + s, r * SEGMENTS + ((s + 1) % SEGMENTS));
  for (let r = 0; r + 1 < RINGS; r++) for (let s = 0; s < SEGMENTS; s += 4) seg.push(r * SEGMENTS + s, (r + 1) * SEGMENTS + s);
  return Uint32Array.from(seg);
}

export function createLimbScene(mode: LimbMode) {
  return (ctx: SceneContext<Params>) =>
    figureScene(ctx, (kit) => {
      const limb = buildLimb(ctx.params.width);
      const geometry = kit.own(new BufferGeometry());
      // BufferAttribute wraps the arrays (the typed subclasses would copy them), so writeWeights reaches the GPU.
      geometry.setAttribute('position', new BufferAttribute(limb.positions, 3));
      geometry.setAttribute('normal', new BufferAttribute(limb.normals, 3));
      geometry.setAttribute('uv', new BufferAttribute(limb.uvs, 2));
      const skinIndex = new BufferAttribute(limb.joints, 4);
      const skinWeight = new BufferAttribute(limb.weights, 4);
      geometry.setAttribute('skinIndex', skinIndex);
      geometry.setAttribute('skinWeight', skinWeight);
      geometry.setIndex(new BufferAttribute(limb.index, 1));

      const bones = new BoneUniforms(BONES);
      const matrices = new Float64Array(16 * BONES);
      const cpu = new Float64Array(limb.positions.length);
      const renderer = kit.stage.renderer;
      const panels = (['lbs', 'dqs'] as const).map((method) => {
        const view = new View3D(mode === 'twist' ? 0.55 : 0, mode === 'twist' ? 0.3 : 0.12, 7, METHOD_TINT[method]);
        const material = createSkinnedMaterial(method, bones, { color: METHOD_COLOR[method], stripeColor: palette.ink, stripes: 8 });
        const mesh = new Mesh(geometry, material);
        mesh.frustumCulled = false;
        view.scene.add(mesh);
        const readback = kit.own(new SkinReadback(renderer, geometry, method, bones));
        return { method, view, mesh, readback, gpuRadius: NaN, gpuError: NaN };
      });
      const views = panels.map((q) => q.view);

      // Draw with my code: the student's blended dual quaternions, one per ring, skin a purple cage over the faint DQS limb.
      let student: readonly unknown[] | null = null;
      let studentLabel = '';
      let studentBad = 0;
      const cagePositions = new Float32Array(3 * RINGS * SEGMENTS);
      const cageGeometry = kit.own(new BufferGeometry());
      const cageAttribute = new BufferAttribute(cagePositions, 3);
      cageGeometry.setAttribute('position', cageAttribute);
      cageGeometry.setIndex(new BufferAttribute(cageIndex(), 1));
      // Drawn over the reference, never hidden by it: a ring your blend pulls inside the tube stays in view.
      const cage = new LineSegments(cageGeometry, kit.own(new LineBasicMaterial({ color: palette.purple, depthTest: false, depthWrite: false })));
      cage.renderOrder = 1;
      cage.frustumCulled = false;
      cage.visible = false;
      const dqsPanel = panels[1];
      dqsPanel.view.scene.add(cage);
      const { baseColor, stripeColor } = dqsPanel.mesh.material.uniforms;
      const setColor = (v: Vector3, hex: number) => v.set(((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255);
      /** Skins the cage with the student's values (index-aligned with blendCalls: one per ring); counts the rings it could not use. */
      const skinCage = () => {
        studentBad = 0;
        const rest = limb.positions;
        for (let r = 0; r < RINGS; r++) {
          const v = student?.[r];
          for (let s = 0; s < SEGMENTS; s++) {
            const i = 3 * (r * SEGMENTS + s);
            if (applyStudent(cagePositions, i, v, rest[i], rest[i + 1], rest[i + 2])) continue;
            // A value it cannot use puts the ring on the joint, so it shows as a collapse there.
            cagePositions.fill(0, i, i + 3);
            if (s === 0) studentBad++;
          }
        }
        cageAttribute.needsUpdate = true;
      };
      kit.orbit(views);
      /** The twist, bend and blend width the GPU numbers were measured at. */
      const measured = [NaN, NaN, NaN];
      // A restored context has lost the readback's target: measure again.
      kit.stage.listen(renderer.domElement, 'webglcontextrestored', () => {
        measured[0] = NaN;
        kit.redraw();
      });

      let width = 0, height = 0;
      let show: Params['show'] = ctx.params.show;
      let weightsWidth = ctx.params.width;
      let fit = 2;
      /** Centres the posed limb in its views (the bent one's box moves with the bend) and fits its size. */
      const frame = (bend: number) => {
        const ex = HALF_LENGTH * Math.cos(bend * DEG), ey = HALF_LENGTH * Math.sin(bend * DEG);
        const x0 = Math.min(-HALF_LENGTH, ex) - RADIUS, x1 = Math.max(0, ex) + RADIUS;
        const y0 = -RADIUS, y1 = Math.max(0, ey) + RADIUS;
        for (const q of panels) q.mesh.position.set(-(x0 + x1) / 2, -(y0 + y1) / 2, 0);
        fit = 0.5 * Math.max(x1 - x0, y1 - y0) + 0.1;
      };
      const place = () => {
        const [a, b] = panels;
        if (show === 'both') {
          const s = split(whole(width, height), 0.5);
          a.view.layout(s.first.x, s.first.y, s.first.width, s.first.height);
          b.view.layout(s.second.x, s.second.y, s.second.width, s.second.height);
        } else {
          const [on, off] = show === 'lbs' ? [a, b] : [b, a];
          on.view.layout(0, 0, width, height);
          // Out of the canvas (the viewport is clipped away), and nothing drawn in it.
          off.view.layout(width, 0, 1, 1);
        }
        for (const q of panels) {
          q.mesh.visible = show === 'both' || show === q.method;
          const v = q.view;
          if (mode === 'elbow') {
            v.fitRadius = fit;
            v.layout(v.x, v.y, v.width, v.height);
          } else {
            // The straight limb is long and thin: fit its length across and its girth up and down,
            // so a wide, short view (a phone's stacked panels) shows it large.
            const tanY = Math.tan((v.camera.fov * DEG) / 2), tanX = tanY * (v.width / v.height);
            v.distance = Math.max(TWIST_FIT[0] / tanX, TWIST_FIT[1] / tanY) + 1.2;
            v.placeCamera();
          }
        }
      };

      /** GPU readback and the CPU reference of the current bones (on a change only). */
      const measureGpu = () => {
        for (const q of panels) {
          const gpu = q.readback.read(renderer);
          if (!gpu) {
            q.gpuRadius = q.gpuError = NaN;
            continue;
          }
          if (q.method === 'lbs') skinLBS(cpu, limb.positions, limb.joints, limb.weights, bones.matrices);
          else skinDQS(cpu, limb.positions, limb.joints, limb.weights, bones.dualQuats);
          q.gpuRadius = jointRadiusRatio(gpu, 4);
          q.gpuError = maxDifference(gpu, cpu, limb.vertexCount);
        }
      };

      return {
        views,
        gap: palette.grid,
        student(values, label) {
          student = mode === 'twist' ? values : null;
          studentLabel = label;
          cage.visible = student !== null;
          // The reference goes faint, its stripes too, so the purple cage leads.
          setColor(baseColor.value as Vector3, student ? palette.faintBlue : METHOD_COLOR.dqs);
          setColor(stripeColor.value as Vector3, student ? palette.grid : palette.ink);
          if (student) skinCage();
        },
        layout(w, h) {
          width = w;
          height = h;
          place();
        },
        draw(p) {
          if (p.show !== show) {
            show = p.show;
            place();
          }
          if (p.width !== weightsWidth) {
            weightsWidth = p.width;
            writeWeights(limb, p.width);
            skinIndex.needsUpdate = true;
            skinWeight.needsUpdate = true;
          }
          const [twist, bend] = pose(mode, p);
          if (mode === 'elbow' && bend !== measured[1]) {
            frame(bend);
            place();
          }
          // Orbiting redraws too: measure only a pose or weights not measured yet.
          if (twist !== measured[0] || bend !== measured[1] || p.width !== measured[2]) {
            measured[0] = twist;
            measured[1] = bend;
            measured[2] = p.width;
            bones.set(boneMatrices(matrices, twist, bend));
            measureGpu();
          }
          for (const q of panels) {
            if (!q.mesh.visible) continue;
            const gpu = q.gpuRadius === q.gpuRadius
              ? `GPU: joint r′/r = ${formatNumber(q.gpuRadius, 3)} · max |GPU − CPU| = ${q.gpuError.toExponential(1)}`
              : 'GPU readback unavailable (no float render target here, or the context is lost)';
            const mine = q === dqsPanel && student
              ? studentBad > 0
                ? ` · your ${studentLabel}: not 8 finite numbers at ${studentBad} of ${RINGS} rings (drawn at the joint)`
                : ` · purple: your ${studentLabel}, faint: the course's`
              : '';
            kit.labels.heading(q.view, METHOD_NAME[q.method], gpu + mine);
          }
          cage.position.copy(dqsPanel.mesh.position);
        },
      };
    });
}
