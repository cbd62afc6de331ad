/**
 * Working a chapter's controls in a DOM test (tests/dom/) as a student does in the page, where a browser test clicks
 * by role and name: a control by the words of its label, a segment of a choice, a button by its action (its name
 * checked), a checkbox or radio checked as a click checks it, a range moved as a drag moves it; and whether an
 * element is hidden by a `hidden` attribute (on it or around it), which is how the chapters hide what is not shown.
 */
import { expect, vi } from 'vitest';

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

/** The control the label reading exactly `text` names (by its `for`, or the one inside it), within `root`. */
export function labelled<E extends HTMLElement = HTMLInputElement>(root: ParentNode, text: string): E {
  const label = [...root.querySelectorAll('label')].find((l) => (l.textContent ?? '').trim() === text);
  if (!label) throw new Error(`no label reads “${text}”`);
  const control = label.htmlFor
    ? (label.ownerDocument.getElementById(label.htmlFor) as E | null)
    : label.querySelector<E>('input, select, textarea, button');
  if (!control) throw new Error(`the label “${text}” names no control`);
  return control;
}

/** Checks or unchecks a checkbox or radio as a click does: its state, then its input and change events. */
export function setChecked(input: HTMLInputElement, checked: boolean): void {
  if (input.checked === checked) return;
  input.checked = checked;
  input.dispatchEvent(new Event('input', { bubbles: true }));
  input.dispatchEvent(new Event('change', { bubbles: true }));
}

/** Moves a range input as a drag (or a key on it) does: its value, then an input event. */
export function moveRange(range: HTMLInputElement, value: number): void {
  range.value = String(value);
  range.dispatchEvent(new Event('input', { bubbles: true }));
}

/** Whether a `hidden` attribute hides `element` (on it or on an element around it). */
export function hiddenByAttribute(element: Element): boolean {
  return element.closest('[hidden]') !== null;
}
