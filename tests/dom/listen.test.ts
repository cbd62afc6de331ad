// @vitest-environment happy-dom
/** `listen` adds a figure's listeners in one list and takes them all off again with what it returns. */
import { describe, expect, it } from 'vitest';
import { listen } from '../../src/ui/dom';

describe('listen', () => {
  it('adds each listener, and the function it returns removes them all', () => {
    const target = document.createElement('div');
    const heard: string[] = [];
    const up = () => heard.push('up');
    const unlisten = listen(target, {
      pointerdown: (event) => heard.push(`down ${event.type}`),
      pointerup: up,
      pointercancel: up,
    });
    for (const type of ['pointerdown', 'pointerup', 'pointercancel', 'pointermove'])
      target.dispatchEvent(new Event(type));
    expect(heard).toEqual(['down pointerdown', 'up', 'up']);
    unlisten();
    for (const type of ['pointerdown', 'pointerup', 'pointercancel']) target.dispatchEvent(new Event(type));
    expect(heard).toHaveLength(3);
  });

  it('with capture, hears an event on a child before the child’s own listener, and is taken off as added', () => {
    const parent = document.createElement('div');
    const child = document.createElement('span');
    parent.append(child);
    document.body.append(parent);
    const heard: string[] = [];
    child.addEventListener('pointerdown', () => heard.push('child'));
    const unlisten = listen(parent, { pointerdown: () => heard.push('parent') }, { capture: true });
    child.dispatchEvent(new Event('pointerdown', { bubbles: true }));
    expect(heard).toEqual(['parent', 'child']);
    unlisten();
    child.dispatchEvent(new Event('pointerdown', { bubbles: true }));
    expect(heard).toEqual(['parent', 'child', 'child']);
    parent.remove();
  });
});
