/**
 * The algebra chapter's controls: the multiplication table beside the view
 * (it chooses the product the cycle shows), and the two quaternions p and q,
 * each with its conjugate, magnitude and a button to normalize it. Each
 * builds its elements once and redraws from the model and the state; the
 * figures are figures.ts.
 */
import { QUAT_UNITS, unitQuaternion } from '../../math/algebra';
import { normalize, type Quat } from '../../math/quaternion';
import { el, nextId } from '../../ui/dom';
import { renderTex } from '../../ui/formula';
import { createGeneralQuatEditor } from '../../ui/generalQuatEditor';
import {
  COMPONENT_DECIMALS,
  COMPONENT_RANGE,
  OPERANDS,
  operandPatch,
  signedUnit,
  type AlgebraKit,
  type AlgebraModel,
  type AlgebraState,
  type Operand,
} from './model';
import { conjugateTex, normTex } from './tex';

/** Beside the view: the 16 products of 1, i, j, k as one radio group (rows a, columns b), and a way to put them into p and q. */
export function tableSection(kit: AlgebraKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('algebra.table.heading'),
    (root) => {
      const group = nextId('algebra-cell');
      const columns = QUAT_UNITS.map((b) => el('th', { scope: 'col', text: b, 'data-b': b }));
      const rows = QUAT_UNITS.map((a) => el('th', { scope: 'row', text: a, 'data-a': a }));
      const cells = new Map<string, HTMLInputElement>();
      const body = el('tbody');
      QUAT_UNITS.forEach((a, i) => {
        const row = el('tr', {}, rows[i]!);
        kit.model.table[i]!.forEach((product, j) => {
          const b = QUAT_UNITS[j]!;
          const text = signedUnit(product);
          const input = el('input', {
            type: 'radio',
            name: group,
            value: `${a},${b}`,
            'aria-label': t('algebra.table.cell', { a, b, product: text }),
            'data-cell': `${a}${b}`,
          });
          input.addEventListener('change', () => {
            if (input.checked) kit.input({ a, b });
          });
          cells.set(`${a}${b}`, input);
          row.append(
            el(
              'td',
              { 'data-sign': product.sign > 0 ? 'plus' : 'minus' },
              el('label', { className: 'algebra-cell' }, input, el('span', { text })),
            ),
          );
        });
        body.append(row);
      });
      const table = el(
        'table',
        { className: 'algebra-table' },
        el('thead', {}, el('tr', {}, el('th', { className: 'corner', text: 'a·b' }), ...columns)),
        body,
      );
      const use = el('button', {
        type: 'button',
        className: 'button',
        text: t('algebra.table.use'),
        'data-action': 'use-cell',
      });
      use.addEventListener('click', () =>
        kit.input({ p: unitQuaternion(kit.state.a), q: unitQuaternion(kit.state.b) }),
      );
      root.append(
        el('fieldset', { className: 'algebra-table-group' }, el('legend', { text: t('algebra.table.legend') }), table),
        el('div', { className: 'panel-row' }, use),
        el('p', { className: 'hint', text: t('algebra.table.useHint') }),
      );
      return (_model, state) => {
        cells.get(`${state.a}${state.b}`)!.checked = true;
        columns.forEach((th, j) => th.classList.toggle('chosen', QUAT_UNITS[j] === state.b));
        rows.forEach((th, i) => th.classList.toggle('chosen', QUAT_UNITS[i] === state.a));
      };
    },
    { reads: ['a', 'b'] },
  );
}

/** p and q: four fields each (any numbers, Apply or Enter), their conjugate and magnitude, normalize; and swapping them. */
export function operandsSection(kit: AlgebraKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('algebra.input.heading'),
    (root) => {
      root.append(el('p', { className: 'hint', text: t('algebra.input.hint') }));
      const cards = OPERANDS.map((key) => operandCard(kit, key));
      const swap = el('button', {
        type: 'button',
        className: 'button',
        text: t('algebra.swap'),
        'data-action': 'swap',
      });
      swap.addEventListener('click', () => kit.input({ p: kit.state.q, q: kit.state.p }));
      root.append(...cards.map((card) => card.element), el('div', { className: 'panel-row' }, swap));
      return (model, state) => {
        for (const card of cards) card.draw(model, state);
      };
    },
    // A card also compares state[key] with what its editor shows (`shown`), which only a change of p or q sets.
    { reads: ['p', 'q'] },
  );
}

/** One quaternion's editor and what the chapter says about it. */
function operandCard(kit: AlgebraKit, key: Operand) {
  const { t } = kit;
  // The value the editor shows: it is told of a new one only when it comes from elsewhere (normalize, swap, the table).
  let shown: Quat = kit.state[key];
  const editor = createGeneralQuatEditor({
    name: key,
    value: shown,
    range: COMPONENT_RANGE,
    decimals: COMPONENT_DECIMALS,
    t,
    onChange: (value) => {
      shown = value;
      kit.input(operandPatch(key, value));
    },
  });
  const conjugate = el('div', { className: 'formula', 'data-formula': `${key}-conjugate` });
  const magnitude = el('div', { className: 'formula', 'data-formula': `${key}-norm` });
  const status = el('p', { className: 'algebra-unit', 'data-unit-status': key });
  const normalizeButton = el('button', {
    type: 'button',
    className: 'button',
    text: t('algebra.normalize', { name: key }),
    'data-action': `normalize-${key}`,
  });
  normalizeButton.addEventListener('click', () => {
    const value = kit.state[key];
    if (!kit.model[key].zero) kit.input(operandPatch(key, normalize(value)));
  });
  const element = el(
    'div',
    { className: `algebra-operand algebra-operand-${key}` },
    editor.element,
    conjugate,
    magnitude,
    el('div', { className: 'panel-row' }, normalizeButton, status),
  );
  return {
    element,
    draw(model: AlgebraModel, state: AlgebraState) {
      if (state[key] !== shown) {
        shown = state[key];
        editor.set(shown);
      }
      const facts = model[key];
      renderTex(conjugate, conjugateTex(key, facts.conjugate));
      renderTex(magnitude, normTex(key, facts.value, facts.norm));
      status.textContent = t(facts.zero ? 'algebra.unit.zero' : facts.unit ? 'algebra.unit.yes' : 'algebra.unit.no', {
        name: key,
      });
      status.dataset.unit = facts.zero ? 'zero' : facts.unit ? 'yes' : 'no';
      normalizeButton.disabled = facts.zero || facts.unit;
    },
  };
}
