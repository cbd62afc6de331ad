/**
 * The pipeline chapter's sections: each builds its elements once and returns
 * how it redraws from the model. Beside the view: t, play and the steps, a
 * key in or out, the starting points; in the panel: slerp or squad, the
 * chosen key (Euler angles, axis and angle, or components) and its time, and
 * the comparison with blending matrices; with the formulas: the three steps.
 */
import { radToDeg } from '../../math/vector';
import type { Quat } from '../../math/quaternion';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { createKeyEditor } from '../../ui/keyEditor';
import { createQuatEditor } from '../../ui/quatEditor';
import { keySpacing, keyTrackControls } from '../../ui/timeline';
import { keyPatch, keyTimePatch, subscripted } from '../../app/track';
import { segmentTex } from '../../ui/trackTex';
import {
  FRAME_RATE,
  INTERPOLATIONS,
  PLAY_SECONDS,
  PRESETS,
  keysSpec,
  type PipelineKit,
  type PipelineModel,
} from './model';
import { lerpedTex, matrixStepTex, slerpTex, squadTex } from './tex';
import { T_SLIDER_STEP } from '../../ui/slider';

/** A key as the state keeps it: x, y, z, w. */
export const keyValues = (q: Quat): number[] => [q.x, q.y, q.z, q.w];

/** Beside the view: t, Play, the steps by key and by frame, a key in at t or the chosen one out, q(t), and the starting points. */
export function timeSection(kit: PipelineKit): void {
  const { t } = kit;
  kit.section(
    'primary',
    t('pipeline.time'),
    (root) => {
      kit.sliders(root, [{ key: 't', label: t('pipeline.t'), step: T_SLIDER_STEP }]);
      const controls = keyTrackControls(kit, t as (key: string) => string, {
        ns: 'pipeline',
        step: 'Frame',
        spec: keysSpec,
        current: () => keyValues(kit.model.q),
      });
      const where = el('p', { className: 'pipe-readout', 'data-readout': 'segment' });
      const q = el('output', { 'data-readout': 'q' });
      const presets = el(
        'div',
        { className: 'panel-row pipe-presets' },
        el('span', { className: 'hint', text: t('pipeline.presets') }),
      );
      presets.append(
        ...kit.presets(
          PRESETS.map((preset) => ({ id: preset.id, patch: { keys: preset.keys, times: null, t: 0, key: 0 } })),
          { label: (preset) => t(`pipeline.preset.${preset.id}`) },
        ),
      );
      root.append(
        controls.element,
        where,
        el('p', { className: 'pipe-readout' }, el('span', { text: 'q(t) = ' }), q),
        presets,
      );
      return (model, state) => {
        controls.update(model, state, model.frames);
        const { segment } = model;
        where.textContent = t('pipeline.where', {
          from: subscripted('k', segment.index),
          to: subscripted('k', segment.index + 1),
          u: fmt(segment.u),
        });
        q.textContent = fmtQuat(model.q);
      };
    },
    // The track's buttons: t, the key times, addBlock, the number of keys and the chosen one (keys, times, t, key);
    // q(t) by slerp or squad (interp).
    { reads: ['keys', 'times', 't', 'key', 'interp'] },
  );
}

/** slerp (the lecture's) or squad. */
export function interpolationSection(kit: PipelineKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('pipeline.interp'),
    (root) => {
      kit.choice(
        root,
        'interp',
        t('pipeline.interp'),
        INTERPOLATIONS.map((value) => ({ value, label: value, title: t(`pipeline.interp.${value}`) })),
        { legendHidden: true },
      );
      const hint = el('p', { className: 'hint' });
      root.append(hint);
      return (_model, state) => {
        hint.textContent = t(`pipeline.interp.${state.interp}`);
      };
    },
    { reads: ['interp'] },
  );
}

/** The chosen key: by Euler angles, axis and angle, or components (or the gizmo in the view), and its time. */
export function keysSection(kit: PipelineKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('pipeline.keys'),
    (root) => {
      const editor = createKeyEditor({
        t,
        name: 'pipeline-key',
        labels: {
          choose: t('pipeline.choose'),
          time: (key) => t('pipeline.keyTime', { key }),
          firstTime: t('pipeline.firstTime'),
          lastTime: t('pipeline.lastTime'),
        },
        onChoose: (key) => kit.input({ key }),
        onTime: (index, time) => kit.input(keyTimePatch(kit.state, index, time)),
      });
      // One quaternion editor for the chosen key, made again when another key is chosen (its legend names the key).
      let shown: { index: number; value: readonly number[]; editor: ReturnType<typeof createQuatEditor> } | null = null;
      const spacing = keySpacing(kit, t as (key: string) => string, 'pipeline');
      root.append(editor.element, el('p', { className: 'hint', text: t('pipeline.gizmoHint') }), spacing.element);
      return (model, state) => {
        editor.update({ keys: state.keys, times: model.times, chosen: model.chosen });
        const index = model.chosen,
          value = state.keys[index]!;
        if (shown?.index !== index) {
          const quatEditor = createQuatEditor({
            name: subscripted('q', index),
            value: model.rows[index]!.given,
            t,
            mode: state.mode,
            onMode: (mode) => kit.input({ mode }),
            onChange: (q) => {
              const patch = keyPatch(kit.state, index, keyValues(q), keysSpec);
              if (shown) shown.value = patch.keys[index]!;
              kit.input(patch);
            },
          });
          shown = { index, value, editor: quatEditor };
          editor.extra.replaceChildren(quatEditor.element);
        } else {
          // The way of editing, as undo or R may have set it.
          shown.editor.setMode(state.mode);
          if (shown.value !== value) {
            // A value from elsewhere (the gizmo, a preset, a new key): the editor shows it, keeping its own note
            // otherwise.
            shown.value = value;
            shown.editor.set(model.rows[index]!.given);
          }
        }
        spacing.update(model.times, state.times !== null);
      };
    },
    { reads: ['keys', 'times', 'key', 'mode'] },
  );
}

/** Why the recipe blends quaternions and not matrices: the blend of two rotation matrices is no rotation. */
export function compareSection(kit: PipelineKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('pipeline.compare'),
    (root) => {
      kit.checkbox(root, 'mlerp', t('pipeline.compare.toggle'));
      const formula = el('div', { className: 'formula', 'data-formula': 'lerped' });
      const note = el('p', { className: 'pipe-readout', 'data-readout': 'lerped' });
      root.append(formula, note);
      return (model, state) => {
        formula.hidden = note.hidden = !state.mlerp;
        if (!state.mlerp) return;
        renderTex(formula, lerpedTex(model));
        note.textContent = t(
          model.lerpedDeterminant < 1 - 5e-5 ? 'pipeline.compare.shrinks' : 'pipeline.compare.same',
          {
            det: fmt(model.lerpedDeterminant),
            right: fmt(model.determinant),
          },
        );
      };
    },
    // The blend of the key matrices at the segment's u (keys, times, t); q(t)'s determinant (and interp).
    { reads: ['mlerp', 'keys', 'times', 't', 'interp'] },
  );
}

/** Speeds over the segment in degrees per second of the playback. */
function speedText(kit: PipelineKit, model: PipelineModel): string {
  const perSecond = model.speeds.map((v) => radToDeg(v) / PLAY_SECONDS);
  const lo = Math.min(...perSecond),
    hi = Math.max(...perSecond);
  return hi - lo < 1e-6
    ? kit.t('pipeline.speed.constant', { speed: fmtDeg(lo) })
    : kit.t('pipeline.speed.varies', { lo: fmtDeg(lo), hi: fmtDeg(hi) });
}

const TABLE_HEAD = ['pipeline.table.key', 'pipeline.table.time', 'pipeline.table.q', 'pipeline.table.dot'] as const;

/** The lecture's summary as three live steps: the keys, the in-between at t, its matrix. */
export function stepsSection(kit: PipelineKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('pipeline.steps'),
    (root) => {
      const table = el('table', { className: 'pipe-keys', 'data-table': 'keys' });
      const flips = el('div', { className: 'pipe-flips', 'aria-live': 'polite' });
      const u = el('div', { className: 'formula', 'data-formula': 'u' });
      const step2 = el('div', { className: 'formula', 'data-formula': 'interpolated' });
      const speed = el('p', { className: 'pipe-readout', 'data-readout': 'speed' });
      // The seconds and the frames the speeds are per: Play's length is fixed, so it is written once.
      const playback = el('p', {
        className: 'pipe-readout',
        'data-readout': 'playback',
        text: t('pipeline.playback', { seconds: PLAY_SECONDS, rate: FRAME_RATE }),
      });
      const step3 = el('div', { className: 'formula', 'data-formula': 'matrix' });
      const det = el('p', { className: 'pipe-readout', 'data-readout': 'determinant' });
      const heading = (key: 'pipeline.step1' | 'pipeline.step2' | 'pipeline.step3') =>
        el('h3', { className: 'pipe-step', text: t(key) });
      root.append(
        el(
          'ol',
          { className: 'pipe-steps' },
          el(
            'li',
            {},
            heading('pipeline.step1'),
            // It scrolls sideways on a narrow screen: a Tab stop, named, so that the keyboard can scroll it too.
            el(
              'div',
              { className: 'pipe-table-wrap', tabIndex: 0, role: 'region', 'aria-label': t('pipeline.step1') },
              table,
            ),
            flips,
          ),
          el('li', {}, heading('pipeline.step2'), u, step2, playback, speed),
          el('li', {}, heading('pipeline.step3'), step3, det),
        ),
      );
      let shownRows = '';
      return (model, state) => {
        const i = model.segment.index;
        const rowsKey = JSON.stringify([model.rows, i, t('pipeline.table.key')]);
        if (rowsKey !== shownRows) {
          shownRows = rowsKey;
          const head = el('tr', {}, ...TABLE_HEAD.map((k) => el('th', { scope: 'col', text: t(k) })));
          const body = model.rows.map((row, k) => {
            const name = subscripted('q', k);
            const value = row.negated ? `−${name} = ${fmtQuat(row.used)}` : fmtQuat(row.used);
            return el(
              'tr',
              {
                className: k === i || k === i + 1 ? 'current' : '',
                'data-key': k,
                'data-negated': String(row.negated),
              },
              el('th', { scope: 'row', text: name }),
              el('td', { text: fmt(row.time) }),
              el('td', { className: 'pipe-q', text: value }),
              el('td', { text: row.dotBefore === null ? '—' : fmt(row.dotBefore) }),
            );
          });
          table.replaceChildren(el('thead', {}, head), el('tbody', {}, ...body));
          const notes = model.rows.flatMap((row, k) =>
            row.negated
              ? [
                  el('p', {
                    className: 'pipe-flip',
                    'data-flip': k,
                    text: t('pipeline.flip', {
                      key: subscripted('q', k),
                      before: subscripted('q', k - 1),
                      dot: fmt(row.dotBefore!),
                    }),
                  }),
                ]
              : [],
          );
          flips.replaceChildren(
            ...(notes.length ? notes : [el('p', { className: 'hint', text: t('pipeline.noFlip') })]),
          );
        }
        renderTex(u, segmentTex(state.t, i, model.times[i]!, model.times[i + 1]!, model.segment.u));
        renderTex(step2, model.how.kind === 'slerp' ? slerpTex(model) : squadTex(model));
        speed.textContent = speedText(kit, model);
        renderTex(step3, matrixStepTex(model));
        det.textContent = t('pipeline.determinant', { det: fmt(model.determinant) });
      };
    },
    // The key rows (keys, times), the segment at t, q(t) by slerp or squad (interp), its speeds and matrix.
    { view: 'steps', className: 'pipe-steps-section', reads: ['keys', 'times', 't', 'interp'] },
  );
}
