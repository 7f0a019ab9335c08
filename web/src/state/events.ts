// Typed signals (the three.js editor's `Signals`, typed): views subscribe and redraw on
// change, never in a busy loop.

export type Listener<T> = (payload: T) => void;

export class Signal<T = void> {
  private listeners: Listener<T>[] = [];

  add(listener: Listener<T>): () => void {
    this.listeners.push(listener);
    return () => {
      this.listeners = this.listeners.filter((l) => l !== listener);
    };
  }

  dispatch(payload: T): void {
    // A copy: a listener may unsubscribe while we iterate.
    for (const l of [...this.listeners]) l(payload);
  }
}
