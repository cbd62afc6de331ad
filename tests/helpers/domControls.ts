/**
 * Working a chapter's controls in a DOM test as a student does in the page: by the words of their labels, a
 * checkbox or radio checked as a click checks it, a range moved as a drag moves it; and whether an element is hidden
 * by a `hidden` attribute (on it or around it), which is how the chapters hide what is not shown.
 */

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
