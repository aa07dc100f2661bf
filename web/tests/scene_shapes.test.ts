import { describe, expect, it } from "vitest";

import type { SceneMessage } from "../src/channels";
import { sceneBounds, sceneShapes } from "../src/scene_shapes";

const pose = (x: number, y: number, z: number) => ({ position: { x, y, z }, orientation: { x: 0, y: 0, z: 0, w: 1 } });
const colour = { r: 1, g: 0, b: 0, a: 1 };

const scene: SceneMessage = {
  deletions: [],
  entities: [
    {
      id: "box1",
      frame_id: "world",
      cubes: [
        { pose: pose(0, 0.8, 0.1), size: { x: 0.2, y: 0.2, z: 0.2 }, color: colour },
        { pose: pose(0, 0.699, 0.1), size: { x: 0.15, y: 0.002, z: 0.15 }, color: colour },
      ],
      cylinders: [],
    },
    { id: "ubot:link1", frame_id: "world", cubes: [], cylinders: [{ pose: pose(0.2, 0, 0.45), size: { x: 0.06, y: 0.06, z: 0.45 }, color: colour }] },
    Object.assign(
      { id: "camera", frame_id: "world", cubes: [], cylinders: [] },
      { lines: [{ pose: pose(0, -0.05, 0.55), color: colour, points: [{ x: 0, y: 0, z: 0 }, { x: 0.1, y: 0.1, z: 0.25 }] }] },
    ),
  ],
};

describe("a /scene message as shapes", () => {
  it("gives one shape per primitive, keyed by entity and index", () => {
    const shapes = sceneShapes(scene);
    expect(shapes.map((s) => s.key)).toEqual(["box1/cube/0", "box1/cube/1", "ubot:link1/cylinder/0", "camera/lines/0"]);
    expect(shapes[0]).toMatchObject({ entity: "box1", kind: "cube", position: [0, 0.8, 0.1], size: [0.2, 0.2, 0.2], quaternion: [0, 0, 0, 1] });
    expect(shapes[3].points).toEqual([[0, 0, 0], [0.1, 0.1, 0.25]]);
  });
  it("frames the shapes it was given", () => {
    const b = sceneBounds(sceneShapes(scene))!;
    expect(b.min[1]).toBeCloseTo(-0.55); // the camera's lines count at their pose, size 1
    expect(b.max[2]).toBeCloseTo(1.05);
    expect(sceneBounds([])).toBeNull();
  });
});
