/**
 * The one key table: which key does what in a chapter. The classroom's key handler dispatches from it, the ?
 * overlay lists it, and docs/ARCHITECTURE.md ("Keys") writes it out (a unit test keeps the two alike). Keys match
 * `event.code`, the key's place and not its letter, so that they work with Korean input on. Pure.
 */
import type { ShellKey } from '../i18n';

/** `orbit` is the focused 3D view's own (scene/orbitKeys.ts): the classroom leaves those keys to it. */
export type KeyAction = 'play' | 'step' | 'orbit' | 'undo' | 'redo' | 'reset' | 'present' | 'help' | 'escape' | 'deck';

export interface KeyBinding {
  readonly action: KeyAction;
  /** The keys as the overlay and ARCHITECTURE write them. */
  readonly keys: string;
  /** What they do, in the page's language. */
  readonly what: ShellKey;
  /** Listed only where the chapter has something to play, to step, or a 3D view to orbit. */
  readonly needs?: 'play' | 'step' | 'orbit';
}

/** In the order the overlay lists them. */
export const KEY_TABLE: readonly KeyBinding[] = [
  { action: 'play', keys: 'Space', what: 'keys.play', needs: 'play' },
  { action: 'step', keys: '← / →', what: 'keys.step', needs: 'step' },
  { action: 'orbit', keys: '← → ↑ ↓ / + −', what: 'keys.orbit', needs: 'orbit' },
  { action: 'undo', keys: 'Ctrl+Z / Ctrl+Shift+Z', what: 'keys.undo' },
  { action: 'reset', keys: 'R', what: 'keys.reset' },
  { action: 'present', keys: 'P', what: 'keys.present' },
  { action: 'help', keys: '?', what: 'keys.help' },
  { action: 'escape', keys: 'Esc', what: 'keys.escape' },
  { action: 'deck', keys: 'PageUp / PageDown', what: 'keys.forward' },
];

/** What a key press asks for, by its place (`code`) and modifiers; null for a key the chapters leave alone. */
export function keyAction(event: {
  readonly code: string;
  readonly key: string;
  readonly shiftKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
}): KeyAction | null {
  if (event.altKey) return null;
  // Ctrl on Windows and Linux, ⌘ on a Mac; Ctrl+Y is redo on Windows too.
  if (event.ctrlKey || event.metaKey) {
    if (event.code === 'KeyZ') return event.shiftKey ? 'redo' : 'undo';
    if (event.code === 'KeyY' && !event.shiftKey) return 'redo';
    return null;
  }
  switch (event.code) {
    case 'Escape':
      return 'escape';
    case 'PageUp':
    case 'PageDown':
      return 'deck';
    case 'Space':
      return 'play';
    case 'ArrowLeft':
    case 'ArrowRight':
      return 'step';
    case 'KeyR':
      return event.shiftKey ? null : 'reset';
    case 'KeyP':
      return event.shiftKey ? null : 'present';
    case 'Slash':
      return event.shiftKey ? 'help' : null;
    default:
      // A layout that types ? elsewhere.
      return event.key === '?' ? 'help' : null;
  }
}
