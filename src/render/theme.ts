/**
 * Colours shared by every figure, chosen to stay distinct for the common
 * colour-vision deficiencies (Okabe–Ito palette). Two themes: light, and a
 * dark one for readers whose system asks for it (prefers-color-scheme), with
 * the hues kept and the lightness turned so every colour keeps its contrast
 * against its own background (tests/render/theme.test.ts). Scenes read
 * `palette` when they are built, so a page follows the theme it loaded with.
 */
export const lightPalette = {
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
  // Backgrounds set apart from `background`: a second view beside the first, a chart strip under views.
  panel: 0xf1f0ea,
  chartPanel: 0xefede6,
  // View backgrounds tinted with a hue, so a view names its method by colour.
  tintVermillion: 0xfbf1ea,
  tintGreen: 0xeaf5f0,
  tintBlue: 0xeaf1f7,
  // Faint strokes in a hue: guides behind the lines, as faint as the grid.
  faintGreen: 0xcfe3da,
  faintBlue: 0xd3e4f1,
  // Plots (src/ui/plots.ts): axes with their tick labels, and grid lines.
  plotAxis: 0x3b3932,
  plotGrid: 0xe5e3dd,
} as const;

export type Palette = { readonly [K in keyof typeof lightPalette]: number };

export const darkPalette: Palette = {
  background: 0x1d1c1a,
  grid: 0x3a3833,
  axis: 0x8f8b82,
  ink: 0xf4f2ec,
  muted: 0x8a867c,
  blue: 0x3fa2e6,
  orange: 0xe69f00,
  green: 0x1fb98c,
  vermillion: 0xf0751f,
  purple: 0xd98cb8,
  sky: 0x7cc6f0,
  yellow: 0xf0e442,
  panel: 0x272623,
  chartPanel: 0x2a2925,
  tintVermillion: 0x2c221c,
  tintGreen: 0x1c2a24,
  tintBlue: 0x1c2530,
  faintGreen: 0x2a463a,
  faintBlue: 0x293f54,
  plotAxis: 0xd6d2c8,
  plotGrid: 0x33312d,
};

/** The reader's theme when this module loaded: dark where the system prefers it (never in Node). */
export const theme: 'light' | 'dark' =
  typeof window !== 'undefined' && window.matchMedia?.('(prefers-color-scheme: dark)').matches ? 'dark' : 'light';

export const palette: Palette = theme === 'dark' ? darkPalette : lightPalette;

/** CSS form of a palette colour, for plots and HTML legends. */
export function css(color: number): string {
  return `#${color.toString(16).padStart(6, '0')}`;
}

/** WCAG relative luminance of a 0xrrggbb colour. */
export function luminance(color: number): number {
  const lin = (c: number) => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * lin((color >> 16) & 255) + 0.7152 * lin((color >> 8) & 255) + 0.0722 * lin(color & 255);
}

/** WCAG contrast ratio of two colours, 1 to 21. */
export function contrast(a: number, b: number): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi + 0.05) / (lo + 0.05);
}
