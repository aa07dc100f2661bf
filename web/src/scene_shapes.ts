// A /scene message (foxglove.SceneUpdate) as the shapes a 3D view draws: one per cube,
// cylinder or line list of every entity, in the world frame (z up, metres), keyed so that a
// view can move what it already has instead of building it again.
import type { SceneMessage, Vec3 } from "./channels";

export interface Shape {
  key: string; // entity id and primitive index: stable from one frame to the next
  entity: string;
  kind: "cube" | "cylinder" | "lines";
  position: [number, number, number];
  quaternion: [number, number, number, number]; // x, y, z, w
  size: [number, number, number];
  color: [number, number, number, number];
  points?: [number, number, number][]; // lines: pairs of points (a line list)
}

const v3 = (v: Vec3 | undefined): [number, number, number] => [v?.x ?? 0, v?.y ?? 0, v?.z ?? 0];

export function sceneShapes(m: SceneMessage): Shape[] {
  const out: Shape[] = [];
  for (const e of m.entities) {
    const add = (kind: Shape["kind"], list: unknown[] | undefined) =>
      (list ?? []).forEach((raw, i) => {
        const p = raw as {
          pose: { position: Vec3; orientation: Vec3 & { w: number } };
          size?: Vec3;
          scale?: Vec3;
          color: { r: number; g: number; b: number; a: number };
          points?: Vec3[];
        };
        const q = p.pose.orientation;
        out.push({
          key: `${e.id}/${kind}/${i}`,
          entity: e.id,
          kind,
          position: v3(p.pose.position),
          quaternion: [q.x, q.y, q.z, q.w],
          size: kind === "lines" ? [1, 1, 1] : v3(p.size),
          color: [p.color.r, p.color.g, p.color.b, p.color.a],
          ...(kind === "lines" ? { points: (p.points ?? []).map(v3) } : {}),
        });
      });
    add("cube", e.cubes);
    add("cylinder", e.cylinders);
    add("lines", (e as { lines?: unknown[] }).lines);
  }
  return out;
}

// The box holding every shape's centre, for framing the view.
export function sceneBounds(shapes: Shape[]): { min: [number, number, number]; max: [number, number, number] } | null {
  if (!shapes.length) return null;
  const min: [number, number, number] = [Infinity, Infinity, Infinity];
  const max: [number, number, number] = [-Infinity, -Infinity, -Infinity];
  for (const s of shapes)
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], s.position[k] - s.size[k] / 2);
      max[k] = Math.max(max[k], s.position[k] + s.size[k] / 2);
    }
  return { min, max };
}
