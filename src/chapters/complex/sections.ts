/**
 * The complex chapter's controls: each section builds its elements once and
 * returns how it redraws. Beside the view: the construction (its progress,
 * Play) and the examples; in the panel: p by its two parts, q by its angle
 * and, when it may leave the unit circle, its length. The parts of p and the
 * length r are not plain numeric state keys (a pair, an optional number), so
 * they are bound by `numberFields`, a small generator over the specs below.
 */
import type { Reads } from '../../app/chapter';
import { createSlider } from '../../ui/slider';
import { createToggles } from '../../ui/toggles';
import { el } from '../../ui/dom';
import {
  EXAMPLES,
  LENGTH_RANGE,
  POINT_DECIMALS,
  POINT_RANGE,
  pointOf,
  type ComplexKit,
  type ComplexState,
} from './model';
import type { ComplexKey } from './text.en';

/** A number field with its slider, bound to part of the state through `read` and `write`. */
interface NumberFieldSpec {
  readonly key: string;
  readonly label: ComplexKey;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly decimals: number;
  readonly read: (state: ComplexState) => number;
  /** The state keys `read` reads. */
  readonly reads: Reads<ComplexState>;
  readonly write: (value: number, state: ComplexState) => Partial<ComplexState>;
}

/** The other part of p stays as it is. */
const pointPart = (index: 0 | 1, key: string, label: ComplexKey): NumberFieldSpec => ({
  key,
  label,
  ...POINT_RANGE,
  step: 0.01,
  decimals: POINT_DECIMALS,
  read: (state) => pointOf(state)[index]!,
  reads: ['p'],
  write: (value, state) => ({ p: pointOf(state).map((part, i) => (i === index ? value : part)) }),
});

const POINT_FIELDS = [pointPart(0, 'px', 'complex.p.x'), pointPart(1, 'py', 'complex.p.y')] as const;
const LENGTH_FIELD: NumberFieldSpec = {
  key: 'r',
  label: 'complex.q.length',
  min: LENGTH_RANGE.min,
  max: LENGTH_RANGE.max,
  step: 0.01,
  decimals: 4,
  read: (state) => state.r ?? 1,
  reads: ['r'],
  write: (value) => ({ r: value }),
};

/** Builds the fields of `specs` into `container`, each redrawn from the state; returns their elements. */
function numberFields(kit: ComplexKit, container: HTMLElement, specs: readonly NumberFieldSpec[]): HTMLElement[] {
  return specs.map((spec) => {
    const field = createSlider(
      { ...spec, label: kit.t(spec.label) },
      spec.read(kit.state),
      (value) => kit.input(spec.write(value, kit.state)),
      kit.t,
    );
    container.append(field.element);
    kit.draw((_model, state) => field.set(spec.read(state)), spec.reads);
    return field.element;
  });
}

/** Beside the view: the construction's progress and Play, and the examples. */
export function constructionSection(kit: ComplexKit): void {
  const { t } = kit;
  kit.section('primary', t('complex.construct.section'), (root) => {
    kit.sliders(root, [{ key: 't', label: t('complex.construct.t'), step: 0.01 }]);
    const play = kit.playButton({
      play: t('complex.construct.play'),
      pause: t('complex.construct.stop'),
      step: t('complex.construct.step'),
    });
    const examples = el(
      'div',
      { className: 'panel-row complex-examples', role: 'group', 'aria-label': t('complex.examples') },
      el('span', { className: 'complex-examples-name', text: t('complex.examples') }),
    );
    examples.append(
      ...kit.presets(
        EXAMPLES.map(({ id, label, angle, r }) => ({ id, label, patch: { angle, r } })),
        { label: (example) => example.label, attribute: 'example' },
      ),
    );
    root.append(
      el(
        'div',
        { className: 'panel-row complex-play' },
        play,
        el('p', {
          className: 'hint',
          text: t(kit.reducedMotion ? 'complex.construct.reducedHint' : 'complex.construct.hint'),
        }),
      ),
      examples,
      el('p', { className: 'hint', text: t('complex.examples.hint') }),
    );
  });
}

/** p = x + yi by its two parts (it is also dragged in the plane). */
export function pointSection(kit: ComplexKit): void {
  const { t } = kit;
  kit.section('panel', t('complex.p.section'), (root) => {
    numberFields(kit, root, POINT_FIELDS);
    root.append(el('p', { className: 'hint', text: t('complex.p.hint') }));
  });
}

/** q by its angle, and on request by its length too (then it leaves the unit circle). */
export function turnSection(kit: ComplexKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('complex.q.section'),
    (root) => {
      kit.sliders(root, [{ key: 'angle', label: t('complex.q.angle'), step: 1, unit: '°' }]);
      root.append(el('p', { className: 'hint', text: t('complex.q.hint') }));
      // The free length is r being given: switched on at length 1, off by leaving r out.
      const free = createToggles(
        t('complex.q.free'),
        [{ value: 'on', label: t('complex.q.free'), hint: t('complex.q.freeHint') }],
        kit.state.r === null ? [] : ['on'],
        (values) => kit.input({ r: values.includes('on') ? 1 : null }),
        'complex-free',
      );
      // The label says it; a legend with the same words would be read twice.
      free.element.querySelector('legend')?.classList.add('visually-hidden');
      root.append(free.element);
      const [length] = numberFields(kit, root, [LENGTH_FIELD]);
      return (_model, state) => {
        free.set(state.r === null ? [] : ['on']);
        length!.hidden = state.r === null;
      };
    },
    { reads: ['r'] },
  );
}
