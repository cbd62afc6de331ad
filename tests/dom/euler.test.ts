// @vitest-environment happy-dom
/**
 * The Euler chapter mounted in a DOM, without a browser: the lecture's matrix to the digit, in data-state and in
 * the typeset formula; a typed angle moving it and the URL; ← / → stepping the pose.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { poseAfter } from '../../src/chapters/euler/model';
import { mountForTest, type TestMount } from './mount';
import { texEntries } from './tex';
import { f4, SLIDE_EULER_QUERY, SLIDE_MATRIX } from '../helpers/lecture';

/** The slide's Rz(−45°) Ry(60°) Rx(45°), to the 4 decimals the page shows. */
const SLIDE = SLIDE_MATRIX;
const LECTURE = SLIDE_EULER_QUERY;

interface EulerState {
  matrix: number[];
  pose: number[];
  x: number;
  step: number;
}

let mounted: TestMount | null = null;
afterEach(() => mounted?.dispose());

describe('euler in a DOM', () => {
  it('shows the lecture’s Rz(−45°) Ry(60°) Rx(45°) in data-state and in the formula, factor by factor', async () => {
    mounted = await mountForTest('euler', LECTURE);
    expect((await mounted.state<EulerState>()).matrix.map(f4)).toEqual(SLIDE);
    const formula = mounted.find('[data-formula="main"] .katex-html');
    // The three factors, then their product: the last nine entries are the slide's matrix.
    expect(texEntries(formula, 'm-entry').slice(-9)).toEqual(SLIDE);
  });

  it('follows a typed angle, key by key, into the matrix and the URL; a bad one keeps the last good value', async () => {
    mounted = await mountForTest('euler', LECTURE);
    await mounted.type('input.number-field[data-key="x"]', '30');
    expect((await mounted.state<EulerState>()).x).toBe(30);
    expect(mounted.changes.at(-1)).toMatchObject({ x: 30 });
    await mounted.type('input.number-field[data-key="y"]', 'abc');
    expect(mounted.find('[data-field="y"] .field-error').textContent).toBe('Type a number. Kept 60.00.');
  });

  it('steps the pose with ← / → (the step is its one source)', async () => {
    mounted = await mountForTest('euler', LECTURE);
    mounted.chapter.step(-1);
    const state = await mounted.state<EulerState>();
    expect(state.step).toBe(2);
    expect(state.pose.map(f4)).toEqual(poseAfter({ x: 45, y: 60, z: -45 }, 'xyz', 2).map(f4));
    expect(mounted.find('.step-status').textContent).toBe(
      mounted.text('euler.step.world', { n: 2, angle: '60.00°', axis: 'y' }),
    );
  });
});
