/**
 * A fullscreen pass: one triangle that covers the viewport, drawn with a
 * RawShaderMaterial (GLSL 3.00, sources from .glsl files) into a render
 * target or the canvas. Each fragment usually works on one texel
 * (texelFetch at gl_FragCoord), so the target must match the inputs' size.
 */
import {
  BufferGeometry,
  Float32BufferAttribute,
  GLSL3,
  Mesh,
  OrthographicCamera,
  RawShaderMaterial,
  type IUniform,
  type WebGLRenderTarget,
  type WebGLRenderer,
} from 'three';
import vertexShader from './fullscreen.vert.glsl?raw';

// The camera is never used by a raw shader, but renderer.render needs one.
const camera = new OrthographicCamera();

export class FullscreenPass<U extends Record<string, IUniform> = Record<string, IUniform>> {
  readonly material: RawShaderMaterial;
  readonly uniforms: U;
  private readonly geometry = new BufferGeometry();
  private readonly mesh: Mesh;

  /** @param fragmentShader GLSL 3.00 source without #version (three adds it) */
  constructor(fragmentShader: string, uniforms: U, name = 'FullscreenPass') {
    this.geometry.setAttribute('position', new Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
    this.uniforms = uniforms;
    this.material = new RawShaderMaterial({
      name,
      glslVersion: GLSL3,
      vertexShader,
      fragmentShader,
      uniforms,
      depthTest: false,
      depthWrite: false,
    });
    this.mesh = new Mesh(this.geometry, this.material);
    this.mesh.frustumCulled = false;
  }

  /** Draws into `target` (null: the canvas), leaving the renderer's target and autoClear as they were. */
  render(renderer: WebGLRenderer, target: WebGLRenderTarget | null): void {
    const previous = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    // Every pixel is overwritten: clearing first would only cost time.
    renderer.autoClear = false;
    renderer.setRenderTarget(target);
    renderer.render(this.mesh, camera);
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
  }

  dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
