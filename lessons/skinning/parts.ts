/**
 * Pieces both skinning figures use: a skinned character drawn as one mesh
 * whose positions, normals and colours the scene rewrites (no allocation),
 * and the heat-map colours from the theme.
 */
import { Color, Group, Mesh, MeshLambertMaterial, type BufferAttribute } from 'three';
import { characterGeometry } from '../../src/render/character';
import { palette, theme } from '../../src/render/theme';
import { rampColor, skinCharacter, type Character, type Influences, type SkinPose } from './model';

const linear = (hex: number) => {
  const c = new Color(hex);
  return [c.r, c.g, c.b];
};

/**
 * The ramp's three stops (linear RGB): no weight in the neutral grid colour,
 * then sky and blue ordered so that lightness moves away from the
 * background as the weight grows (darker in the light theme, lighter in the dark).
 */
export const RAMP = (() => {
  const zero = linear(palette.grid);
  const [mid, full] = theme === 'dark' ? [linear(palette.blue), linear(palette.sky)] : [linear(palette.sky), linear(palette.blue)];
  return { zero, mid, full };
})();

/** One drawn character: its mesh in a group (offset by the scene) and attribute arrays to write. */
export class SkinnedCharacter {
  readonly group = new Group();
  readonly mesh: Mesh;
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly colors: Float32Array;
  private readonly plain = new Color();

  constructor(readonly c: Character, color?: number) {
    const geometry = characterGeometry(c.mesh);
    this.positions = geometry.attributes.position.array as Float32Array;
    this.normals = geometry.attributes.normal.array as Float32Array;
    this.colors = geometry.attributes.color.array as Float32Array;
    this.mesh = new Mesh(geometry, new MeshLambertMaterial({ vertexColors: true }));
    this.mesh.frustumCulled = false;
    this.group.add(this.mesh);
    if (color !== undefined) this.fill(color);
  }

  /** Every vertex in one colour. */
  fill(hex: number): void {
    this.plain.setHex(hex);
    for (let i = 0; i < this.c.mesh.vertexCount; i++) {
      this.colors[3 * i] = this.plain.r;
      this.colors[3 * i + 1] = this.plain.g;
      this.colors[3 * i + 2] = this.plain.b;
    }
    this.touch('color');
  }

  /** The heat map of joint j's weight. */
  heat(inf: Influences, j: number): void {
    for (let i = 0; i < this.c.mesh.vertexCount; i++) {
      let w = 0;
      for (let k = 0; k < 4; k++) if (inf.joints[4 * i + k] === j) w += inf.weights[4 * i + k];
      rampColor(this.colors, 3 * i, w, RAMP.zero, RAMP.mid, RAMP.full);
    }
    this.touch('color');
  }

  /** Skins the mesh by LBS into the drawn attributes. */
  skin(inf: Influences, pose: Readonly<SkinPose>): void {
    skinCharacter(this.c, inf, pose, this.positions, this.normals);
    this.touch('position');
    this.touch('normal');
  }

  /** The rest pose, unskinned. */
  rest(): void {
    this.positions.set(this.c.mesh.positions);
    this.normals.set(this.c.mesh.normals);
    this.touch('position');
    this.touch('normal');
  }

  private touch(name: 'position' | 'normal' | 'color'): void {
    (this.mesh.geometry.attributes[name] as BufferAttribute).needsUpdate = true;
  }
}
