/**
 * Chapter "slerp on the 4D unit sphere": three linked views of the same p, q
 * and t — the great circle of the lecture's proof (Fig. 11.11 b) with the
 * parallelogram s = l1·p + l2·q, the unit quaternions as S³ in stereographic
 * projection, and a teapot turned by s — with the shortest-path rule, the
 * speed of slerp against nlerp and lerp, and what slerp does when p ≈ q.
 */
import { defineChapter } from '../../app/chapter';
import type { Translate } from '../../i18n';
import { boolParam, enumParam, listParam, numberParam, quatParam, type StateOf } from '../../app/params';
import { IDENTITY, SLERP_LINEAR_THRESHOLD, type Quat } from '../../math/quaternion';
import { el } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { matrixTex, renderTex } from '../../ui/formula';
import { createLayout, panelSection as section } from '../../ui/layout';
import { createQuatEditor, type QuatEditMode } from '../../ui/quatEditor';
import { createSegmented } from '../../ui/segmented';
import { createSliders } from '../../ui/slider';
import { createToggles } from '../../ui/toggles';
import { createCircleView } from './circle';
import {
  POLES, circleTicks, placePoint, poleName, referenceGrid, resolvePole, slerpPath, slerpPoint, speedCurves, spherePicture,
  type PoleName, type ReferenceGrid, type SlerpPath, type SpeedCurves, type SpherePicture, type CircleTicks, type Placed,
} from './model';
import { createSpeedPlots } from './plots';
import { createSlerpScene } from './scene';

const VIEWS = ['all', 'circle', 'sphere', 'teapot'] as const;
const COMPARISONS = ['nlerp', 'lerp'] as const;
const MODES = ['euler', 'axis', 'components'] as const satisfies readonly QuatEditMode[];
/** The default q: a 120° turn about the oblique axis (1, 1, 1), which carries x to y, y to z and z to x. */
const DEFAULT_Q: Quat = { x: 0.5, y: 0.5, z: 0.5, w: 0.5 };
/** Seconds that Play takes from t = 0 to t = 1. */
const PLAY_SECONDS = 4;
/** With reduced motion, Play steps t by this much instead of animating. */
const REDUCED_STEP = 0.1;
const DEG = 180 / Math.PI;
/** The naive acos(p·q) is worth pointing out once it has lost this much of φ (relative). */
const NAIVE_VISIBLE_ERROR = 1e-12;

const params = [
  quatParam('p', IDENTITY),
  quatParam('q', DEFAULT_Q),
  numberParam('t', { default: 0.3, min: 0, max: 1, decimals: 4 }),
  enumParam('pole', POLES, 'auto'),
  boolParam('long', false),
  listParam('show', COMPARISONS, ['nlerp']),
  enumParam('view', VIEWS, 'all'),
  enumParam('pmode', MODES, 'euler'),
  enumParam('qmode', MODES, 'euler'),
] as const;
type SlerpState = StateOf<typeof params>;

/** Starting points worth a look, declared as data. */
const PRESETS = [
  { id: 'default', p: IDENTITY, q: DEFAULT_Q, t: 0.3 },
  // The example of the issue: 90° about y, halfway: s = (0, sin 22.5°, 0, cos 22.5°).
  { id: 'half', p: IDENTITY, q: { x: 0, y: 0.7071068, z: 0, w: 0.7071068 }, t: 0.5 },
  // 240° about z: p·q = −½, so slerp takes −q, the 120° turn the other way.
  { id: 'far', p: IDENTITY, q: { x: 0, y: 0, z: 0.866025, w: -0.5 }, t: 0.5 },
  // 2·10⁻⁶ rad about z: p·q > 1 − 10⁻¹², inside slerp's fallback.
  { id: 'near', p: IDENTITY, q: { x: 0, y: 0, z: 0.000001, w: 1 }, t: 0.5 },
] as const;

export default defineChapter({
  id: 'slerp',
  title: 'chapter.slerp.title',
  params,
  mount(host, ctx) {
    const { t } = ctx;
    let state: SlerpState = ctx.state;
    let stopPlay: (() => void) | null = null;

    const layout = createLayout(host, {
      id: 'slerp',
      title: t('chapter.slerp.title'),
      intro: [t('slerp.intro1'), t('slerp.intro2')],
      embed: ctx.embed,
      t,
      views: VIEWS.map((v) => ({ value: v, label: t(`slerp.view.${v}`) })),
      view: state.view,
      onView: (view) => update({ view }),
    });

    // The views: the SVG great circle beside one 3D viewport (sphere above teapot).
    const circle = createCircleView(t, (value) => {
      pause();
      update({ t: round4(value) });
      tSlider.set({ t: state.t });
    });
    const scene = createSlerpScene(t);
    const views = el('div', { className: 'slerp-views' }, circle.element, scene.element);
    layout.stage.append(views);

    // p and q
    const keySection = section(t('slerp.keys'));
    const editors = (['p', 'q'] as const).map((name) =>
      createQuatEditor({
        name,
        value: state[name],
        t,
        mode: state[name === 'p' ? 'pmode' : 'qmode'],
        onMode: (mode) => update(name === 'p' ? { pmode: mode } : { qmode: mode }),
        onChange: (value) => update(name === 'p' ? { p: value } : { q: value }),
      }),
    );
    const presetRow = el('div', { className: 'panel-row slerp-presets' });
    for (const preset of PRESETS) {
      const button = el('button', { type: 'button', className: 'button', text: t(`slerp.preset.${preset.id}`), 'data-preset': preset.id });
      button.addEventListener('click', () => {
        pause();
        update({ p: preset.p, q: preset.q, t: preset.t, long: false });
        editors[0]!.set(preset.p);
        editors[1]!.set(preset.q);
        tSlider.set({ t: preset.t });
      });
      presetRow.append(button);
    }
    keySection.append(...editors.map((e) => e.element), el('p', { className: 'hint', text: t('slerp.presets') }), presetRow);

    // t
    const tSection = section(t('slerp.t.section'));
    const tSlider = createSliders(tSection, [{ key: 't', label: t('slerp.t.label'), min: 0, max: 1, step: 0.001, decimals: 4 }], { t: state.t }, (_key, value) => {
      pause();
      update({ t: value });
    }, t);
    const playButton = el('button', { type: 'button', className: 'button primary', 'data-action': 'play' });
    playButton.addEventListener('click', () => (stopPlay ? pause() : play()));
    const sReadout = el('output', { className: 'slerp-readout', 'data-readout': 's' });
    const coeffReadout = el('p', { className: 'slerp-readout-line', 'data-readout': 'coefficients' });
    tSection.append(
      el('div', { className: 'panel-row' }, playButton),
      el('p', { className: 'hint', text: t(ctx.reducedMotion ? 'slerp.play.reducedHint' : 'slerp.play.hint') }),
      // Notation, the same in every language.
      el('p', { className: 'slerp-readout-line' }, el('span', { text: 's = slerp(p, q, t) =' }), ' ', sReadout),
      coeffReadout,
    );

    // Shortest path
    const shortSection = section(t('slerp.short.section'));
    const dotReadout = el('p', { className: 'slerp-readout-line', 'data-readout': 'dot' });
    const flipNotice = el('p', { className: 'slerp-flip', role: 'status', 'aria-live': 'polite', 'data-notice': 'flip' });
    const longToggle = createToggles(t('slerp.short.legend'), [{ value: 'long' as const, label: t('slerp.short.toggle') }], state.long ? ['long'] : [], (values) => update({ long: values.includes('long') }), 'slerp-long');
    longToggle.element.querySelector('legend')?.classList.add('visually-hidden');
    const turnsReadout = el('p', { className: 'slerp-turns', 'data-readout': 'turns' });
    shortSection.append(dotReadout, flipNotice, longToggle.element, turnsReadout);

    // Stereographic view and comparisons
    const projSection = section(t('slerp.proj.section'));
    const poleChoice = createSegmented<PoleName>(
      t('slerp.proj.pole'),
      POLES.map((value) => ({ value, label: value === 'auto' ? t('slerp.proj.auto') : value.replace('-', '−'), title: t(`slerp.pole.${value}`) })),
      state.pole,
      (pole) => update({ pole }),
      'slerp-pole',
    );
    const poleReadout = el('p', { className: 'slerp-readout-line', 'data-readout': 'pole' });
    const farReadout = el('p', { className: 'hint', 'data-readout': 'far' });
    const compare = createToggles(
      t('slerp.compare.legend'),
      COMPARISONS.map((value) => ({ value, label: t(`slerp.compare.${value}`) })),
      state.show,
      (show) => update({ show }),
      'slerp-show',
    );
    projSection.append(poleChoice.element, poleReadout, farReadout, el('p', { className: 'hint', text: t('slerp.proj.grid') }), compare.element);

    layout.panel.append(tSection, keySection, shortSection, projSection);

    // Figures: the proof, the speed, and p ≈ q.
    const proofSection = section(t('slerp.proof.section'));
    const proofFormula = el('div', { className: 'formula slerp-proof', 'data-formula': 'proof' });
    const sumFormula = el('div', { className: 'formula slerp-sum', 'data-formula': 'sum' });
    const proofNote = el('p', { className: 'hint', 'data-readout': 'proof-note' });
    proofSection.append(el('p', { className: 'hint', text: t('slerp.proof.hint') }), proofFormula, sumFormula, proofNote);

    const speedSection = section(t('slerp.speed.section'));
    const plots = createSpeedPlots(t);
    const speedNow = el('p', { className: 'slerp-readout-line', 'data-readout': 'speed' });
    const normNow = el('p', { className: 'slerp-readout-line', 'data-readout': 'norm' });
    speedSection.append(el('div', { className: 'slerp-plots' }, plots.turnPlot, plots.normPlot), plots.legend, speedNow, normNow, el('p', { className: 'hint', text: t('slerp.speed.hint') }));

    const nearSection = section(t('slerp.near.section'));
    const nearNumbers = el('p', { className: 'slerp-readout-line', 'data-readout': 'near' });
    const nearStatus = el('p', { className: 'slerp-near-status', 'data-readout': 'fallback' });
    const naiveReadout = el('p', { className: 'hint', 'data-readout': 'naive' });
    nearSection.append(nearNumbers, nearStatus, naiveReadout);

    layout.figures.append(proofSection, speedSection, nearSection);
    layout.prose.append(el('h2', { text: t('slerp.prose.heading') }), ...(['slerp.prose1', 'slerp.prose2', 'slerp.prose3', 'slerp.prose4'] as const).map((k) => el('p', { text: t(k) })));

    // Derived values, recomputed only when what they depend on changes.
    let pathKey = '';
    let path: SlerpPath;
    let curves: SpeedCurves;
    let ticks: CircleTicks;
    let pictureKey = '';
    let picture: SpherePicture;
    let gridKey = '';
    let grid: ReferenceGrid;

    function update(patch: Partial<SlerpState>) {
      state = { ...state, ...patch };
      ctx.setState(patch);
      redraw();
    }

    function play() {
      pause();
      if (ctx.reducedMotion) {
        const next = state.t >= 1 ? 0 : round4(Math.min(1, state.t + REDUCED_STEP));
        update({ t: next });
        tSlider.set({ t: next });
        return;
      }
      let value = state.t >= 1 ? 0 : state.t;
      stopPlay = scene.animate((dt) => {
        value = Math.min(1, value + dt / PLAY_SECONDS);
        update({ t: round4(value) });
        tSlider.set({ t: state.t });
        if (value >= 1) {
          stopPlay = null;
          redraw();
          return false;
        }
        return true;
      });
      redraw();
    }

    function pause() {
      stopPlay?.();
      stopPlay = null;
    }

    function redraw() {
      const key = JSON.stringify([state.p, state.q, state.long]);
      if (key !== pathKey) {
        pathKey = key;
        path = slerpPath(state.p, state.q, state.long);
        curves = speedCurves(path);
        ticks = circleTicks(path);
      }
      const pole = resolvePole(state.pole, path.p, path.q);
      const pk = JSON.stringify([key, pole]);
      if (pk !== pictureKey) {
        pictureKey = pk;
        picture = spherePicture(path, pole);
      }
      const gk = JSON.stringify(pole);
      if (gk !== gridKey) {
        gridKey = gk;
        grid = referenceGrid(pole);
      }
      const point = slerpPoint(path, state.t);
      const showNlerp = state.show.includes('nlerp');
      const showLerp = state.show.includes('lerp');
      const embedView = ctx.embed ? state.view : 'all';
      const phiDeg = path.phi * DEG;
      const named = poleName(pole);
      const poleText = named ? named.replace('-', '−') : '';

      circle.update({
        path,
        point,
        ticks,
        showNlerp,
        showLerp,
        legend: [`φ = ${fmtDeg(phiDeg)}   t = ${fmt(state.t)}`, `l₁ = ${fmt(point.l1)}   l₂ = ${fmt(point.l2)}`],
        visible: embedView === 'all' || embedView === 'circle',
      });
      const sPlaced = placePoint(point.s, pole);
      const shown = scene.update({
        grid,
        picture,
        s: point.s,
        sPlaced,
        p: path.p,
        q: path.q,
        showNlerp,
        sphereCaption: t('slerp.sphere.caption', { pole: poleText }),
        visible: { sphere: embedView === 'all' || embedView === 'sphere', teapot: embedView === 'all' || embedView === 'teapot' },
      });
      views.dataset.view = embedView;
      scene.element.hidden = embedView === 'circle';
      layout.setView(state.view);

      // Controls that other controls may have moved.
      longToggle.set(state.long ? ['long'] : []);
      poleChoice.set(state.pole);
      compare.set(state.show);
      playButton.textContent = t(stopPlay ? 'slerp.pause' : ctx.reducedMotion ? 'slerp.step' : 'slerp.play');
      playButton.setAttribute('aria-pressed', String(stopPlay !== null));

      // Readouts.
      const s = point.s;
      sReadout.textContent = `(${fmt(s.x)}, ${fmt(s.y)}, ${fmt(s.z)}, ${fmt(s.w)})`;
      coeffReadout.textContent = `φ = ${fmtDeg(phiDeg)} · l₁ = ${fmt(point.l1)} · l₂ = ${fmt(point.l2)}`;
      dotReadout.textContent = `p·q = ${fmt(path.dot)}`;
      flipNotice.textContent = path.farSide ? t(state.long ? 'slerp.short.longOn' : 'slerp.short.flip', { dot: fmt(path.dot), phi: fmtDeg(phiDeg) }) : '';
      flipNotice.hidden = !path.farSide;
      const thetaDeg = path.theta * DEG;
      turnsReadout.textContent = path.farSide
        ? t(state.long ? 'slerp.short.turnsLong' : 'slerp.short.turnsShort', { theta: fmtDeg(thetaDeg), other: fmtDeg(360 - thetaDeg) })
        : t(state.long ? 'slerp.short.longSame' : 'slerp.short.near', { theta: fmtDeg(thetaDeg) });

      poleReadout.textContent = t(state.pole === 'auto' ? 'slerp.proj.usedAuto' : 'slerp.proj.used', {
        pole: poleText,
        value: `(${[pole.x, pole.y, pole.z, pole.w].map((c) => fmt(c, 1)).join(', ')})`,
      });
      farReadout.textContent = farNotes(t, { p: picture.points.p, q: picture.points.q, '−p': picture.points.negP, '−q': picture.points.negQ, s: sPlaced });

      // The proof with live numbers.
      renderTex(proofFormula, proofTex(path, point.t, point));
      renderTex(sumFormula, sumTex(path, point));
      proofNote.textContent = point.linearFallback ? t('slerp.proof.fallback') : point.antipodal ? t('slerp.proof.antipodal') : path.planeArbitrary ? t('slerp.proof.arbitrary') : '';

      // Speed.
      plots.update({ curves, t: state.t, turn: path.turn, turnSlerp: point.turnSlerp, turnNlerp: point.turnNlerp, lerpNorm: point.lerpNorm, showNlerp, showLerp });
      const undefinedText = t('slerp.speed.undefined');
      speedNow.textContent = showNlerp
        ? t('slerp.speed.nowBoth', {
            t: fmt(state.t),
            slerp: fmtDeg(point.turnSlerp * DEG),
            nlerp: point.turnNlerp === null ? undefinedText : fmtDeg(point.turnNlerp * DEG),
            rate: fmtDeg(point.speedSlerp * DEG),
            nrate: point.speedNlerp === null ? undefinedText : fmtDeg(point.speedNlerp * DEG),
          })
        : t('slerp.speed.now', { t: fmt(state.t), slerp: fmtDeg(point.turnSlerp * DEG), rate: fmtDeg(point.speedSlerp * DEG) });
      normNow.hidden = !showLerp;
      normNow.textContent = t('slerp.speed.norm', { norm: fmt(point.lerpNorm), min: fmt(Math.cos(path.phi / 2)) });

      // p ≈ q.
      nearNumbers.textContent = `p·q = ${path.dot.toFixed(12)} · φ = ${sci(path.phi)} rad · sin φ = ${sci(point.sinPhi)}`;
      nearStatus.textContent = point.linearFallback
        ? t('slerp.near.fallback', { threshold: `1 − ${(1 - SLERP_LINEAR_THRESHOLD).toExponential(0)}`, l1: fmt(point.l1), l2: fmt(point.l2) })
        : point.sinPhi < 1e-3
          ? t('slerp.near.accurate')
          : t('slerp.near.normal', { sin: fmt(point.sinPhi) });
      nearStatus.classList.toggle('active', point.linearFallback);
      const naive = point.naive;
      const naiveError = path.phi > 0 ? Math.abs(naive.phi - path.phi) / path.phi : 0;
      naiveReadout.textContent = !(Number.isFinite(naive.l1) && Number.isFinite(naive.l2))
        ? t('slerp.near.naiveNaN', { phi: sci(naive.phi) })
        : naiveError > NAIVE_VISIBLE_ERROR
          ? t('slerp.near.naiveDigits', { phi: naive.phi.toExponential(12), stable: path.phi.toExponential(12), error: naiveError.toExponential(1), l1: fmt(naive.l1), l2: fmt(naive.l2) })
          : t('slerp.near.naive', { l1: fmt(naive.l1), l2: fmt(naive.l2) });

      layout.setDataState({
        ...state,
        s: [s.x, s.y, s.z, s.w].map(round4),
        dot: round4(path.dot),
        phi: round4(phiDeg),
        theta: round4(thetaDeg),
        l1: round4(point.l1),
        l2: round4(point.l2),
        farSide: path.farSide,
        flipped: path.flipped,
        linearFallback: point.linearFallback,
        poleUsed: [pole.x, pole.y, pole.z, pole.w],
        playing: stopPlay !== null,
        teapotQuat: [shown.teapotQuat.x, shown.teapotQuat.y, shown.teapotQuat.z, shown.teapotQuat.w].map(round4),
        circleS: point.circle.s.map(round4),
      });
    }

    redraw();
    if (ctx.play) play();

    return () => {
      pause();
      circle.dispose();
      scene.dispose();
      layout.root.remove();
    };
  },
});

const round4 = (v: number): number => Number(fmt(v));

/** A small positive number for the p ≈ q readout: scientific below 10⁻³. */
function sci(v: number): string {
  if (v === 0) return '0';
  return Math.abs(v) < 1e-3 ? v.toExponential(3) : v.toFixed(6);
}

/** Which points are drawn as arrows to infinity, or sit on the pole. */
function farNotes(t: Translate, points: Record<string, Placed>): string {
  const far: string[] = [];
  const atPole: string[] = [];
  for (const [name, placed] of Object.entries(points)) {
    if (placed.kind === 'far') far.push(name);
    if (placed.kind === 'pole') atPole.push(name);
  }
  const parts: string[] = [];
  if (far.length) parts.push(t('slerp.proj.far', { names: far.join(', ') }));
  if (atPole.length) parts.push(t('slerp.proj.atPole', { names: atPole.join(', ') }));
  return parts.length ? parts.join(' ') : t('slerp.proj.allNear');
}

const deg = (radians: number) => `${fmt(radians * DEG, 2)}^\\circ`;

/** cos φ = p·q, l1, l2 and the heights, with the live numbers. */
function proofTex(path: SlerpPath, t: number, point: ReturnType<typeof slerpPoint>): string {
  const q = path.flipped ? '(-\\mathbf{q})' : '\\mathbf{q}';
  const phi = path.phi;
  const cosLine = `\\cos\\phi &= \\mathbf{p}\\cdot ${q} = ${fmt(path.flipped ? -path.dot : path.dot)}, \\quad \\phi = ${deg(phi)}`;
  if (point.linearFallback) {
    // sin φ is (almost) 0: slerp does not use the ratios, it takes l1 = 1 − t and l2 = t.
    return `\\begin{aligned} ${cosLine} \\\\ l_1 &= 1 - t = \\htmlClass{l-entry}{${fmt(point.l1)}}, \\quad l_2 = t = \\htmlClass{l-entry}{${fmt(point.l2)}} \\end{aligned}`;
  }
  if (point.antipodal) {
    // q' = −p: sin φ = 0 and the plane is not given by p and q; s = cos(πt)·p + sin(πt)·e2.
    return `\\begin{aligned} ${cosLine} \\\\ l_1 &= \\cos(\\pi t) = \\htmlClass{l-entry}{${fmt(point.l1)}}, \\quad l_2 = \\sin(\\pi t) = \\htmlClass{l-entry}{${fmt(point.l2)}} \\end{aligned}`;
  }
  const lines = [
    cosLine,
    `l_1 &= \\frac{\\sin(\\phi(1-t))}{\\sin\\phi} = \\frac{\\sin(${deg(phi * (1 - t))})}{\\sin(${deg(phi)})} = \\htmlClass{l-entry}{${fmt(point.l1)}}`,
    `l_2 &= \\frac{\\sin(\\phi t)}{\\sin\\phi} = \\frac{\\sin(${deg(phi * t)})}{\\sin(${deg(phi)})} = \\htmlClass{l-entry}{${fmt(point.l2)}}`,
    `h_1 &= \\sin(\\phi(1-t)) = l_1 \\sin\\phi = ${fmt(point.h1)}`,
    `h_2 &= \\sin(\\phi t) = l_2\\sin\\phi = ${fmt(point.h2)}`,
  ];
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}

/** s = l1·p + l2·q as column vectors. */
function sumTex(path: SlerpPath, point: ReturnType<typeof slerpPoint>): string {
  const col = (u: Quat, cls = 'v-entry') => matrixTex([u.x, u.y, u.z, u.w], { rows: 4, cols: 1, className: cls });
  const s = col(point.s, 's-entry');
  if (point.linearFallback) {
    return `\\mathbf{s} = \\frac{(1-t)\\,\\mathbf{p} + t\\,${path.flipped ? '(-\\mathbf{q})' : '\\mathbf{q}'}}{\\lVert\\cdot\\rVert} = \\frac{${fmt(point.l1)}${col(path.p)} + ${fmt(point.l2)}${col(path.target)}}{${fmt(point.lerpNorm)}} = ${s}`;
  }
  const second = point.antipodal ? '\\mathbf{e}_2' : path.flipped ? '(-\\mathbf{q})' : '\\mathbf{q}';
  return `\\mathbf{s} = l_1\\mathbf{p} + l_2${second} = ${fmt(point.l1)}${col(path.p)} + ${fmt(point.l2)}${col(point.side2)} = ${s}`;
}
