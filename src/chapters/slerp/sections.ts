/**
 * The slerp chapter's controls: each section builds its elements once and
 * returns how it redraws from the model. Beside the view: t, Play and the
 * starting points; in the panel: p and q, the shortest path, the projection
 * and the comparisons. The figures (proof, speed, p ≈ q) are figures.ts.
 */

import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat } from '../../ui/format';
import { COMPARISONS, FRAMES, POLES, PRESETS, presetPatch, type Preset, type SlerpKit } from './model';
import { T_SLIDER_STEP } from '../../ui/slider';

/** Buttons that start from presets (p, q, t and the way). */
export function presetButtons(kit: SlerpKit, presets: readonly Preset[]): HTMLButtonElement[] {
  return kit.presets(
    presets.map((preset) => ({ id: preset.id, patch: presetPatch(preset) })),
    { label: (preset) => kit.t(`slerp.preset.${preset.id}`) },
  );
}

/** Beside the view: t (slider, Play, the live s and its coefficients), the starting points and the S³ camera. */
export function tSection(kit: SlerpKit): void {
  const { t } = kit;
  // No title: the slider says what t is, and the stage keeps its height for the views.
  kit.section(
    'primary',
    null,
    (root) => {
      kit.sliders(root, [{ key: 't', label: t('slerp.t.label'), step: T_SLIDER_STEP }]);
      const play = kit.playButton({ play: t('slerp.play'), pause: t('slerp.pause'), step: t('slerp.step') });
      const s = el('output', { className: 'slerp-readout', 'data-readout': 's' });
      const coefficients = el('p', { className: 'slerp-readout-line', 'data-readout': 'coefficients' });
      const presets = el(
        'div',
        { className: 'panel-row slerp-presets' },
        el('p', { className: 'hint', text: t('slerp.presets') }),
        ...presetButtons(kit, PRESETS),
      );
      // The S³ camera: pressing the framing in use aims it again (after an orbit), hence buttons rather than a radio
      // group.
      const frames = FRAMES.map((frame) => {
        const button = el('button', {
          type: 'button',
          className: 'button',
          text: t(`slerp.frame.${frame}`),
          'data-frame': frame,
        });
        button.addEventListener('click', () => kit.input({ frame, reframe: kit.state.reframe + 1 }));
        return button;
      });
      root.append(
        el(
          'div',
          { className: 'panel-row slerp-play' },
          play,
          el('p', { className: 'hint', text: t(kit.reducedMotion ? 'slerp.play.reducedHint' : 'slerp.play.hint') }),
        ),
        // Notation, the same in every language.
        el('p', { className: 'slerp-readout-line' }, el('span', { text: 's = slerp(p, q, t) =' }), ' ', s),
        coefficients,
        presets,
        el(
          'div',
          { className: 'panel-row slerp-frames', role: 'group', 'aria-label': t('slerp.frame.legend') },
          el('p', { className: 'hint', text: t('slerp.frame.legend') }),
          ...frames,
        ),
      );
      return (model, state) => {
        s.textContent = fmtQuat(model.point.s);
        const { l1, l2 } = model.point;
        coefficients.textContent = `φ = ${fmtDeg(model.phiDeg)} · l₁ = ${fmt(l1)} · l₂ = ${fmt(l2)}`;
        frames.forEach((button, i) => button.setAttribute('aria-pressed', String(FRAMES[i] === state.frame)));
      };
    },
    // p, q, `long` and t through model.point and phiDeg.
    { reads: ['p', 'q', 'long', 't', 'frame'] },
  );
}

/** p and q, each by Euler angles, axis and angle, or components. */
export function keySection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section('panel', t('slerp.keys'), (root) => {
    kit.quatEditor(root, 'p', { name: 'p', modeKey: 'pmode' });
    kit.quatEditor(root, 'q', { name: 'q', modeKey: 'qmode' });
  });
}

/** p·q, the flip to −q when it is negative, and the long way on request. */
export function shortSection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('slerp.short.section'),
    (root) => {
      const dot = el('p', { className: 'slerp-readout-line', 'data-readout': 'dot' });
      const flip = el('p', { className: 'slerp-flip', role: 'status', 'aria-live': 'polite', 'data-notice': 'flip' });
      const turns = el('p', { className: 'slerp-turns', 'data-readout': 'turns' });
      root.append(dot, flip);
      kit.checkbox(root, 'long', t('slerp.short.toggle'));
      root.append(turns);
      return (model, state) => {
        const { path } = model;
        dot.textContent = `p·q = ${fmt(path.dot)}`;
        flip.textContent = path.farSide
          ? t(state.long ? 'slerp.short.longOn' : 'slerp.short.flip', { dot: fmt(path.dot), phi: fmtDeg(model.phiDeg) })
          : '';
        flip.hidden = !path.farSide;
        const theta = fmtDeg(model.thetaDeg);
        turns.textContent = path.farSide
          ? t(state.long ? 'slerp.short.turnsLong' : 'slerp.short.turnsShort', {
              theta,
              other: fmtDeg(360 - model.thetaDeg),
            })
          : t(state.long ? 'slerp.short.longSame' : 'slerp.short.near', { theta });
      };
    },
    // p·q, farSide and θ from p and q; φ (model.phiDeg) and the words from `long` too.
    { reads: ['p', 'q', 'long'] },
  );
}

/** The pole of the stereographic view, which points it sends far away, and the comparisons drawn with slerp. */
export function projectionSection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section(
    'panel',
    t('slerp.proj.section'),
    (root) => {
      const poles = POLES.map((value) => ({
        value,
        label: value === 'auto' ? t('slerp.proj.auto') : value.replace('-', '−'),
        title: t(`slerp.pole.${value}`),
      }));
      kit.choice(root, 'pole', t('slerp.proj.pole'), poles);
      const used = el('p', { className: 'slerp-readout-line', 'data-readout': 'pole' });
      const far = el('p', { className: 'hint', 'data-readout': 'far' });
      root.append(used, far, el('p', { className: 'hint', text: t('slerp.proj.grid') }));
      kit.toggles(
        root,
        'show',
        t('slerp.compare.legend'),
        COMPARISONS.map((value) => ({ value, label: t(`slerp.compare.${value}`) })),
      );
      return (model, state) => {
        const { pole } = model;
        used.textContent = t(state.pole === 'auto' ? 'slerp.proj.usedAuto' : 'slerp.proj.used', {
          pole: model.poleText,
          value: `(${[pole.x, pole.y, pole.z, pole.w].map((c) => fmt(c, 1)).join(', ')})`,
        });
        const notes: string[] = [];
        if (model.farNames.length) notes.push(t('slerp.proj.far', { names: model.farNames.join(', ') }));
        if (model.poleNames.length) notes.push(t('slerp.proj.atPole', { names: model.poleNames.join(', ') }));
        far.textContent = notes.length ? notes.join(' ') : t('slerp.proj.allNear');
      };
    },
    // The pole in use from `pole` (p and q for `auto`); farNames and poleNames from the picture (p, q, `long`) and
    // where s lands (t).
    { reads: ['pole', 'p', 'q', 'long', 't'] },
  );
}
