// What every panel is: mounted once on its own root element, then told each new state. A panel
// renders only inside its root and changes the state only through the Lab's actions.
import type { Lab, LabState } from "../lab";

export interface Panel {
  update(state: LabState): void;
}
export type PanelFactory = (root: HTMLElement, lab: Lab) => Panel;

export const problemText = (e: unknown): string => {
  const p = (e as { problem?: { detail?: string; code?: string } }).problem;
  return p?.detail ? `${p.detail}${p.code ? ` (${p.code})` : ""}` : e instanceof Error ? e.message : String(e);
};
