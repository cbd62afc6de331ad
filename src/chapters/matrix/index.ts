/**
 * Chapter "Quaternion and Matrix": the lecture's 4×4 matrix of q with each
 * entry's formula and number, the teapot turned by it; the lecture's way back
 * from a matrix to q, step by step, and where it breaks (near 180°); the
 * robust way with the branch it takes; and the derivation q p q* =
 * (M_{q*} N_q) p of eq. (11.29) filled in. q is set by Euler angles, axis and
 * angle, components, or a typed 3×3 matrix.
 */
import { defineChapter } from '../../app/chapter';
import { enumParam, formatUrlNumber, numbersParam, quatParam, type StateOf } from '../../app/params';
import type { I18nKey } from '../../i18n';
import { eulerToQuat } from '../../math/euler';
import { mat3FromMat4, ROTATION_TOLERANCE, type Mat3 } from '../../math/matrix';
import { toAxisAngle, type Quat } from '../../math/quaternion';
import { el, nextId } from '../../ui/dom';
import { fmt, fmtDeg } from '../../ui/format';
import { matrixTex, renderTex } from '../../ui/formula';
import { createLayout, panelSection } from '../../ui/layout';
import { createQuatEditor, type QuatEditMode } from '../../ui/quatEditor';
import { createSegmented } from '../../ui/segmented';
import {
  branchDiagonal,
  checkTypedMatrix,
  halfTurnQuat,
  LECTURE_EULER,
  MATRIX_DECIMALS,
  matrixModel,
  nearHalfTurnMatrix,
  parseTypedMatrix,
  type MatrixModel,
  type TypedMatrix,
} from './model';
import { createMatrixScene } from './scene';
import {
  CHAIN_TEX,
  entryTex,
  factorsTex,
  firstElementTex,
  numericMatrixTex,
  numTex,
  numText,
  productTex,
  quatTex,
  renderRich,
  resultTex,
  robustRootTex,
  robustTermsTex,
  rootTex,
  squaresTex,
  sumTex,
  SYMBOLIC_PRODUCT_TEX,
  symbolicMatrixTex,
  xyTex,
  zTex,
} from './tex';

const DEG = Math.PI / 180;
const VIEWS = ['teapot', 'matrix', 'steps', 'robust', 'derivation'] as const;
type MatrixView = (typeof VIEWS)[number];
const ENTRIES = ['11', '12', '13', '21', '22', '23', '31', '32', '33'] as const;
const MODES: readonly QuatEditMode[] = ['euler', 'axis', 'components'];
const SUBSCRIPT = '₀₁₂₃₄₅₆₇₈₉';
/** Below this rotation angle (radians) there is no axis to draw. */
const NO_ROTATION = 1e-9;

/** The lecture's Euler example as a quaternion: the default, so the chapter opens on a familiar rotation. */
const LECTURE_Q: Quat = eulerToQuat({ x: LECTURE_EULER.x * DEG, y: LECTURE_EULER.y * DEG, z: LECTURE_EULER.z * DEG }, 'xyz');

const params = [
  quatParam('q', LECTURE_Q),
  numbersParam('m', 9, null, MATRIX_DECIMALS),
  enumParam('entry', ENTRIES, '11'),
  enumParam('mode', MODES, 'euler'),
  enumParam('view', VIEWS, 'teapot'),
] as const;
type MatrixState = StateOf<typeof params>;

const VIEW_LABELS: Record<MatrixView, I18nKey> = {
  teapot: 'matrix.view.teapot',
  matrix: 'matrix.view.matrix',
  steps: 'matrix.view.steps',
  robust: 'matrix.view.robust',
  derivation: 'matrix.view.derivation',
};

export default defineChapter({
  id: 'matrix',
  title: 'chapter.matrix.title',
  params,
  mount(host, ctx) {
    const { t } = ctx;
    let state: MatrixState = ctx.state;

    // A typed matrix in the link defines the rotation when it is one; otherwise q stays and the link is rewritten.
    let linkProblem: TypedMatrix | null = null;
    if (state.m) {
      const check = checkTypedMatrix(state.m);
      if (check.kind === 'rotation') {
        state = { ...state, q: check.q };
        ctx.setState({ q: check.q });
      } else {
        linkProblem = check;
        state = { ...state, m: null };
        ctx.setState({ m: null });
      }
    }
    const linkValues = linkProblem ? ctx.state.m : null;

    const layout = createLayout(host, {
      id: 'matrix',
      title: t('chapter.matrix.title'),
      intro: [t('matrix.intro1'), t('matrix.intro2')],
      embed: ctx.embed,
      t,
      views: VIEWS.map((v) => ({ value: v, label: t(VIEW_LABELS[v]) })),
      view: state.view,
      onView: (view) => update({ view }),
    });

    const scene = createMatrixScene(t);
    const linkNotice = el('p', { className: 'matrix-link-notice', role: 'status', hidden: true });
    layout.stage.append(linkNotice, scene.element);

    // --- Controls: q, examples, a typed matrix ---------------------------------
    const inputSection = panelSection(t('matrix.input.heading'));
    const editor = createQuatEditor({ name: 'q', value: state.q, onChange: (q) => setQuat(q), t, mode: state.mode, onMode: (mode) => update({ mode }) });
    inputSection.append(editor.element);

    const examplesSection = panelSection(t('matrix.examples'));
    const examples: { action: string; label: I18nKey; hint: I18nKey; apply: () => void }[] = [
      { action: 'lecture', label: 'matrix.example.lecture', hint: 'matrix.example.lectureHint', apply: () => setQuat(LECTURE_Q, true) },
      { action: 'near-half-turn', label: 'matrix.example.near', hint: 'matrix.example.nearHint', apply: () => applyMatrix(checkTypedMatrix(nearHalfTurnMatrix())) },
      { action: 'half-turn', label: 'matrix.example.half', hint: 'matrix.example.halfHint', apply: () => setQuat(halfTurnQuat(), true) },
    ];
    const exampleList = el('ul', { className: 'matrix-examples' });
    for (const example of examples) {
      const button = el('button', { type: 'button', className: 'button', text: t(example.label), 'data-action': example.action });
      button.addEventListener('click', example.apply);
      exampleList.append(el('li', {}, button, el('span', { className: 'hint', text: t(example.hint) })));
    }
    examplesSection.append(exampleList);

    const typedSection = panelSection(t('matrix.typed.heading'));
    const form = el('form', { className: 'matrix-typed', noValidate: true });
    const grid = el('div', { className: 'matrix-typed-grid', role: 'group', 'aria-label': t('matrix.typed.heading') });
    const fields = ENTRIES.map((rc) => {
      const [row, col] = [Number(rc[0]), Number(rc[1])];
      const id = nextId(`matrix-m${rc}`);
      const input = el('input', { type: 'text', id, inputMode: 'decimal', className: 'number-field', autocomplete: 'off', spellcheck: false, 'data-entry': rc, 'aria-label': t('matrix.typed.entry', { row, col }) });
      grid.append(el('span', { className: 'matrix-typed-cell' }, el('label', { for: id, text: `m${SUBSCRIPT[row]}${SUBSCRIPT[col]}`, 'aria-hidden': 'true' }), input));
      return input;
    });
    const applyButton = el('button', { type: 'submit', className: 'button primary', text: t('matrix.typed.apply'), 'data-action': 'apply-matrix' });
    const resetButton = el('button', { type: 'button', className: 'button', text: t('matrix.typed.reset'), 'data-action': 'reset-matrix' });
    const typedMessage = el('p', { className: 'typed-message', 'aria-live': 'polite' });
    form.append(grid, el('div', { className: 'panel-row' }, applyButton, resetButton));
    typedSection.append(el('p', { className: 'hint', text: t('matrix.typed.hint') }), form, typedMessage);
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      applyMatrix(parseTypedMatrix(fields.map((f) => f.value)));
    });
    resetButton.addEventListener('click', () => {
      fillFields(currentMatrix());
      showTyped(null);
    });

    layout.panel.append(inputSection, examplesSection, typedSection);

    // --- Figures: q → M, the lecture's way back, the robust way, eq. 11.29 -----
    const figure = (view: MatrixView, title: string) => {
      const s = panelSection(title);
      s.classList.add('matrix-figure');
      s.dataset.figure = view;
      return s;
    };
    const rich = (className = 'matrix-text') => el('p', { className });
    const formula = (name: string) => el('div', { className: 'formula', 'data-formula': name });

    const q2m = {
      section: figure('matrix', t('matrix.q2m.heading')),
      lead: rich(),
      symbolic: formula('symbolic'),
      numbersLead: el('p', { className: 'matrix-text', text: t('matrix.q2m.numbers') }),
      q: formula('q'),
      numeric: formula('matrix'),
      entry: formula('entry'),
      sign: rich('matrix-text matrix-sign'),
    };
    const entryChoice = createSegmented(
      t('matrix.entry.legend'),
      ENTRIES.map((rc) => ({ value: rc, label: `m${SUBSCRIPT[Number(rc[0])]}${SUBSCRIPT[Number(rc[1])]}`, title: t('matrix.typed.entry', { row: rc[0]!, col: rc[1]! }) })),
      state.entry,
      (entry) => update({ entry }),
      'matrix-entry',
    );
    entryChoice.element.classList.add('matrix-entry-choice');
    q2m.section.append(q2m.lead, q2m.symbolic, q2m.numbersLead, q2m.q, q2m.numeric, el('div', { className: 'matrix-entry-row' }, entryChoice.element, q2m.entry), q2m.sign, el('p', { className: 'hint', text: t('matrix.entry.hint') }));
    renderRich(q2m.lead, t('matrix.q2m.lead'));

    const steps = {
      section: figure('steps', t('matrix.steps.heading')),
      source: rich(),
      indices: rich('hint'),
      sourceMatrix: formula('source'),
      sumText: rich(),
      sum: formula('sum'),
      trace: rich(),
      rootText: rich(),
      root: formula('root'),
      zText: rich(),
      z: formula('z'),
      xyText: rich(),
      xy: formula('xy'),
      resultText: el('p', { className: 'matrix-text', text: t('matrix.steps.result') }),
      result: formula('lecture-result'),
      status: rich('lecture-status'),
      truth: rich('matrix-text lecture-truth'),
    };
    const stepList = el(
      'ol',
      { className: 'matrix-steps' },
      el('li', { 'data-step': 'sum' }, steps.sumText, steps.sum, steps.trace),
      el('li', { 'data-step': 'root' }, steps.rootText, steps.root),
      el('li', { 'data-step': 'z' }, steps.zText, steps.z),
      el('li', { 'data-step': 'xy' }, steps.xyText, steps.xy),
    );
    steps.section.append(steps.source, steps.indices, steps.sourceMatrix, stepList, steps.resultText, steps.result, steps.status, steps.truth);
    renderRich(steps.indices, t('matrix.steps.indices'));
    renderRich(steps.sumText, t('matrix.steps.sum'));
    renderRich(steps.rootText, t('matrix.steps.root'));
    renderRich(steps.zText, t('matrix.steps.z'));
    renderRich(steps.xyText, t('matrix.steps.xy'));

    const robust = {
      section: figure('robust', t('matrix.robust.heading')),
      badge: el('p', { className: 'robust-branch' }),
      squaresText: rich(),
      matrix: formula('robust-matrix'),
      squares: formula('squares'),
      choice: rich(),
      root: formula('robust-root'),
      restText: rich(),
      terms: formula('robust-terms'),
      flip: rich('matrix-text robust-flip'),
      resultText: rich(),
      result: formula('robust-result'),
    };
    robust.section.append(robust.badge, robust.squaresText, el('div', { className: 'matrix-side' }, robust.matrix, robust.squares), robust.choice, robust.root, robust.restText, robust.terms, robust.flip, robust.resultText, robust.result);
    renderRich(robust.squaresText, t('matrix.robust.squares'));
    renderRich(robust.resultText, t('matrix.robust.result'));

    const deriv = {
      section: figure('derivation', t('matrix.deriv.heading')),
      lead: rich(),
      chain: formula('chain'),
      symbolic: formula('symbolic-product'),
      which: rich(),
      factors: formula('factors'),
      productText: el('p', { className: 'matrix-text', text: t('matrix.deriv.product') }),
      product: formula('product'),
      equal: rich('matrix-text deriv-equal'),
      firstText: rich(),
      first: formula('first'),
    };
    deriv.section.append(deriv.lead, deriv.chain, deriv.symbolic, deriv.which, deriv.factors, deriv.productText, deriv.product, deriv.equal, deriv.firstText, deriv.first);
    renderRich(deriv.lead, t('matrix.deriv.lead'));
    renderRich(deriv.which, t('matrix.deriv.which'));
    renderRich(deriv.firstText, t('matrix.deriv.first'));
    renderTex(deriv.chain, CHAIN_TEX);
    renderTex(deriv.symbolic, SYMBOLIC_PRODUCT_TEX);

    const figures = [q2m.section, steps.section, robust.section, deriv.section];
    const stageFigures = el('div', { className: 'matrix-stage-figures' });
    if (ctx.embed) {
      // Embedded, each figure is a view of its own in the frame; the drawer keeps the controls.
      stageFigures.append(...figures);
      layout.stage.append(stageFigures);
    } else {
      layout.figures.append(...figures);
      layout.prose.append(el('h2', { text: t('matrix.prose.heading') }), ...(['matrix.prose1', 'matrix.prose2', 'matrix.prose3'] as const).map((k) => el('p', { text: t(k) })));
    }

    // --- State changes ----------------------------------------------------------
    function update(patch: Partial<MatrixState>) {
      state = { ...state, ...patch };
      ctx.setState(patch);
      redraw();
    }

    /** A new q from the editor or an example: any typed matrix is dropped. */
    function setQuat(q: Quat, fromExample = false) {
      if (fromExample) editor.set(q);
      update({ q, m: null });
      fillFields(currentMatrix());
      showTyped(null);
    }

    /** Applies a typed (or example) matrix; one that is not a rotation gets its message and changes nothing. */
    function applyMatrix(check: TypedMatrix) {
      if (check.kind !== 'rotation') return showTypedProblem(check, 'matrix.typed.kept');
      update({ m: check.matrix, q: check.q });
      editor.set(check.q);
      fillFields(check.matrix);
      showTyped('ok', t('matrix.typed.applied', { error: numText(check.orthonormalError), det: fmt(check.determinant, 6) }));
    }

    function showTypedProblem(problem: TypedMatrix, suffix: I18nKey) {
      const reason = problemText(problem);
      showTyped(problem.kind, `${reason} ${t(suffix)}`);
    }

    function problemText(problem: TypedMatrix): string {
      switch (problem.kind) {
        case 'notNumber':
          return t('matrix.typed.notNumber', { row: problem.row, col: problem.col });
        case 'notOrthonormal':
          return t('matrix.typed.notOrthonormal', { error: numText(problem.orthonormalError), tolerance: formatUrlNumber(ROTATION_TOLERANCE, 6), det: fmt(problem.determinant) });
        case 'reflection':
          return t('matrix.typed.reflection', { det: fmt(problem.determinant) });
        case 'rotation':
          return '';
      }
    }

    function showTyped(kind: string | null, text = '') {
      typedMessage.textContent = text;
      if (kind) typedMessage.dataset.kind = kind;
      else delete typedMessage.dataset.kind;
    }

    function currentMatrix(): Mat3 {
      return state.m ?? mat3FromMat4(matrixModel(state.q, null).matrix);
    }

    function fillFields(values: readonly number[]) {
      fields.forEach((f, k) => {
        f.value = formatUrlNumber(values[k]!, MATRIX_DECIMALS);
        f.removeAttribute('aria-invalid');
      });
    }

    // --- Drawing everything from the state ---------------------------------------
    function redraw() {
      const model = matrixModel(state.q, state.m);
      const { axis, angle } = toAxisAngle(state.q);
      const rotating = angle > NO_ROTATION && angle < 2 * Math.PI - NO_ROTATION;
      scene.update({
        rotation: mat3FromMat4(model.matrix),
        axis: rotating ? axis : null,
        caption: rotating ? t('matrix.caption', { angle: fmtDeg(angle / DEG), x: fmt(axis.x), y: fmt(axis.y), z: fmt(axis.z) }) : t('matrix.caption.identity'),
        visible: !ctx.embed || state.view === 'teapot',
      });
      layout.setView(state.view);
      if (ctx.embed) {
        stageFigures.hidden = state.view === 'teapot';
        for (const f of figures) f.hidden = f.dataset.figure !== state.view;
      }
      entryChoice.set(state.entry);
      drawQuatToMatrix(model);
      drawLectureSteps(model);
      drawRobust(model);
      drawDerivation(model);
      layout.setDataState({
        ...state,
        matrix: model.matrix.map((v) => Number(fmt(v))),
        typed: model.typed,
        branch: model.robust.branch,
        lecture: { status: model.lecture.status, failure: model.lecture.failure, sum: model.lecture.sum, w: model.lecture.w, result: model.lecture.result, norm: model.lecture.norm, error: model.lecture.error },
        robust: model.robust.result,
      });
    }

    function drawQuatToMatrix(model: MatrixModel) {
      const selected = ENTRIES.indexOf(state.entry);
      renderTex(q2m.symbolic, symbolicMatrixTex(model.entries, selected));
      renderTex(q2m.q, `\\mathbf q = (q_x, q_y, q_z, q_w) = ${quatTex(model.q, 'q-entry')}`);
      renderTex(q2m.numeric, numericMatrixTex(model.matrix, selected));
      renderTex(q2m.entry, entryTex(model.entries[selected]!, model.q));
      q2m.sign.hidden = !(model.q.w < 0);
      if (model.q.w < 0) renderRich(q2m.sign, t('matrix.q2m.sign'));
    }

    function drawLectureSteps(model: MatrixModel) {
      const s = model.lecture;
      renderRich(steps.source, t(model.typed ? 'matrix.steps.fromTyped' : 'matrix.steps.fromQ'));
      renderTex(steps.sourceMatrix, `${model.typed ? '\\mathbf M_{\\text{typed}}' : '\\mathbf M'} = ${matrixTex(model.source, { rows: 4, cols: 4, className: 'c-entry', highlight: [0, 5, 10, 15] })}`);
      renderTex(steps.sum, sumTex(s));
      renderRich(steps.trace, t('matrix.steps.trace', { trace: numText(s.trace) }));
      renderTex(steps.root, rootTex(s));
      renderTex(steps.z, zTex(s));
      renderTex(steps.xy, xyTex(s));
      renderTex(steps.result, resultTex(s.result, s.norm, 'lecture-q'));
      steps.status.dataset.status = s.status;
      const vars = { divisor: numTex(s.divisor), robust: fmt(model.robust.divisor), amp: numText(s.amplification), error: numText(s.error), norm: numText(s.norm), sum: numText(s.sum) };
      let key: I18nKey;
      if (s.status === 'ok') key = model.robust.branch === 'w' ? 'matrix.steps.ok.same' : 'matrix.steps.ok.small';
      else if (s.status === 'wrong') key = 'matrix.steps.wrong';
      else key = s.failure === 'zero' ? 'matrix.steps.fails.zero' : s.failure === 'negative' ? 'matrix.steps.fails.negative' : 'matrix.steps.fails.other';
      renderRich(steps.status, t(key, vars));
      steps.truth.hidden = s.status === 'ok';
      if (s.status !== 'ok') renderRich(steps.truth, t('matrix.steps.truth', { truth: numTex(4 * model.robust.result.w ** 2) }));
    }

    function drawRobust(model: MatrixModel) {
      const r = model.robust;
      const c = `q_${r.branch}`;
      robust.section.dataset.branch = r.branch;
      renderRich(robust.badge, t('matrix.robust.branch', { c }));
      const m3 = mat3FromMat4(model.source);
      renderTex(robust.matrix, matrixTex(m3, { rows: 3, cols: 3, className: 'r-entry', highlight: branchDiagonal(r.branch) }));
      renderTex(robust.squares, squaresTex(r, [m3[0]!, m3[4]!, m3[8]!]));
      renderRich(robust.choice, t('matrix.robust.choice', { c, square: numTex(r.squares[r.branch]) }));
      renderTex(robust.root, robustRootTex(r));
      renderRich(robust.restText, t('matrix.robust.rest', { c, divisor: numTex(r.divisor) }));
      renderTex(robust.terms, robustTermsTex(r));
      robust.flip.hidden = !r.flipped;
      if (r.flipped) renderRich(robust.flip, t('matrix.robust.flip'));
      const result = r.result;
      renderTex(robust.result, resultTex(result, Math.hypot(result.x, result.y, result.z, result.w), 'robust-q'));
    }

    function drawDerivation(model: MatrixModel) {
      const d = model.derivation;
      renderTex(deriv.factors, factorsTex(d.left, d.right));
      renderTex(deriv.product, productTex(d.product));
      renderRich(deriv.equal, t('matrix.deriv.equal', { diff: numText(d.maxDifference) }));
      renderTex(deriv.first, firstElementTex(model.q, d.first.expanded, d.first.unitForm));
    }

    redraw();
    fillFields(linkValues ?? currentMatrix());
    if (linkProblem) {
      const text = `${problemText(linkProblem)} ${t('matrix.typed.fromLink')}`;
      showTyped(linkProblem.kind, text);
      linkNotice.textContent = text;
      linkNotice.hidden = false;
    } else if (state.m) {
      showTyped('ok', t('matrix.typed.active'));
    }
    // On the full page every figure is shown; a link with view= (e.g. "Open the full chapter" from an embed) opens at that one.
    if (!ctx.embed && state.view !== 'teapot') figures.find((f) => f.dataset.figure === state.view)?.scrollIntoView({ block: 'start' });

    return () => {
      scene.dispose();
      layout.root.remove();
    };
  },
});


