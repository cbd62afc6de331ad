// @vitest-environment happy-dom
/**
 * data-state (src/app/publish.ts): the URL's state as a link writes it, whether something plays, and the chapter's
 * published numbers rounded to the 4 decimals shown; built again only when something it holds was set.
 */
import { describe, expect, it } from 'vitest';
import { numberParam } from '../../src/app/params';
import { createStatePublisher, exact } from '../../src/app/publish';

const specs = [numberParam('t', { default: 0, min: 0, max: 1, decimals: 4 })];
const stateOf = (root: HTMLElement) => JSON.parse(root.dataset.state ?? 'null') as Record<string, unknown>;

describe('createStatePublisher', () => {
  it('writes the URL’s state, playing and the published numbers, rounded unless exact', () => {
    const root = document.createElement('div');
    const publish = createStatePublisher(
      root,
      specs,
      (_model, state) => ({ half: (state.t as number) / 3, e: exact(1 / 3) }),
      [],
    );
    publish(null, { t: 0.5, playing: null }, null);
    expect(stateOf(root)).toEqual({ t: 0.5, playing: false, half: 0.1667, e: 1 / 3 });
  });

  it('is built again only when a URL key, playing or a key its publish reads was set', () => {
    const root = document.createElement('div');
    let built = 0;
    const publish = createStatePublisher(
      root,
      specs,
      (_model, state) => {
        built++;
        return { hold: state.hold };
      },
      ['hold'],
    );
    publish(null, { t: 0, hold: 1, drag: 0, playing: null }, null);
    // A local key publish does not read: nothing of data-state can have changed.
    publish(null, { t: 0, hold: 1, drag: 5, playing: null }, new Set(['drag']));
    expect(built).toBe(1);
    publish(null, { t: 0, hold: 2, drag: 5, playing: null }, new Set(['hold']));
    expect(stateOf(root).hold).toBe(2);
    publish(null, { t: 0.25, hold: 2, drag: 5, playing: 't' }, new Set(['t', 'playing']));
    expect(stateOf(root)).toMatchObject({ t: 0.25, playing: true });
    expect(built).toBe(3);
  });

  it('without reads declared, is built whenever anything was set, and written only when it says something new', () => {
    const root = document.createElement('div');
    let built = 0;
    const publish = createStatePublisher(
      root,
      specs,
      () => {
        built++;
        return {};
      },
      undefined,
    );
    publish(null, { t: 0, drag: 0, playing: null }, null);
    const written = root.getAttribute('data-state');
    let writes = 0;
    new MutationObserver((records) => (writes += records.length)).observe(root, { attributes: true });
    publish(null, { t: 0, drag: 1, playing: null }, new Set(['drag']));
    expect(built).toBe(2);
    expect(root.getAttribute('data-state')).toBe(written);
    return Promise.resolve().then(() => expect(writes).toBe(0));
  });
});
