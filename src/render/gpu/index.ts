/** GPU passes: render targets, fullscreen passes, the TAA chain, jitter and float readback. */
export { createTarget, precisionOf, renderablePrecisions, targetSupport, type TargetPrecision, type TargetSupport } from './targets';
export { FullscreenPass } from './pass';
export { FloatReadback } from './readback';
export { CameraJitter } from './jitter';
export { PingPong, TaaChain, createTaaResolvePass, type TaaChainOptions, type TaaUniforms } from './chain';
export { TaaScenePass, type TaaFrameState, type TaaWorld } from './taa-scene';
export { VelocityBlur, createVelocityBlurPass, type VelocityBlurUniforms } from './velocity-blur';
