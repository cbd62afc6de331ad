/**
 * The slerp chapter's figures: the proof with live numbers, the speed of
 * slerp against nlerp and lerp, and what happens when p ≈ q. Each builds its
 * elements once and returns how it redraws from the model.
 */
import { SLERP_LINEAR_THRESHOLD } from '../../math/quaternion';
import { radToDeg } from '../../math/vector';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtSci, fmtSmall } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { PLAIN_GAP, WIDE_PRESET, type SlerpKit } from './model';
import { createSpeedPlots } from './plots';
import { presetButtons } from './sections';
import { proofTex, sumTex } from './tex';

/** The lecture's proof (11.23–11.25): cos φ, l1 and l2 from the heights, and s = l1·p + l2·q. */
export function proofSection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('slerp.proof.section'),
    (root) => {
      const proof = el('div', { className: 'formula slerp-proof', 'data-formula': 'proof' });
      const sum = el('div', { className: 'formula slerp-sum', 'data-formula': 'sum' });
      const note = el('p', { className: 'hint', 'data-readout': 'proof-note' });
      root.append(el('p', { className: 'hint', text: t('slerp.proof.hint') }), proof, sum, note);
      return (model) => {
        renderTex(proof, proofTex(model.path, model.point));
        renderTex(sum, sumTex(model.path, model.point));
        note.textContent = model.proof ? t(`slerp.proof.${model.proof}`) : '';
      };
    },
    // model.path and model.point.
    { reads: ['p', 'q', 'long', 't'] },
  );
}

/** The turn from p against t (slerp straight, nlerp bent) and the length of lerp's point. */
export function speedSection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('slerp.speed.section'),
    (root) => {
      const plots = createSpeedPlots(t);
      const now = el('p', { className: 'slerp-readout-line', 'data-readout': 'speed' });
      const norm = el('p', { className: 'slerp-readout-line', 'data-readout': 'norm' });
      // How big nlerp's bend is on this path, and a path where it is plain when it is not.
      const gap = el('p', { className: 'slerp-gap-text', 'data-readout': 'gap' });
      const wide = presetButtons(kit, [WIDE_PRESET])[0]!;
      const gapRow = el('div', { className: 'panel-row slerp-gap' }, gap, wide);
      root.append(
        el('div', { className: 'slerp-plots' }, plots.turnPlot, plots.normPlot),
        plots.legend,
        gapRow,
        now,
        norm,
        el('p', { className: 'hint', text: t('slerp.speed.hint') }),
      );
      return (model, state) => {
        const { point, speed } = model;
        const plain = model.gap.share >= PLAIN_GAP;
        gapRow.hidden = !model.showNlerp;
        gap.textContent = t(plain ? 'slerp.speed.gapPlain' : 'slerp.speed.gapSmall', {
          gap: fmtDeg(radToDeg(model.gap.turn)),
          t: fmt(model.gap.t),
          share: `${fmt(100 * model.gap.share, 1)}%`,
        });
        wide.hidden = plain;
        plots.update({
          curves: model.curves,
          t: state.t,
          turn: model.path.turn,
          turnSlerp: point.turnSlerp,
          turnNlerp: point.turnNlerp,
          lerpNorm: point.lerpNorm,
          showNlerp: model.showNlerp,
          showLerp: model.showLerp,
        });
        const orUndefined = (v: number | null) => (v === null ? t('slerp.speed.undefined') : fmtDeg(v));
        now.textContent = model.showNlerp
          ? t('slerp.speed.nowBoth', {
              t: fmt(state.t),
              slerp: fmtDeg(speed.slerp),
              nlerp: orUndefined(speed.nlerp),
              rate: fmtDeg(speed.rate),
              nrate: orUndefined(speed.nlerpRate),
            })
          : t('slerp.speed.now', { t: fmt(state.t), slerp: fmtDeg(speed.slerp), rate: fmtDeg(speed.rate) });
        norm.hidden = !model.showLerp;
        norm.textContent = t('slerp.speed.norm', { norm: fmt(point.lerpNorm), min: fmt(model.lerpMin) });
      };
    },
    // p, q and `long` through the path, curves and gap; t through model.point and speed; `show` through showNlerp/Lerp.
    { reads: ['p', 'q', 'long', 't', 'show'] },
  );
}

/** p ≈ q: sin φ → 0, slerp's fallback, and what a naive acos(p·q) would get. */
export function nearSection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('slerp.near.section'),
    (root) => {
      const numbers = el('p', { className: 'slerp-readout-line', 'data-readout': 'near' });
      const status = el('p', { className: 'slerp-near-status', 'data-readout': 'fallback' });
      const naive = el('p', { className: 'hint', 'data-readout': 'naive' });
      root.append(numbers, status, naive);
      return (model) => {
        const { path, point } = model;
        const sin = fmtSmall(point.sinPhi);
        numbers.textContent = `p·q = ${fmt(path.dot, 12)} · φ = ${fmtSmall(path.phi)} rad · sin φ = ${sin}`;
        status.textContent =
          model.near === 'fallback'
            ? t('slerp.near.fallback', {
                threshold: `1 − ${fmtSci(1 - SLERP_LINEAR_THRESHOLD, 0)}`,
                l1: fmt(point.l1),
                l2: fmt(point.l2),
              })
            : model.near === 'accurate'
              ? t('slerp.near.accurate')
              : t('slerp.near.normal', { sin: fmt(point.sinPhi) });
        status.classList.toggle('active', model.near === 'fallback');
        const n = point.naive;
        naive.textContent =
          model.naive === 'nan'
            ? t('slerp.near.naiveNaN', { phi: fmtSmall(n.phi) })
            : model.naive === 'digits'
              ? t('slerp.near.naiveDigits', {
                  phi: fmtSci(n.phi, 12),
                  stable: fmtSci(path.phi, 12),
                  error: fmtSci(model.naiveError, 1),
                  l1: fmt(n.l1),
                  l2: fmt(n.l2),
                })
              : t('slerp.near.naive', { l1: fmt(n.l1), l2: fmt(n.l2) });
      };
    },
    // model.path, and model.point (its l1, l2 and the naive ones with t).
    { reads: ['p', 'q', 'long', 't'] },
  );
}
