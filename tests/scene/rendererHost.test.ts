// @vitest-environment happy-dom
/**
 * The renderer a host lends (src/scene/rendererHost.ts): the full page keeps one for the page; an embed's host keeps
 * it only from a viewport that left to the one made in its place (presenter mode), and frees it with the context
 * when a viewport scrolled away gives it back. A stand-in renderer counts what is done to it.
 */
import type { WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { createRendererHost } from '../../src/scene/rendererHost';

function fakeRenderers() {
  const made: { disposed: boolean; lost: boolean }[] = [];
  const make = () => {
    const record = { disposed: false, lost: false };
    made.push(record);
    return {
      getContext: () => ({ isContextLost: () => record.lost }),
      dispose: () => (record.disposed = true),
      forceContextLoss: () => (record.lost = true),
    } as unknown as WebGLRenderer;
  };
  return { made, make };
}

describe('the page’s host', () => {
  it('lends one renderer to one viewport at a time and keeps it while none borrows', () => {
    const { made, make } = fakeRenderers();
    const host = createRendererHost();
    expect(host.takesAtOnce).toBe(true);
    const first = host.borrow(make)!;
    expect(host.borrow(make)).toBeNull();
    expect(host.giveBack()).toBe(false);
    expect(host.borrow(make)!.renderer).toBe(first.renderer);
    expect(made).toEqual([{ disposed: false, lost: false }]);
  });

  it('frees the scenes a viewport left with once the renderer has drawn for the next one', () => {
    const { make } = fakeRenderers();
    const host = createRendererHost();
    host.borrow(make);
    const freed: string[] = [];
    host.giveBack(() => freed.push('old scenes'));
    host.borrow(make);
    expect(freed).toEqual([]);
    host.drew();
    expect(freed).toEqual(['old scenes']);
  });
});

describe('an embed’s host', () => {
  it('frees the renderer and its context when a viewport scrolled away gives it back', () => {
    const { made, make } = fakeRenderers();
    const host = createRendererHost({ keepWhileAway: false });
    expect(host.takesAtOnce).toBe(false);
    const first = host.borrow(make)!;
    expect(host.giveBack()).toBe(true);
    expect(made).toEqual([{ disposed: true, lost: true }]);
    expect(host.borrow(make)!.renderer).not.toBe(first.renderer);
    expect(made).toHaveLength(2);
  });

  it('keeps it for the viewport made in place of one that left (presenter mode), which takes it at once', () => {
    const { made, make } = fakeRenderers();
    const host = createRendererHost({ keepWhileAway: false });
    const first = host.borrow(make)!;
    const freed: string[] = [];
    expect(host.giveBack(() => freed.push('light scenes'))).toBe(false);
    expect(host.takesAtOnce).toBe(true);
    expect(host.borrow(make)!.renderer).toBe(first.renderer);
    expect(host.takesAtOnce).toBe(false);
    host.drew();
    expect(freed).toEqual(['light scenes']);
    expect(made).toEqual([{ disposed: false, lost: false }]);
    // And when that one scrolls away, the context goes as before.
    expect(host.giveBack()).toBe(true);
    expect(made).toEqual([{ disposed: true, lost: true }]);
  });
});
