/**
 * What a DOM test (tests/dom/) does where a browser test clicks by role and name: pick a segment of a choice by its
 * label, find a button by its action and check its name, and play an animation at once on a faked clock.
 */
import { expect, vi } from 'vitest';

/** The player's clock and frames, faked: an animation plays at once as the test advances them. */
export const fakeClock = () =>
  vi.useFakeTimers({
    toFake: ['requestAnimationFrame', 'cancelAnimationFrame', 'performance', 'setTimeout', 'clearTimeout', 'Date'],
  });

/** The next frame's redraw: with the fake clock, 16 ms of it; else a real frame. */
export const settle = (): Promise<unknown> =>
  vi.isFakeTimers()
    ? vi.advanceTimersByTimeAsync(16)
    : new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));

/** Clicks the label (a segment) reading `text` exactly in the choice `[data-control=control]`, then lets it redraw. */
export async function choose(root: Element, control: string, text: string): Promise<void> {
  const label = [...root.querySelectorAll<HTMLElement>(`[data-control="${control}"] label`)].find(
    (l) => l.textContent === text,
  );
  if (!label) throw new Error(`no “${text}” in ${control}`);
  label.click();
  await settle();
}

/** The button for `action`, checked to read `label` (its accessible name, as the browser test found it by). */
export function button(root: Element, action: string, label: string): HTMLButtonElement {
  const found = root.querySelector<HTMLButtonElement>(`button[data-action="${action}"]`);
  if (!found) throw new Error(`no button for ${action}`);
  expect(found.textContent).toBe(label);
  return found;
}

/** Clicks `action`'s button (checked to read `label`), then lets it redraw. */
export async function press(root: Element, action: string, label: string): Promise<void> {
  button(root, action, label).click();
  await settle();
}
