// @vitest-environment happy-dom
/**
 * A figure's marks are kept between redraws: the element in the same place with the same tag is moved, not made
 * again, an attribute left out is removed, and what a redraw no longer draws goes. The slerp circle, which Play
 * redraws every frame, keeps its elements so.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { createMarks } from '../../src/ui/marks';
import { svg } from '../../src/ui/svg';
import { mountForTest, type TestMount } from './mount';

describe('createMarks', () => {
  it('keeps an element in its place and writes only what changed', () => {
    const group = svg('g');
    const marks = createMarks(group);
    marks.line([0, 0], [1, 1], 'vec', { 'marker-end': 'url(#m)' });
    marks.dot([0.5, 0.25], 0.1, 'pt', { 'data-role': 's' });
    marks.label([1, 2], 'p', 'lbl');
    marks.end();
    const [line, dot, label] = [...group.children];
    expect(dot!.getAttribute('cx')).toBe('0.5000');

    marks.line([0, 0], [2, 0], 'vec');
    marks.dot([0.75, 0.25], 0.1, 'pt', { 'data-role': 's' });
    marks.label([1, 2], 'q', 'lbl');
    marks.end();
    expect([...group.children]).toEqual([line, dot, label]);
    expect(line!.getAttribute('x2')).toBe('2.0000');
    expect(line!.hasAttribute('marker-end')).toBe(false);
    expect(dot!.getAttribute('cx')).toBe('0.7500');
    expect(label!.textContent).toBe('q');
  });

  it('removes what a redraw no longer places, and makes a new element where the tag differs', () => {
    const group = svg('g');
    const marks = createMarks(group);
    marks.line([0, 0], [1, 0], 'a');
    marks.line([0, 0], [0, 1], 'b');
    marks.dot([0, 0], 1, 'c');
    marks.end();
    const first = group.children[0];
    marks.line([0, 0], [1, 0], 'a');
    marks.dot([0, 0], 1, 'c');
    marks.end();
    expect(group.children).toHaveLength(2);
    expect(group.children[0]).toBe(first);
    expect(group.children[1]!.localName).toBe('circle');
    marks.end();
    expect(group.children).toHaveLength(0);
  });

  it('draws an axis with a tick across it at each point given', () => {
    const group = svg('g');
    const marks = createMarks(group);
    marks.axis(
      [0, 0],
      [10, 0],
      [
        [2, 0],
        [4, 0],
      ],
      0.5,
      'axis',
    );
    marks.end();
    const ticks = [...group.querySelectorAll('line.tick')];
    expect(ticks.map((tick) => [tick.getAttribute('x1'), tick.getAttribute('y1'), tick.getAttribute('y2')])).toEqual([
      ['2.0000', '-0.5000', '0.5000'],
      ['4.0000', '-0.5000', '0.5000'],
    ]);
  });
});

let mounted: TestMount | null = null;
afterEach(() => mounted?.dispose());

describe('the slerp circle', () => {
  it('moves its s dot to the new t instead of drawing a new one', async () => {
    mounted = await mountForTest('slerp', 'p=0,0,0,1&q=0,0.7071068,0,0.7071068&t=0.5');
    const s = mounted.find('.slerp-circle [data-role="s"]');
    const circleNodes = [...mounted.find('.slerp-circle').querySelectorAll('*')];
    const x = s.getAttribute('cx');
    mounted.chapter.step(1);
    await mounted.frame();
    expect(mounted.find('.slerp-circle [data-role="s"]')).toBe(s);
    expect(s.getAttribute('cx')).not.toBe(x);
    // Nothing of the circle was made again: every element now was there before.
    const now = [...mounted.find('.slerp-circle').querySelectorAll('*')];
    expect(now.filter((node) => !circleNodes.includes(node))).toEqual([]);
  });
});
