// @vitest-environment happy-dom
/**
 * The 2D figures that redraw as a value plays or is changed keep their elements (src/ui/marks.ts): after the change
 * every element of the figure is one that was there before, and the mark that moved has new coordinates. The slerp
 * circle's own test is in marks.test.ts.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { mountForTest, type TestMount } from './mount';

let mounted: TestMount | null = null;
afterEach(() => {
  mounted?.dispose();
  mounted = null;
});

/** Every element under the figures matching `selector` now. */
const nodesOf = (m: TestMount, selector: string) =>
  [...m.root.querySelectorAll(selector)].flatMap((figure) => [figure, ...figure.querySelectorAll('*')]);

/** Runs `change`, then checks that the figures matching `selector` made no element anew. */
async function keepsItsNodes(m: TestMount, selector: string, change: () => void | Promise<void>) {
  const before = nodesOf(m, selector);
  expect(before.length).toBeGreaterThan(1);
  await change();
  await m.frame();
  const now = nodesOf(m, selector);
  expect(now.filter((node) => !before.includes(node))).toEqual([]);
  expect(now).toHaveLength(before.length);
}

describe('figures keep their marks between redraws', () => {
  it('the slerp speed plots and their key: the t line and the dots move', async () => {
    mounted = await mountForTest('slerp', 'p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5&show=nlerp,lerp');
    const m = mounted;
    await m.frame();
    const now = m.find('.line-plot[data-plot="turn"] .plot-now');
    const dot = m.find('.line-plot[data-plot="norm"] .plot-dot.plot-lerp');
    const [x, cy] = [now.getAttribute('x1'), dot.getAttribute('cy')];
    const keys = [...m.find('.plot-legend').children];
    expect(keys.map((key) => key.className)).toEqual(['plot-key key-slerp', 'plot-key key-nlerp', 'plot-key key-lerp']);
    await keepsItsNodes(m, '.chapter-slerp .line-plot, .plot-legend', () => m.chapter.step(1));
    expect(m.find('.line-plot[data-plot="turn"] .plot-now')).toBe(now);
    expect(now.getAttribute('x1')).not.toBe(x);
    expect(dot.getAttribute('cy')).not.toBe(cy);
    expect([...m.find('.plot-legend').children]).toEqual(keys);
  });

  it('the euler-interpolation plots (the app’s line plot): the t line and the dots move, the same elements', async () => {
    mounted = await mountForTest('euler-interpolation', 't=0.25');
    const m = mounted;
    await m.frame();
    const now = m.find('.line-plot[data-plot="speed"] .plot-now');
    const x = now.getAttribute('x1');
    await keepsItsNodes(m, '.chapter-euler-interpolation .line-plot', () => m.chapter.step(1));
    expect(m.find('.line-plot[data-plot="speed"] .plot-now')).toBe(now);
    expect(now.getAttribute('x1')).not.toBe(x);
  });

  it('the complex plane: the triangle the construction has reached moves on as t plays, the same element', async () => {
    mounted = await mountForTest('complex', 't=0.5');
    const m = mounted;
    await m.frame();
    const between = m.find('.complex-plane .tri-between');
    const points = between.getAttribute('points');
    await keepsItsNodes(m, '.complex-plane', () => m.chapter.step(1));
    expect(m.find('.complex-plane .tri-between')).toBe(between);
    expect(between.getAttribute('points')).not.toBe(points);
  });

  it('the keyframes-3d graphs: a key typed anew moves its dot (and its drag target), the t line moves as t steps', async () => {
    mounted = await mountForTest('keyframes-3d', 'times=0,0.25,0.5,1&t=0.125');
    const m = mounted;
    await m.frame();
    const graph = '.kf3d-graph[data-channel="az"]';
    const target = m.find(`${graph} .graph-key-target[data-key="0"]`);
    const [cy, value] = [target.getAttribute('cy'), target.dataset.value];
    await keepsItsNodes(m, '.kf3d-graphs', () => m.type('input.number-field[data-key="key-az"]', '40'));
    expect(m.find(`${graph} .graph-key-target[data-key="0"]`)).toBe(target);
    expect(target.getAttribute('cy')).not.toBe(cy);
    expect(target.dataset.value).not.toBe(value);
    const marker = m.find(`${graph} .graph-t`);
    const x = marker.getAttribute('x1');
    await keepsItsNodes(m, '.kf3d-graphs', () => m.chapter.step(1));
    expect(marker.getAttribute('x1')).not.toBe(x);
  });

  it('the keyframes-2d plane: a key turned anew turns its shape and knob; its handles stay the same elements', async () => {
    mounted = await mountForTest('keyframes-2d', 't=0.25&onion=1');
    const m = mounted;
    await m.frame();
    const knob = m.find('.kf2d-handles [data-drag="turn"][data-key="0"].kf2d-knob');
    const shape = m.find('.kf2d-keys .kf2d-key');
    const [cx, points] = [knob.getAttribute('cx'), shape.getAttribute('points')];
    await keepsItsNodes(m, '.kf2d-plane', () => m.type('input.number-field[data-key="key-angle"]', '90'));
    expect(m.find('.kf2d-handles [data-drag="turn"][data-key="0"].kf2d-knob')).toBe(knob);
    expect(knob.getAttribute('cx')).not.toBe(cx);
    expect(shape.getAttribute('points')).not.toBe(points);
    // Fewer frames a second: fewer in-between dots and skins, the rest of them kept.
    const dots = [...m.root.querySelectorAll('.kf2d-frame')];
    const skins = [...m.root.querySelectorAll('.kf2d-skin')];
    await m.type('input.number-field[data-key="fps"]', '2');
    const fewer = [...m.root.querySelectorAll('.kf2d-frame')];
    expect(fewer.length).toBeLessThan(dots.length);
    expect(fewer.every((dot) => dots.includes(dot))).toBe(true);
    expect([...m.root.querySelectorAll('.kf2d-skin')].every((skin) => skins.includes(skin))).toBe(true);
  });

  it('the algebra cycle and bars: another product moves the rings and the path; another p changes its bars', async () => {
    mounted = await mountForTest('algebra', '');
    const m = mounted;
    await m.frame();
    const ring = m.find('.algebra-cycle .ring-a');
    const path = m.find('.algebra-cycle .path');
    const [cx, d] = [ring.getAttribute('cx'), path.getAttribute('d')];
    await keepsItsNodes(m, '.algebra-cycle, .algebra-bars', () => m.click('input[data-cell="ki"]'));
    expect(m.find('.algebra-cycle .ring-a')).toBe(ring);
    expect(ring.getAttribute('cx')).not.toBe(cx);
    expect(path.getAttribute('d')).not.toBe(d);

    const bar = m.find('.algebra-bars .bar-p');
    const height = bar.getAttribute('height');
    await keepsItsNodes(m, '.algebra-cycle, .algebra-bars', () =>
      m.type('[data-quat="p"] input[data-component="x"]', '0.5'),
    );
    expect(m.find('.algebra-bars .bar-p')).toBe(bar);
    expect(bar.getAttribute('height')).not.toBe(height);
  });
});
