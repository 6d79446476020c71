/**
 * Colours shared by every figure, chosen to stay distinct for the common
 * colour-vision deficiencies (Okabe–Ito palette) and to read on the
 * light figure background.
 */
export const palette = {
  background: 0xf7f7f4,
  grid: 0xdedcd6,
  axis: 0x8a877f,
  ink: 0x23211d,
  muted: 0x9a968c,
  blue: 0x0072b2,
  orange: 0xe69f00,
  green: 0x009e73,
  vermillion: 0xd55e00,
  purple: 0xcc79a7,
  sky: 0x56b4e9,
  yellow: 0xf0e442,
} as const;

/** CSS form of a palette colour, for plots and HTML legends. */
export function css(color: number): string {
  return `#${color.toString(16).padStart(6, '0')}`;
}
