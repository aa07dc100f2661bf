// The live channels the dashboard subscribes to, each topic with the type of its messages
// (server/channel_hub.cpp advertises them; the schemas are in the channels' advertisements).
import type { Step, Task, TrialResult } from "./api";

export interface BeliefMessage {
  task_id: number;
  step: number;
  objects: Record<string, number>;
  aspects: Record<string, number>;
}

export interface TraceMessage {
  task_id: number;
  trial_id: number;
  scenario: string;
  step: Step | null;
  result: TrialResult | null;
}

// The newest camera frame of a sim task (JPEG, detections drawn by the server).
export interface CameraMessage {
  task_id?: number;
  format: string;
  data: string;
  sim_time_s: number;
  tags_detected: number[];
}

// Where the robot is on the ATG of the task's model (Fig. 3.4).
export interface AtgMessage {
  task_id: number;
  model: string;
  step: number;
  aspects: Record<string, number>;
  expected?: Record<string, number>;
  action?: string;
  from?: Record<string, number>; // the dashboard's own: the mass one step before (not on the wire)
}

// foxglove.SceneUpdate as the server fills it: per body, cubes and cylinders in the world frame.
export interface Vec3 {
  x: number;
  y: number;
  z: number;
}
export interface Primitive {
  pose: { position: Vec3; orientation: Vec3 & { w: number } };
  size: Vec3;
  color: { r: number; g: number; b: number; a: number };
}
export interface SceneEntity {
  id: string;
  frame_id: string;
  cubes: Primitive[];
  cylinders: Primitive[];
}
export interface SceneMessage {
  task_id?: number;
  deletions: unknown[];
  entities: SceneEntity[];
}

export interface LogMessage {
  level: string;
  message: string;
}

export interface ChannelMessages {
  "/task/status": Task;
  "/belief": BeliefMessage;
  "/plan/trace": TraceMessage;
  "/camera": CameraMessage;
  "/scene": SceneMessage;
  "/atg": AtgMessage;
  "/log": LogMessage;
}
export type Topic = keyof ChannelMessages;
export const TOPICS: Topic[] = ["/task/status", "/belief", "/plan/trace", "/camera", "/scene", "/atg", "/log"];

// One decoded message with its topic: a switch on `topic` narrows `message`.
export type LiveMessage = { [T in Topic]: { topic: T; message: ChannelMessages[T] } }[Topic];

export function liveMessage(topic: string, message: unknown): LiveMessage | null {
  return (TOPICS as string[]).includes(topic) ? ({ topic, message } as LiveMessage) : null;
}
