// @vitest-environment happy-dom
/**
 * The app's line plot (src/ui/plot.ts), which the slerp and euler-interpolation chapters draw their plots on: the
 * curves break at gaps, the t line and the dots are the same elements moved, a dot off the top or without a value is
 * not shown, and the curves are drawn again only when their values change.
 */
import { describe, expect, it } from 'vitest';
import { createLinePlot, niceCeiling, type PlotState } from '../../src/ui/plot';

const plot = () => createLinePlot({ label: 'Speed against t', xLabel: 't', yLabel: 'speed', name: 'speed' });
const xs = [0, 0.25, 0.5, 0.75, 1];
const ticks = [
  { value: 0, text: '0' },
  { value: 1, text: '1' },
];

describe('the line plot', () => {
  it('names itself, and breaks a curve where a value is missing', () => {
    const p = plot();
    p.update({ yMax: 1, yTicks: ticks, t: 0, curves: [{ className: 'a', xs, values: [0, 0.5, null, 0.5, 1] }] });
    expect(p.element.getAttribute('aria-label')).toBe('Speed against t');
    expect(p.element.dataset.plot).toBe('speed');
    const lines = p.element.querySelectorAll('polyline.plot-curve.a');
    expect(lines).toHaveLength(2);
    expect(lines[0]!.getAttribute('points')!.split(' ')).toHaveLength(2);
  });

  it('moves the same t line and dots as t changes, and hides a dot off the top or without a value', () => {
    const p = plot();
    const values = [0, 0.5, 1, 0.5, 0];
    const state = (t: number, now: number | null): PlotState => ({
      yMax: 1,
      yTicks: ticks,
      t,
      curves: [
        { className: 'a', xs, values, now },
        { className: 'b', xs, values, now: 0.5 },
      ],
    });
    p.update(state(0.25, 0.5));
    const line = p.element.querySelector('.plot-now')!;
    const dot = p.element.querySelector('.plot-dot.a')!;
    const curve = p.element.querySelector('polyline.a')!;
    const [x, cy] = [line.getAttribute('x1'), dot.getAttribute('cy')];
    p.update(state(0.75, 0.25));
    expect(p.element.querySelector('.plot-now')).toBe(line);
    expect(p.element.querySelector('.plot-dot.a')).toBe(dot);
    expect(line.getAttribute('x1')).not.toBe(x);
    expect(dot.getAttribute('cx')).toBe(line.getAttribute('x1'));
    expect(dot.getAttribute('cy')).not.toBe(cy);
    // The same values: the curve is not drawn again.
    expect(p.element.querySelector('polyline.a')).toBe(curve);
    p.update(state(0.75, 2));
    expect(dot.getAttribute('display')).toBe('none');
    p.update(state(0.75, null));
    expect(dot.getAttribute('display')).toBe('none');
    p.update(state(0.75, 0.5));
    expect(dot.getAttribute('display')).toBe('inline');
    // New values: drawn again.
    p.update({ ...state(0.75, 0.5), curves: [{ className: 'a', xs, values: [...values], now: 0.5 }] });
    expect(p.element.querySelector('polyline.a')).not.toBe(curve);
    expect(p.element.querySelectorAll('.plot-dot')).toHaveLength(1);
  });

  it('draws its y ticks and guides, again only when they change', () => {
    const p = plot();
    const base: PlotState = { yMax: 2, yTicks: ticks, guides: [1], t: 0, curves: [] };
    p.update(base);
    expect([...p.element.querySelectorAll('.plot-tick')].map((tick) => tick.textContent)).toEqual([
      '0',
      '½',
      '1',
      '0',
      '1',
    ]);
    const guide = p.element.querySelector('.plot-guide')!;
    p.update({ ...base, t: 0.5 });
    expect(p.element.querySelector('.plot-guide')).toBe(guide);
    p.update({ ...base, guides: [1.5] });
    expect(p.element.querySelector('.plot-guide')).not.toBe(guide);
  });

  it('rounds an axis top up to 1, 2, 2.5 or 5 times a power of ten', () => {
    expect([0.7, 1, 1.2, 2.2, 3, 7, 120, 0].map(niceCeiling)).toEqual([1, 1, 2, 2.5, 5, 10, 200, 1]);
  });
});
