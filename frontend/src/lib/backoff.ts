// Reconnection delays for the live connection: exponential with a cap and deterministic jitter.

export interface BackoffOptions {
  baseMs?: number;
  maxMs?: number;
  /** Fraction of the delay added as jitter, drawn from ``random`` (a function in [0, 1)). */
  jitter?: number;
  random?: () => number;
}

/** Delay before reconnect attempt ``attempt`` (0 = first retry): base * 2^attempt, capped. */
export function backoffDelay(attempt: number, opts: BackoffOptions = {}): number {
  const base = opts.baseMs ?? 500;
  const max = opts.maxMs ?? 10_000;
  const jitter = opts.jitter ?? 0.2;
  const random = opts.random ?? Math.random;
  const raw = Math.min(max, base * 2 ** Math.max(0, Math.min(attempt, 30)));
  return Math.round(Math.min(max, raw * (1 + jitter * random())));
}
