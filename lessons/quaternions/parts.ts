/**
 * What this lesson's figures share: the colours of the components, and the
 * pair of orbiting views (left plain, right tinted) that three of them show,
 * two of them over a chart laid out in pixels.
 */
import { split, tile, whole } from '../../src/render/figure';
import { View2D, View3D } from '../../src/render/view';
import { palette } from '../../src/render/theme';

/** Colours of the components s, x, y, z (x, y, z as the axes arrows). Indexed like the core layout [x, y, z, w]. */
export const COMPONENT_COLORS = [palette.vermillion, palette.green, palette.blue, palette.ink] as const;

/** Two views of the same camera pose side by side, the right one on a tinted background. */
export function viewPair(distance: number): [View3D, View3D] {
  return [new View3D(0.65, 0.4, distance), new View3D(0.65, 0.4, distance, palette.panel)];
}

/**
 * The pair side by side over a chart laid out in pixels (world units are CSS
 * px, y up, origin at its bottom left), which gets the bottom 1 − `top` of the height.
 */
export function pairOverChart(distance: number, top: number) {
  const views = viewPair(distance);
  const chart = new View2D(0, 1, 0, 1, palette.chartPanel, 'pixels');
  return {
    views,
    chart,
    /** Render order: the pair, then the chart. */
    all: [...views, chart],
    layout(width: number, height: number): void {
      // Always stacked (no aspect is wide enough), no gap: the chart's background separates them.
      const s = split(whole(width, height), top, Infinity, 0);
      tile(views, s.first, 'row', 0);
      chart.layout(s.second.x, s.second.y, s.second.width, s.second.height);
    },
  };
}
