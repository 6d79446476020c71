/**
 * Integrating a spin: turning an orientation by an angular velocity ω, one
 * fixed time step at a time, as a physics engine or an IMU's dead reckoning
 * does. The quaternion obeys q̇ = ½ ω q (ω as a pure quaternion (0, ω), in
 * world axes); three ways to advance it by dt:
 *
 * - exact for constant ω: q ← exp(½ ω dt) q, a rotation by |ω| dt;
 * - first order (explicit Euler): q ← q + ½ dt ω q, which makes |q| grow by
 *   √(1 + (|ω| dt / 2)²) each step;
 * - first order, then normalised: a rotation by 2·atan(|ω| dt / 2) a step,
 *   a little less than |ω| dt, so it lags behind.
 *
 * Quaternions are [x, y, z, w]; ω in radians per second; dt in seconds.
 */
import { createRandom, type Random } from './random';
import { multiply, normalize } from './quaternion';
import type { Simulation } from './simulation';

type Quat = Float64Array | number[];

const rot = new Float64Array(4);

/**
 * One exact step: out = exp(½ ω dt) ⊗ q.
 * @param omega angular velocity (rad/s) in world axes
 */
export function integrateExact(out: Quat, q: ArrayLike<number>, omega: ArrayLike<number>, dt: number): Quat {
  const rate = Math.hypot(omega[0], omega[1], omega[2]);
  const half = (rate * dt) / 2;
  // No spin: the rotation is the identity (and ω/|ω| is undefined).
  const k = rate > 0 ? Math.sin(half) / rate : dt / 2;
  rot[0] = omega[0] * k;
  rot[1] = omega[1] * k;
  rot[2] = omega[2] * k;
  rot[3] = Math.cos(half);
  return multiply(out, rot, q);
}

/**
 * One explicit Euler step: out = q + ½ dt (0, ω) ⊗ q. Not normalised.
 * @param omega angular velocity (rad/s) in world axes
 */
export function integrateEuler(out: Quat, q: ArrayLike<number>, omega: ArrayLike<number>, dt: number): Quat {
  const h = dt / 2;
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const ox = omega[0], oy = omega[1], oz = omega[2];
  // (0, ω) ⊗ q = (w ω + ω × v, −ω·v) with v = (x, y, z).
  out[0] = x + h * (w * ox + (oy * z - oz * y));
  out[1] = y + h * (w * oy + (oz * x - ox * z));
  out[2] = z + h * (w * oz + (ox * y - oy * x));
  out[3] = w - h * (ox * x + oy * y + oz * z);
  return out;
}

/** |q| after n Euler steps from a unit quaternion at a constant rate (rad/s): (1 + (rate·dt/2)²)^(n/2). */
export function eulerNormAfter(rate: number, dt: number, n: number): number {
  return Math.pow(1 + ((rate * dt) / 2) ** 2, n / 2);
}

/** Angle (rad) one normalised Euler step turns at a rate (rad/s): 2·atan(rate·dt/2), short of rate·dt. */
export function normalizedEulerStepAngle(rate: number, dt: number): number {
  return 2 * Math.atan((rate * dt) / 2);
}

/** What the spin figure varies. */
export interface SpinSetup {
  /** Unit spin axis, world frame. */
  axis: ArrayLike<number>;
  /** Spin rate, rad/s. */
  rate: number;
  /** Fixed step, s. */
  dt: number;
  /** Standard deviation of the gyroscope's noise on each axis, rad/s (0: a perfect sensor). */
  noise: number;
  seed: number;
}

export interface SpinState {
  /** The true orientation, integrated exactly with the true rate. */
  truth: Float64Array;
  /** Explicit Euler on the measured rate, never normalised. */
  euler: Float64Array;
  /** Explicit Euler on the measured rate, normalised after every step. */
  normalized: Float64Array;
  /** The measured rate of the last step (rad/s). */
  measured: Float64Array;
  /** The generator of the sensor noise (its state is part of the simulation's state). */
  random: Random;
}

/**
 * The spin as a fixed-step Simulation: from the identity, the truth turns at
 * the true rate; the two integrators see what a gyroscope would measure (the
 * true rate plus seeded Gaussian noise, drawn anew each step).
 */
export function spinSimulation(setup: Readonly<SpinSetup>): Simulation<SpinState> {
  const trueOmega = new Float64Array(3);
  const refresh = () => {
    trueOmega[0] = setup.axis[0] * setup.rate;
    trueOmega[1] = setup.axis[1] * setup.rate;
    trueOmega[2] = setup.axis[2] * setup.rate;
  };
  return {
    create: () => ({
      truth: new Float64Array(4),
      euler: new Float64Array(4),
      normalized: new Float64Array(4),
      measured: new Float64Array(3),
      random: createRandom(setup.seed),
    }),
    reset(s) {
      refresh();
      for (const q of [s.truth, s.euler, s.normalized]) q.set([0, 0, 0, 1]);
      s.measured.set(trueOmega);
      s.random.setState(createRandom(setup.seed).getState());
    },
    step(s) {
      integrateExact(s.truth, s.truth, trueOmega, setup.dt);
      for (let i = 0; i < 3; i++) s.measured[i] = trueOmega[i] + (setup.noise > 0 ? setup.noise * s.random.gaussian() : 0);
      integrateEuler(s.euler, s.euler, s.measured, setup.dt);
      integrateEuler(s.normalized, s.normalized, s.measured, setup.dt);
      normalize(s.normalized, s.normalized);
    },
    copy(d, s) {
      d.truth.set(s.truth);
      d.euler.set(s.euler);
      d.normalized.set(s.normalized);
      d.measured.set(s.measured);
      d.random.setState(s.random.getState());
    },
  };
}
