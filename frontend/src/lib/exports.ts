// Export links: a render's animation (GIF / MP4 / WebM) and a discovery's robot controllers.
// Pure functions of the options, so the links are tested without a browser.

export type AnimationFormat = "gif" | "mp4" | "webm";
export const ANIMATION_FORMATS: readonly AnimationFormat[] = ["gif", "mp4", "webm"];

export interface AnimationOptions {
  format: AnimationFormat;
  fps: number;
  size: number;
}

/** `/api/renders/<key>/animation?...` from a render's GIF URL (`.../<key>.gif`). */
export function animationUrl(gifUrl: string, o: AnimationOptions): string {
  const base = gifUrl.replace(/\.gif(\?.*)?$/, "/animation");
  const q = new URLSearchParams({ format: o.format, fps: String(o.fps), size: String(o.size) });
  return `${base}?${q.toString()}`;
}

/** What is wrong with the options (the server says the same with a 422), or "". */
export function animationProblem(o: AnimationOptions): string {
  const top = o.format === "gif" ? 50 : 60;
  if (!(o.fps >= 1 && o.fps <= top)) return `Frame rate must be in [1, ${top}] for ${o.format}.`;
  if (!Number.isInteger(o.size) || o.size < 32 || o.size > 1000) return "Size must be a whole number of pixels in [32, 1000].";
  if (o.format !== "gif" && o.size % 2) return `Size must be even for ${o.format}.`;
  return "";
}

/** A robot's limits as typed in the form: empty fields are left to the preset. */
export interface RobotForm {
  robot: string;
  wheel_radius: string;
  wheel_base: string;
  max_wheel_speed: string;
  dead_zone: string;
  speed_scale: string;
}

export function robotQuery(f: RobotForm): Record<string, string> {
  const q: Record<string, string> = {};
  if (f.robot && f.robot !== "custom") q.robot = f.robot;
  for (const k of ["wheel_radius", "wheel_base", "max_wheel_speed", "dead_zone", "speed_scale"] as const) if (f[k].trim()) q[k] = f[k].trim();
  return q;
}

/** `/api/discoveries/<id>/controllers?...` (JSON or CSV) for the form's robot. */
export function controllersUrl(discoveryId: number, f: RobotForm, format: "json" | "csv"): string {
  const q = new URLSearchParams({ ...robotQuery(f), format });
  return `/api/discoveries/${discoveryId}/controllers?${q.toString()}`;
}

export function startPosesUrl(discoveryId: number): string {
  return `/api/discoveries/${discoveryId}/start-poses`;
}
