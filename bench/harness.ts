/**
 * A tiny benchmark harness: time per operation, measured against peers in the
 * same run, printed as a table with ratios. Benchmarks are never tests.
 */

export interface BenchResult {
  name: string;
  nsPerOp: number;
}

/** Keeps results alive so the JIT cannot drop the measured work. */
export let sink = 0;
export function consume(x: number): void {
  sink += x;
}

/**
 * Runs fn(i) in batches until at least minMs elapsed, after a warm-up, and
 * returns the median ns per call over 7 rounds.
 */
export function measure(name: string, fn: (i: number) => void, minMs = 60): BenchResult {
  let batch = 64;
  // Warm-up and batch sizing: grow until one batch takes ~minMs / 7.
  for (;;) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i++) fn(i);
    const dt = performance.now() - t0;
    if (dt > minMs / 7 || batch > 1 << 26) break;
    batch *= 2;
  }
  const rounds: number[] = [];
  for (let r = 0; r < 7; r++) {
    const t0 = performance.now();
    for (let i = 0; i < batch; i++) fn(i);
    rounds.push(((performance.now() - t0) * 1e6) / batch);
  }
  rounds.sort((a, b) => a - b);
  return { name, nsPerOp: rounds[3] };
}

/** Prints a markdown table; `ratio` is time / fastest in the group (1.00 = fastest). */
export function printGroup(title: string, results: BenchResult[], extra: Record<string, string[]> = {}): void {
  const fastest = Math.min(...results.map((r) => r.nsPerOp));
  const extraKeys = Object.keys(extra);
  const header = ['implementation', 'ns/op', 'ratio to fastest', ...extraKeys];
  const rows = results.map((r, i) => [
    r.name,
    r.nsPerOp.toFixed(1),
    (r.nsPerOp / fastest).toFixed(2),
    ...extraKeys.map((k) => extra[k][i] ?? ''),
  ]);
  const lines = [`\n### ${title}`, `| ${header.join(' | ')} |`, `|${header.map(() => '---').join('|')}|`];
  for (const row of rows) lines.push(`| ${row.join(' | ')} |`);
  console.log(lines.join('\n'));
}

/**
 * Fastest ns per call of `frame` over 7 rounds of about minMs / 7 each, after
 * a warm-up that doubles the calls per round up to `maxFrames` (a shared
 * machine only adds time, so the fastest round is the measure).
 */
export function timeFrames(name: string, frame: () => void, minMs = 100, maxFrames = 1 << 12): BenchResult {
  let frames = 1;
  for (;;) {
    const t0 = performance.now();
    for (let f = 0; f < frames; f++) frame();
    if (performance.now() - t0 > minMs / 7 || frames > maxFrames) break;
    frames *= 2;
  }
  const rounds: number[] = [];
  for (let r = 0; r < 7; r++) {
    const t0 = performance.now();
    for (let f = 0; f < frames; f++) frame();
    rounds.push(((performance.now() - t0) * 1e6) / frames);
  }
  return { name, nsPerOp: Math.min(...rounds) };
}
