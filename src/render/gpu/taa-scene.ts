/**
 * The TAA lesson's world rendered on the GPU, as a real TAA pipeline draws
 * it: each frame a colour pass with the projection jittered by a sub-pixel
 * offset (CameraJitter → core jitterProjection), and a velocity pass from the
 * unjittered current and previous model-view-projection matrices (current −
 * previous window position, px, 2 channels, GL order: y up). The CPU
 * reference is renderFrame() in lessons/taa/model.ts; both evaluate the same
 * shapes per sample (taa-world.frag.glsl against colourAt()).
 *
 * World space: x = screen x + pan, y = height − screen y (y up, so the
 * orthographic camera shows x ∈ [pan, pan + width], y ∈ [0, height] and GL's
 * row 0 is the screen's bottom row). Each fragment finds the world point it
 * samples from its window position (taa-world-position.glsl). The wall is a
 * quad that follows the camera, a window onto a surface fixed in the world:
 * its pattern comes from the world position and its previous model matrix is
 * its current one. The disc is a quad cut to the exact circle by its
 * fragment shader.
 *
 * `scene` and `camera` are public and the colour materials use three's own
 * projectionMatrix/modelViewMatrix, so another renderer of the scene (three's
 * TAARenderPass with camera.setViewOffset) draws the same picture.
 */
import {
  FloatType,
  GLSL3,
  HalfFloatType,
  Matrix4,
  Mesh,
  NearestFilter,
  NoColorSpace,
  OrthographicCamera,
  PlaneGeometry,
  RawShaderMaterial,
  RGFormat,
  Scene,
  Uniform,
  Vector2,
  Vector3,
  Vector4,
  WebGLRenderTarget,
  type Camera,
  type Material,
  type Object3D,
  type WebGLRenderer,
} from 'three';
import { CameraJitter } from './jitter';
import { createTarget, targetSupport, type TargetPrecision, type TargetSupport } from './targets';
import worldPosition from './taa-world-position.glsl?raw';
import worldVertex from './taa-world.vert.glsl?raw';
import worldFragment from './taa-world.frag.glsl?raw';
import velocityVertex from './taa-velocity.vert.glsl?raw';
import velocityFragment from './taa-velocity.frag.glsl?raw';

/** The world's numbers (lessons/taa/model.ts WORLD): screen px, y down; colours RGB in [0, 1]. */
export interface TaaWorld {
  width: number;
  height: number;
  disc: { radius: number; y: number };
  block: { period: number; x0: number; x1: number; y0: number; y1: number };
  stripes: { period: number; width: number; slant: number };
  colours: { wall: ArrayLike<number>; stripe: ArrayLike<number>; block: ArrayLike<number>; disc: ArrayLike<number> };
}

/** One frame's positions (screen px, y down), now and one frame before, and its jitter (px, y down, each in (−½, ½)). */
export interface TaaFrameState {
  pan: number;
  discX: number;
  previousPan: number;
  previousDiscX: number;
  jitterX: number;
  jitterY: number;
}

/** Margin (px) of the wall quad beyond the view, so a sub-pixel jitter never shows its edge. */
const MARGIN = 2;
const CAMERA_Z = 10;

const v3 = (c: ArrayLike<number>) => new Vector3(c[0], c[1], c[2]);

export class TaaScenePass {
  readonly width: number;
  readonly height: number;
  readonly scene = new Scene();
  readonly camera: OrthographicCamera;
  /** Colour: float where renderable, else half (else 8-bit), see `support`. */
  readonly support: TargetSupport;
  readonly colour: WebGLRenderTarget;
  /** Velocity (RG, float or half); null when the browser renders to neither (the caller uploads a CPU copy). */
  readonly velocity: WebGLRenderTarget | null;
  private readonly velocityScene = new Scene();
  private readonly wallGeometry: PlaneGeometry;
  private readonly discGeometry: PlaneGeometry;
  private readonly wallMaterial: RawShaderMaterial;
  private readonly discMaterial: RawShaderMaterial;
  private readonly wallVelocityMaterial: RawShaderMaterial;
  private readonly discVelocityMaterial: RawShaderMaterial;
  private readonly wall: Mesh;
  private readonly disc: Mesh;
  private readonly wallVelocity: Mesh;
  private readonly discVelocity: Mesh;
  private readonly jitter = new CameraJitter();
  private readonly discWorldY: number;
  private readonly previousView = new Matrix4();
  private readonly previousDiscModel = new Matrix4();
  private jitterX = 0;
  private jitterY = 0;

  constructor(renderer: WebGLRenderer, world: TaaWorld) {
    const { width: w, height: h } = world;
    if (!(Number.isInteger(w) && Number.isInteger(h) && w > 0 && h > 0)) throw new Error(`TaaScenePass: the frame must be a positive whole number of pixels, got ${w} × ${h}`);
    if (!(world.disc.radius > 0)) throw new Error(`TaaScenePass: the disc radius must be positive, got ${world.disc.radius}`);
    this.width = w;
    this.height = h;
    this.camera = new OrthographicCamera(0, w, h, 0, 0.1, 2 * CAMERA_Z);
    this.camera.position.set(0, 0, CAMERA_Z);
    this.support = targetSupport(renderer, 'float');
    this.colour = createTarget(w, h, this.support.precision);
    this.velocity = this.support.precision === 'byte' ? null : createVelocityTarget(w, h, this.support.precision);

    const c = world.colours;
    const shared = {
      height: new Uniform(h),
      discRadius: new Uniform(world.disc.radius),
      blockBox: new Uniform(new Vector4(world.block.x0, world.block.x1, world.block.y0, world.block.y1)),
      blockPeriod: new Uniform(world.block.period),
      stripes: new Uniform(new Vector3(world.stripes.period, world.stripes.width, world.stripes.slant)),
      wallColour: new Uniform(v3(c.wall)),
      stripeColour: new Uniform(v3(c.stripe)),
      blockColour: new Uniform(v3(c.block)),
      discColour: new Uniform(v3(c.disc)),
    };
    const colourMaterial = (shape: number, name: string) =>
      new RawShaderMaterial({
        name,
        glslVersion: GLSL3,
        vertexShader: worldVertex,
        fragmentShader: worldPosition + worldFragment,
        uniforms: { ...shared, ...fragmentWorld(), shape: new Uniform(shape) },
        // Drawn in order (wall, then disc), no depth buffer needed.
        depthTest: false,
        depthWrite: false,
      });
    const velocityMaterial = (discRadius: number, name: string) =>
      new RawShaderMaterial({
        name,
        glslVersion: GLSL3,
        vertexShader: velocityVertex,
        fragmentShader: worldPosition + velocityFragment,
        uniforms: {
          ...fragmentWorld(),
          previousModelViewProjection: new Uniform(new Matrix4()),
          size: new Uniform(new Vector2(w, h)),
          discRadius: new Uniform(discRadius),
        },
        depthTest: false,
        depthWrite: false,
      });
    this.wallMaterial = colourMaterial(0, 'TaaWorldWall');
    this.discMaterial = colourMaterial(1, 'TaaWorldDisc');
    this.wallVelocityMaterial = velocityMaterial(0, 'TaaVelocityWall');
    this.discVelocityMaterial = velocityMaterial(world.disc.radius, 'TaaVelocityDisc');
    this.wallGeometry = new PlaneGeometry(w + 2 * MARGIN, h + 2 * MARGIN);
    // One pixel beyond the circle on each side: the shader cuts the exact circle.
    const side = 2 * world.disc.radius + 2;
    this.discGeometry = new PlaneGeometry(side, side);
    this.wall = this.mesh(this.scene, this.wallGeometry, this.wallMaterial, 0);
    this.disc = this.mesh(this.scene, this.discGeometry, this.discMaterial, 1);
    this.wallVelocity = this.mesh(this.velocityScene, this.wallGeometry, this.wallVelocityMaterial, 0);
    this.discVelocity = this.mesh(this.velocityScene, this.discGeometry, this.discVelocityMaterial, 1);
    this.discWorldY = h - world.disc.y;
    this.setFrame({ pan: 0, discX: w / 2, previousPan: 0, previousDiscX: w / 2, jitterX: 0, jitterY: 0 });
  }

  private mesh(scene: Scene, geometry: PlaneGeometry, material: RawShaderMaterial, order: number): Mesh {
    const m = new Mesh(geometry, material);
    m.renderOrder = order;
    m.frustumCulled = false;
    m.onBeforeRender = setFragmentWorld;
    scene.add(m);
    return m;
  }

  /** Places the camera and the disc for one frame and keeps the previous frame's matrices for the velocity pass. */
  setFrame(s: TaaFrameState): void {
    const { pan, discX, previousPan, previousDiscX, jitterX, jitterY } = s;
    if (!(Number.isFinite(pan) && Number.isFinite(discX) && Number.isFinite(previousPan) && Number.isFinite(previousDiscX) && Number.isFinite(jitterX) && Number.isFinite(jitterY))) {
      throw new Error('TaaScenePass.setFrame: every position and jitter must be a finite number');
    }
    const cx = this.width / 2;
    const cy = this.height / 2;
    // The previous frame: camera and disc where they were (unjittered).
    this.camera.position.x = previousPan;
    this.camera.updateMatrixWorld();
    this.previousView.copy(this.camera.matrixWorldInverse);
    this.disc.position.set(previousDiscX + previousPan, this.discWorldY, 1);
    this.disc.updateMatrixWorld();
    this.previousDiscModel.copy(this.disc.matrixWorld);
    // This frame.
    this.camera.position.x = pan;
    this.camera.updateMatrixWorld();
    place(this.wall, pan + cx, cy, 0);
    place(this.wallVelocity, pan + cx, cy, 0);
    place(this.disc, discX + pan, this.discWorldY, 1);
    place(this.discVelocity, discX + pan, this.discWorldY, 1);
    const proj = this.camera.projectionMatrix;
    // The wall's surface is fixed in the world: its previous model matrix is the current one.
    (this.wallVelocityMaterial.uniforms.previousModelViewProjection.value as Matrix4)
      .multiplyMatrices(proj, this.previousView)
      .multiply(this.wall.matrixWorld);
    (this.discVelocityMaterial.uniforms.previousModelViewProjection.value as Matrix4)
      .multiplyMatrices(proj, this.previousView)
      .multiply(this.previousDiscModel);
    this.jitterX = jitterX;
    this.jitterY = jitterY;
  }

  /** The colour pass (jittered) into `colour`, then the velocity pass (unjittered) into `velocity`. */
  render(renderer: WebGLRenderer): void {
    const previous = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    // The wall covers every pixel: nothing to clear.
    renderer.autoClear = false;
    // A sample point moved by (jx, jy) (y down) is the image moved by (−jx, +jy) in GL's y-up window.
    this.jitter.apply(this.camera, -this.jitterX, this.jitterY, this.width, this.height);
    try {
      renderer.setRenderTarget(this.colour);
      renderer.render(this.scene, this.camera);
    } finally {
      this.jitter.restore();
    }
    if (this.velocity) {
      renderer.setRenderTarget(this.velocity);
      renderer.render(this.velocityScene, this.camera);
    }
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
  }

  dispose(): void {
    this.jitter.restore();
    this.colour.dispose();
    this.velocity?.dispose();
    this.wallGeometry.dispose();
    this.discGeometry.dispose();
    this.wallMaterial.dispose();
    this.discMaterial.dispose();
    this.wallVelocityMaterial.dispose();
    this.discVelocityMaterial.dispose();
  }
}

/** The uniforms of taa-world-position.glsl, one set per material. */
function fragmentWorld() {
  return { viewport: new Uniform(new Vector4(0, 0, 1, 1)), clipToWorld: new Uniform(new Matrix4()) };
}

/**
 * Before each draw, with the camera as it renders (jittered, or another
 * renderer's view offset): the viewport and the inverse of projection × view.
 */
function setFragmentWorld(renderer: WebGLRenderer, _scene: Object3D, camera: Camera, _geometry: unknown, material: Material): void {
  const u = (material as RawShaderMaterial).uniforms;
  renderer.getCurrentViewport(u.viewport.value as Vector4);
  (u.clipToWorld.value as Matrix4).multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).invert();
}

function place(m: Mesh, x: number, y: number, z: number): void {
  m.position.set(x, y, z);
  m.updateMatrixWorld();
}

/** A two-channel float (or half) target: texel-exact, no depth. */
function createVelocityTarget(width: number, height: number, precision: Exclude<TargetPrecision, 'byte'>): WebGLRenderTarget {
  return new WebGLRenderTarget(width, height, {
    type: precision === 'float' ? FloatType : HalfFloatType,
    format: RGFormat,
    minFilter: NearestFilter,
    magFilter: NearestFilter,
    generateMipmaps: false,
    depthBuffer: false,
    stencilBuffer: false,
    colorSpace: NoColorSpace,
  });
}
