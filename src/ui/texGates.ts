/**
 * The gates that hold back typesetting (app/texGate.ts puts one over a mounted chapter). Apart from ui/formula.ts,
 * which loads KaTeX: the runtime sets a gate up on every page, and the home page must not load KaTeX for it.
 */
/**
 * Holds back the typesetting of the formulas under `root` (app/texGate.ts: while an animation plays, only those in
 * sight, a few times a second). A formula held back is typeset later by the gate, with the last TeX it was given.
 */
export interface TexGate {
  readonly root: Element;
  /** true: typeset now; false: the gate keeps `typeset` (replacing what it kept for `target`) and calls it later. */
  admit(target: HTMLElement, typeset: () => void): boolean;
  /** The formula shows its TeX already: whatever the gate kept for it is dropped. */
  drop(target: HTMLElement): void;
}
const gates = new Set<TexGate>();

/** Puts `gate` over the formulas under its root; returns how to take it away. */
export function addTexGate(gate: TexGate): () => void {
  gates.add(gate);
  return () => gates.delete(gate);
}

export function gateOf(target: HTMLElement): TexGate | null {
  for (const gate of gates) if (gate.root.contains(target)) return gate;
  return null;
}
