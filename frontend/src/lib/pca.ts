// Principal component analysis to 2-D for the behaviour map (deterministic power iteration).

export interface Projection {
  /** (n, 2): each row's coordinates on the first two principal components. */
  points: [number, number][];
  /** Fraction of the total variance on each of the two components. */
  explained: [number, number];
}

function dot(a: readonly number[], b: readonly number[]): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i] * b[i];
  return s;
}

function matVec(m: readonly number[][], v: readonly number[]): number[] {
  return m.map((row) => dot(row, v));
}

function normalise(v: number[]): number[] {
  const n = Math.sqrt(dot(v, v));
  return n > 0 ? v.map((x) => x / n) : v;
}

/** Leading eigenvector of a symmetric matrix; the start vector is fixed, so results are repeatable. */
function leadingEigen(m: number[][], iterations = 200): { vector: number[]; value: number } {
  const d = m.length;
  let v = normalise(Array.from({ length: d }, (_, i) => 1 + i / (d + 1)));
  for (let it = 0; it < iterations; it++) {
    const next = normalise(matVec(m, v));
    if (dot(next, next) === 0) break;
    v = next;
  }
  // Fix the sign so the largest-magnitude coordinate is positive.
  const big = v.reduce((best, x, i) => (Math.abs(x) > Math.abs(v[best]) ? i : best), 0);
  if (v[big] < 0) v = v.map((x) => -x);
  return { vector: v, value: dot(v, matVec(m, v)) };
}

/**
 * Project ``rows`` (n, d) onto their first two principal components.
 *
 * Columns are centred and, when ``standardise`` is true, scaled to unit variance (behaviour
 * vector features have different units). Constant columns are left at zero.
 */
export function pca2d(rows: readonly (readonly number[])[], standardise = true): Projection {
  const n = rows.length;
  if (n === 0) return { points: [], explained: [0, 0] };
  const d = rows[0].length;
  if (rows.some((r) => r.length !== d)) throw new Error(`pca2d: every row needs ${d} values`);
  const mean = Array.from({ length: d }, (_, j) => rows.reduce((s, r) => s + r[j], 0) / n);
  const sd = Array.from({ length: d }, (_, j) =>
    Math.sqrt(rows.reduce((s, r) => s + (r[j] - mean[j]) ** 2, 0) / Math.max(1, n - 1)),
  );
  const x = rows.map((r) => r.map((v, j) => (standardise ? (sd[j] > 1e-12 ? (v - mean[j]) / sd[j] : 0) : v - mean[j])));
  const cov = Array.from({ length: d }, (_, a) =>
    Array.from({ length: d }, (_, b) => x.reduce((s, r) => s + r[a] * r[b], 0) / Math.max(1, n - 1)),
  );
  const total = cov.reduce((s, row, i) => s + row[i], 0);
  const first = leadingEigen(cov);
  const deflated = cov.map((row, a) => row.map((v, b) => v - first.value * first.vector[a] * first.vector[b]));
  const second = leadingEigen(deflated);
  const points = x.map((r) => [dot(r, first.vector), dot(r, second.vector)] as [number, number]);
  const explained: [number, number] =
    total > 0 ? [Math.max(0, first.value) / total, Math.max(0, second.value) / total] : [0, 0];
  return { points, explained };
}

/** Scale points into a ``width`` x ``height`` box with ``pad`` pixels of margin (y up on screen). */
export function fitPoints(
  points: readonly [number, number][],
  width: number,
  height: number,
  pad = 12,
): [number, number][] {
  if (points.length === 0) return [];
  const xs = points.map((p) => p[0]);
  const ys = points.map((p) => p[1]);
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  const sx = x1 - x0 > 1e-12 ? (width - 2 * pad) / (x1 - x0) : 0;
  const sy = y1 - y0 > 1e-12 ? (height - 2 * pad) / (y1 - y0) : 0;
  return points.map(([x, y]) => [
    sx ? pad + (x - x0) * sx : width / 2,
    sy ? height - pad - (y - y0) * sy : height / 2,
  ]);
}

/** Index of the point nearest (px, py) within ``radius`` pixels, or -1. */
export function nearestPoint(points: readonly [number, number][], px: number, py: number, radius = 8): number {
  let best = -1;
  let bestD = radius * radius;
  points.forEach(([x, y], i) => {
    const d = (x - px) ** 2 + (y - py) ** 2;
    if (d <= bestD) {
      best = i;
      bestD = d;
    }
  });
  return best;
}
