/**
 * Angles shared by every lesson: degree/radian factors and the one
 * azimuth–elevation convention of the course.
 *
 * Convention (y up, right-handed): azimuth is measured about +y, from +z
 * towards +x; elevation is measured from the xz-plane towards +y. So
 * (az, el) = (0, 0) is +z, (90°, 0) is +x, (any, 90°) is +y. The orbiting
 * cameras of the figures use the same convention.
 */

/** Radians per degree. */
export const DEG = Math.PI / 180;

/**
 * Unit direction for an azimuth and an elevation, written into out.
 * @param az azimuth in radians (any value)
 * @param el elevation in radians, in [−π/2, π/2]
 * @returns out = (cos el · sin az, sin el, cos el · cos az), always of length 1
 */
export function directionFromAzimuthElevation<T extends { [i: number]: number }>(out: T, az: number, el: number): T {
  const c = Math.cos(el);
  out[0] = c * Math.sin(az);
  out[1] = Math.sin(el);
  out[2] = c * Math.cos(az);
  return out;
}

/**
 * Wraps an angle in degrees into (−180, 180].
 * @param a degrees, finite
 */
export function wrapDegrees(a: number): number {
  const r = a - 360 * Math.floor((a + 180) / 360);
  // floor puts −180 itself at −180; the interval is open there.
  return r === -180 ? 180 : r;
}
