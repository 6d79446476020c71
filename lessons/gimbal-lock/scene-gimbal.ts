/**
 * A gimbal of three nested rings built for the chosen rotation order,
 * carrying an object. The outer ring turns on pins fixed to the base, the
 * middle ring on pins in the outer ring, the inner ring on pins in the middle
 * ring; the object sits in the inner ring. At gimbal lock the axes of the
 * outer and the inner ring line up: both are drawn thick, and labelled.
 *
 * A faint copy of the object shows where it was before the compensation δ
 * was applied: away from lock the two differ, at lock they coincide.
 */
import { CylinderGeometry, Group, Mesh, MeshBasicMaterial, MeshLambertMaterial, TorusGeometry, Vector3 } from 'three';
import { DEG } from '../../src/core/angles';
import { degreesOfFreedom, eulerToQuat, gimbalAxes, parseSequence } from '../../src/core/euler';
import { angleBetween } from '../../src/core/quaternion';
import { figureScene } from '../../src/render/figure';
import { axesArrows, orient, orientationMarker, translucent, View3D } from '../../src/render/gizmos3d';
import type { SceneContext } from '../../src/render/stage';
import { palette } from '../../src/render/theme';
import { formatDegrees } from '../../src/ui/format';
import { angleSlotOfRing, appliedAngles, axisLetterOfRing, ringFrames, sequenceOf, setAngles, type GimbalParams, type Ring } from './model';

/** Ring colours, outer → inner (Okabe–Ito: distinct for the common colour-vision deficiencies). */
export const RING_COLORS: readonly number[] = [palette.blue, palette.green, palette.vermillion];
const RADII = [1.5, 1.24, 0.98] as const;
const TUBE = 0.055;
/** How far past the outer ring the base pins reach. */
const BASE_REACH = 0.32;
const AXIS_THIN = 0.012;
/** At lock: the outer axis, long and thick; the inner axis on it, thicker and shorter (so the two never z-fight). */
const AXIS_OUTER_LOCKED = 0.028;
const AXIS_INNER_LOCKED = 0.048;
const LOCKED_REACH = RADII[0] + BASE_REACH + 0.3;
const OBJECT_SCALE = 0.52;
/** Below this angle (radians) the compensated object counts as "not moved". */
const SAME_ORIENTATION = 1e-6;

const Y = new Vector3(0, 1, 0);
const Z = new Vector3(0, 0, 1);
const BASIS = [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)];
const ORDINAL = ['1st', '2nd', '3rd'];
const RING_NAME = ['outer', 'middle', 'inner'];
/** A generous estimate of a label's width in CSS px (0.8rem text), to keep labels inside the canvas. */
const labelWidth = (text: string) => 8 + 6.8 * text.length;

interface RingParts {
  frame: Group;
  torus: Mesh;
  /** Thin line through the centre along the ring's own axis (thick at lock for the outer and inner ring). */
  axis: Mesh;
  /** Two pins on the ring's axis, from the ring out to its parent (or to the base). */
  pins: Mesh[];
}

export function createGimbalScene(ctx: SceneContext<GimbalParams>) {
  return figureScene(ctx, (kit) => {
    const { labels } = kit;
    const view = new View3D(0.75, 0.42, 6.4);
    const corner = new View3D(0.75, 0.42, 4.2);

    const rings: RingParts[] = [];
    for (let n = 0; n < 3; n++) {
      const color = RING_COLORS[n];
      const frame = new Group();
      const torus = new Mesh(new TorusGeometry(RADII[n], TUBE, 8, 56), new MeshLambertMaterial({ color }));
      const axis = new Mesh(new CylinderGeometry(1, 1, 1, 10), new MeshLambertMaterial({ color }));
      const pinMaterial = new MeshLambertMaterial({ color });
      const pins = [0, 1].map(() => new Mesh(new CylinderGeometry(0.035, 0.035, 1, 10), pinMaterial));
      frame.add(torus, axis, ...pins);
      view.scene.add(frame);
      rings.push({ frame, torus, axis, pins });
    }
    // The base: two fixed grey posts holding the outer ring's pins.
    const base = new Group();
    const posts = [0, 1].map(() => new Mesh(new CylinderGeometry(0.07, 0.07, 1, 12), new MeshLambertMaterial({ color: palette.axis })));
    base.add(...posts);
    view.scene.add(base);

    const object = orientationMarker(OBJECT_SCALE);
    // Where the object would be without δ, in its own colours.
    const before = translucent(orientationMarker(OBJECT_SCALE), 0.3);
    // A highlighter stroke along the shared axis at lock.
    const glow = new Mesh(
      new CylinderGeometry(1, 1, 1, 16, 1, true),
      new MeshBasicMaterial({ color: palette.yellow, transparent: true, opacity: 0.6, depthWrite: false }),
    );
    glow.renderOrder = 2;
    view.scene.add(object, before, glow);
    corner.scene.add(axesArrows(1));
    kit.orbit([view, corner]);

    const angles = new Float64Array(3);
    const original = new Float64Array(3);
    const qOuter = new Float64Array(4);
    const qMiddle = new Float64Array(4);
    const qInner = new Float64Array(4);
    const qOriginal = new Float64Array(4);
    const frames = [qOuter, qMiddle, qInner];
    const worldAxes = new Float64Array(9);
    const v = new Vector3();
    const px = [0, 0];
    const ringText = ['', '', ''];
    const shortText = ['', '', ''];
    let w = 0;

    /** Places a cylinder of unit height along local unit axis `dir`, centred at `c`·dir, of radius r and length len. */
    const placeAlong = (mesh: Mesh, dir: Vector3, c: number, r: number, len: number) => {
      mesh.quaternion.setFromUnitVectors(Y, dir);
      mesh.position.copy(dir).multiplyScalar(c);
      mesh.scale.set(r, len, r);
    };

    return {
      views: [view, corner],
      layout(width, height) {
        w = width;
        view.layout(0, 0, width, height);
        const s = Math.round(Math.min(width, height) * 0.26);
        corner.layout(0, height - s, s, s);
      },
      draw(p) {
        const seq = sequenceOf(p);
        const info = parseSequence(seq);
        appliedAngles(angles, p);
        setAngles(original, p);
        ringFrames(qOuter, qMiddle, qInner, angles, seq);
        const locked = degreesOfFreedom(angles, seq) === 2;
        gimbalAxes(worldAxes, angles, seq);

        for (let n = 0 as Ring; n < 3; n = (n + 1) as Ring) {
          const r = rings[n];
          const own = BASIS[info.intrinsicAxes[n]];
          // Ring planes: the outer ring holds the middle ring's pins, the middle
          // ring the inner ring's, so ring n lies in the plane of its own axis and
          // the next one's (the inner ring: its axis and the outer one's).
          // At zero angles the three rings are mutually perpendicular.
          const normal = BASIS[info.intrinsicAxes[(n + 2) % 3]];
          r.torus.quaternion.setFromUnitVectors(Z, normal);
          orient(r.frame, frames[n]);
          const reach = n === 0 ? RADII[0] + BASE_REACH : RADII[n - 1];
          if (locked && n === 0) placeAlong(r.axis, own, 0, AXIS_OUTER_LOCKED, 2 * LOCKED_REACH);
          else if (locked && n === 2) placeAlong(r.axis, own, 0, AXIS_INNER_LOCKED, 2 * (RADII[1] + 0.05));
          else placeAlong(r.axis, own, 0, AXIS_THIN, 2 * reach);
          // Pins span from this ring to its parent ring (the outer ring's reach the base posts).
          const pinIn = RADII[n] - TUBE;
          const pinOut = n === 0 ? RADII[0] + BASE_REACH * 0.6 : RADII[n - 1] + TUBE;
          placeAlong(r.pins[0], own, (pinIn + pinOut) / 2, 1, pinOut - pinIn);
          v.copy(own).negate();
          placeAlong(r.pins[1], v, (pinIn + pinOut) / 2, 1, pinOut - pinIn);
          const slot = angleSlotOfRing(seq, n);
          const value = formatDegrees(Math.round(angles[slot] / DEG));
          // With a compensation the ring turns to the slider's angle plus or minus δ: say so, so the two numbers agree.
          const shift = Math.round((angles[slot] - original[slot]) / DEG);
          const withDelta = shift === 0 ? '' : ` (slider ${formatDegrees(Math.round(original[slot] / DEG))} ${shift > 0 ? '+' : '−'} δ)`;
          ringText[n] = `${RING_NAME[n]}: ${axisLetterOfRing(seq, n)} · ${ORDINAL[slot]} angle ${value}${withDelta}`;
          shortText[n] = `${axisLetterOfRing(seq, n)} · ${ORDINAL[slot]} ${value}${shift === 0 ? '' : shift > 0 ? ' (+δ)' : ' (−δ)'}`;
        }
        // Base posts along the outer axis (a world axis: it never moves).
        const outerAxis = BASIS[info.intrinsicAxes[0]];
        // The highlighter lies along the shared line of the outer and inner axes (gimbalAxes, world space).
        glow.visible = locked;
        placeAlong(glow, v.set(worldAxes[0], worldAxes[1], worldAxes[2]), 0, 0.1, 2 * LOCKED_REACH);
        placeAlong(posts[0], outerAxis, RADII[0] + BASE_REACH * 0.8, 1, BASE_REACH);
        v.copy(outerAxis).negate();
        placeAlong(posts[1], v, RADII[0] + BASE_REACH * 0.8, 1, BASE_REACH);

        orient(object, qInner);
        eulerToQuat(qOriginal, original, seq);
        orient(before, qOriginal);
        const deltaOn = p.comp !== 0;
        const moved = angleBetween(qInner, qOriginal) > SAME_ORIENTATION;
        before.visible = deltaOn && moved;

        for (let n = 0; n < 3; n++) {
          // A point on the ring halfway between its pins and the next ring's pins.
          const a = BASIS[info.intrinsicAxes[n]];
          const b = BASIS[info.intrinsicAxes[(n + 1) % 3]];
          // The middle ring's label goes on the opposite side, so that it stays clear of the outer ring's when the two
          // rings lie in one plane (at lock).
          v.copy(a).add(b).normalize().multiplyScalar((n === 1 ? -1 : 1) * (RADII[n] + TUBE)).applyQuaternion(rings[n].frame.quaternion);
          view.toPixel(px, v);
          const text = w < 520 ? shortText[n] : ringText[n];
          labels.add(text, Math.min(px[0] + 6, w - labelWidth(text)), px[1] - 6);
        }
        labels.add(locked ? 'gimbal lock: 2 degrees of freedom' : '3 degrees of freedom', view.x + 8, view.y + 8, 'title');
        let line = view.y + 26;
        if (locked) {
          const lockText = `highlighted: the ${RING_NAME[0]} ${axisLetterOfRing(seq, 0)} and ${RING_NAME[2]} ${axisLetterOfRing(seq, 2)} axes coincide`;
          labels.add(w < 520 ? 'the thick axes coincide' : lockText, view.x + 8, line);
          line += 18;
        }
        if (deltaOn) {
          const still = w < 520 ? 'δ: the object did not move' : 'δ turned the rings; the object did not move';
          labels.add(moved ? 'faint: the object before δ' : still, view.x + 8, line, 'muted');
        }
        // Axis names in the corner view.
        for (let i = 0; i < 3; i++) labels.at(corner, 'xyz'[i], i === 0 ? 1.25 : 0, i === 1 ? 1.25 : 0, i === 2 ? 1.25 : 0, -4, -7, 'muted');
      },
    };
  });
}
