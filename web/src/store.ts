// State in one place: a value that panels read and actions replace, and listeners told after
// each change (once per microtask, however many changes it held).
export class Store<S extends object> {
  private listeners = new Set<(s: S) => void>();
  private pending = false;

  constructor(private state: S) {}

  get(): S {
    return this.state;
  }

  // A shallow merge of `patch` (or of what `fn` returns from the current state).
  set(patch: Partial<S> | ((s: S) => Partial<S>)): void {
    const p = typeof patch === "function" ? patch(this.state) : patch;
    this.state = { ...this.state, ...p };
    if (this.pending) return;
    this.pending = true;
    queueMicrotask(() => {
      this.pending = false;
      for (const l of this.listeners) l(this.state);
    });
  }

  subscribe(listener: (s: S) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }
}
