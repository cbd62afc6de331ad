/**
 * The warm-up before S³: stereographic projection one dimension at a time,
 * with the same pole idea in each step. A circle onto a line, a sphere onto
 * the plane through its equator, and S³ into our 3D space, each from the pole
 * N at the bottom: the straight line from N through a point u lands it where
 * it crosses the flat space through the centre. The student steps through
 * the three, moves u by its angle α from the top (slider or drag), and reads
 * the same formula with live numbers each time.
 */
import { degToRad, radToDeg } from '../../math/vector';
import { el } from '../../ui/dom';
import { fmt, fmtDeg, fmtQuat, roundShown } from '../../ui/format';
import { renderTex } from '../../ui/formula';
import { scrubbable } from '../../ui/scrub';
import { n, pointsAttr, svg } from '../../ui/svg';
import { WARM_STEPS, type SlerpKit, type WarmPoint, type Warmup } from './model';
import { warmupTex } from './tex';

/** Half the width and height of the figure (the circle's radius is 1). */
const HALF_W = 2.6;
const HALF_H = 1.45;
/** How far the flat line or space is drawn from the centre; images beyond it run off the figure. */
const REACH = 2.45;
/** Half the side of the plane drawn in step 2. */
const PLANE = 1.9;
/** The oblique view of steps 2 and 3: turned this far about the vertical, and looking down this far (radians). */
const AZIMUTH = degToRad(20);
const ELEVATION = degToRad(20);
const SAMPLES = 96;

type Screen = [number, number];
type Vec = readonly [number, number, number];

/** A 3D point (z up) in the oblique view, on screen (y down), and whether it faces the viewer. */
function view3([x, y, z]: Vec): { at: Screen; front: number } {
  const depth = x * Math.sin(AZIMUTH) + y * Math.cos(AZIMUTH);
  const up = z * Math.cos(ELEVATION) + depth * Math.sin(ELEVATION);
  return {
    at: [x * Math.cos(AZIMUTH) - y * Math.sin(AZIMUTH), -up],
    front: z * Math.sin(ELEVATION) - depth * Math.cos(ELEVATION),
  };
}
const at3 = (v: Vec): Screen => view3(v).at;
const at2 = ([x, y]: readonly number[]): Screen => [x!, -y!];

/** A circle in 3D (centre, radius, in the plane z = height), split into the part facing the viewer and the part behind. */
function circle3(radius: number, height: number, cls: string, splitFront: boolean): SVGElement[] {
  const runs: { front: boolean; points: Screen[] }[] = [];
  for (let i = 0; i <= SAMPLES; i++) {
    const a = (2 * Math.PI * i) / SAMPLES;
    const { at, front } = view3([radius * Math.cos(a), radius * Math.sin(a), height]);
    const isFront = !splitFront || front >= 0;
    const last = runs.at(-1);
    if (last && last.front === isFront) last.points.push(at);
    else runs.push({ front: isFront, points: last ? [last.points.at(-1)!, at] : [at] });
  }
  return runs.map((run) =>
    svg('polyline', { points: pointsAttr(run.points), class: `${cls}${run.front ? '' : ' back'}` }),
  );
}

const line = (a: Screen, b: Screen, cls: string) =>
  svg('line', { x1: n(a[0]), y1: n(a[1]), x2: n(b[0]), y2: n(b[1]), class: cls });
const dot = (a: Screen, r: number, cls: string, data: Record<string, string> = {}) => {
  const c = svg('circle', { cx: n(a[0]), cy: n(a[1]), r, class: cls });
  for (const [k, v] of Object.entries(data)) c.setAttribute(`data-${k}`, v);
  return c;
};
const label = (a: Screen, text: string, cls: string, anchor = 'middle') =>
  svg('text', {
    x: n(a[0]),
    y: n(a[1]),
    class: `lbl ${cls}`,
    'text-anchor': anchor,
    'dominant-baseline': 'central',
    text,
  });

/** The image as far as the figure reaches: its distance along the first axis, or null when it runs off (or u is the pole). */
const shownImage = (p: WarmPoint): number | null => (p.image && Math.abs(p.image[0]!) <= REACH ? p.image[0]! : null);

/** The straight line from the pole N through u to u′ (to the figure's edge when u′ runs off), in the step's own coordinates. */
function ray(pole: Screen, u: Screen, image: Screen | null): SVGElement {
  const from = (a: Screen) => Math.hypot(a[0] - pole[0], a[1] - pole[1]);
  const far: Screen =
    image === null
      ? [pole[0] + (u[0] - pole[0]) * 40, pole[1] + (u[1] - pole[1]) * 40]
      : from(image) > from(u)
        ? image
        : u;
  return line(pole, far, 'warm-ray');
}

/** Step 1: the circle, the line through its centre, the fan from N through the marks, and u with its image. */
function drawCircle(w: Warmup): SVGElement[] {
  const parts: SVGElement[] = [
    line([-REACH, 0], [REACH, 0], 'warm-flat'),
    svg('circle', { cx: 0, cy: 0, r: 1, class: 'warm-sphere' }),
  ];
  const pole: Screen = [0, 1];
  for (const mark of w.marks) {
    const x = shownImage(mark);
    parts.push(line(pole, at2(mark.point), 'warm-fan'), dot(at2(mark.point), 0.03, 'warm-mark'));
    if (x !== null) parts.push(dot([x, 0], 0.03, 'warm-mark-image'));
  }
  // Where the top and the two side points land, and where the line runs off to.
  for (const x of [-1, 0, 1]) parts.push(label([x + 0.09, 0.13], fmt(x, 0), 'warm-mark-label'));
  parts.push(label([-REACH, -0.14], '∞', 'warm-note', 'start'), label([REACH, -0.14], '∞', 'warm-note', 'end'));
  return [...parts, ...current(w, pole, at2(w.current.point), (x) => [x, 0])];
}

/** Step 2: the plane through the equator, the sphere with its latitudes and their images, and u with its image. */
function drawSphere(w: Warmup): SVGElement[] {
  const corners: Vec[] = [
    [-PLANE, -PLANE, 0],
    [PLANE, -PLANE, 0],
    [PLANE, PLANE, 0],
    [-PLANE, PLANE, 0],
  ];
  const parts: SVGElement[] = [svg('polygon', { points: pointsAttr(corners.map(at3)), class: 'warm-plane' })];
  // Latitudes of the sphere every mark, and the circles they land on (wider the nearer N); the equator is both.
  for (const mark of w.marks) {
    if (mark.alpha <= 0) continue;
    parts.push(...circle3(Math.sin(mark.alpha), Math.cos(mark.alpha), 'warm-latitude', true));
    const r = shownImage(mark);
    if (r !== null && r < PLANE) parts.push(...circle3(r, 0, 'warm-latitude-image', false));
  }
  // u's own latitude, and the circle it lands on.
  const { alpha } = w.current;
  const r = shownImage(w.current);
  parts.push(...circle3(Math.abs(Math.sin(alpha)), Math.cos(alpha), 'warm-latitude current', true));
  if (r !== null && Math.abs(r) < PLANE) parts.push(...circle3(Math.abs(r), 0, 'warm-latitude-image current', false));
  parts.push(svg('circle', { cx: 0, cy: 0, r: 1, class: 'warm-sphere' }));
  const pole = at3([0, 0, -1]);
  const u = w.current.point;
  return [...parts, ...current(w, pole, at3([u[0]!, u[1]!, u[2]!]), (x) => at3([x, 0, 0]))];
}

/** Step 3: our 3D space, the unit sphere where the half turns land, 1 at the centre, the turns marked along x, and u′. */
function drawSpace(w: Warmup): SVGElement[] {
  const parts: SVGElement[] = [
    line(at3([-REACH, 0, 0]), at3([REACH, 0, 0]), 'warm-flat'),
    svg('circle', { cx: 0, cy: 0, r: 1, class: 'warm-sphere half-turns' }),
    ...circle3(1, 0, 'warm-latitude', true),
    label(at3([0, 0, 1.18]), 'w = 0', 'warm-note'),
  ];
  for (const mark of w.marks) {
    const x = shownImage(mark);
    if (x === null || mark.alpha === 0) continue;
    parts.push(dot(at3([x, 0, 0]), 0.03, 'warm-mark-image'));
    if (mark.alpha > 0) parts.push(label(at3([x, 0, -0.17]), fmtDeg(radToDeg(2 * mark.alpha), 0), 'warm-mark-label'));
  }
  parts.push(dot([0, 0], 0.045, 'warm-centre'), label([0.02, -0.15], '1', 'warm-name'));
  parts.push(
    label(at3([-REACH, 0, 0.2]), '−1 → ∞', 'warm-note', 'start'),
    label(at3([REACH, 0, 0.2]), '−1 → ∞', 'warm-note', 'end'),
  );
  const x = shownImage(w.current);
  if (x !== null)
    parts.push(
      dot(at3([x, 0, 0]), 0.06, 'warm-u-image', { role: 'image' }),
      label(at3([x, 0, 0.2]), 'u′', 'warm-name'),
    );
  return parts;
}

/** The pole N, u, the line from N through u, and u′ (where `flat` puts an image distance). */
function current(w: Warmup, pole: Screen, u: Screen, flat: (x: number) => Screen): SVGElement[] {
  const x = shownImage(w.current);
  const image = x === null ? null : flat(x);
  const parts: SVGElement[] = [];
  if (w.current.image !== null) parts.push(ray(pole, u, image));
  parts.push(dot(pole, 0.05, 'warm-pole'), label([pole[0] + 0.16, pole[1] + 0.06], 'N', 'warm-name'));
  parts.push(
    dot(u, 0.06, 'warm-u', { role: 'u' }),
    label([u[0] + 0.14 * Math.sign(u[0] || 1), u[1] - 0.12], 'u', 'warm-name'),
  );
  if (image)
    parts.push(
      dot(image, 0.055, 'warm-u-image', { role: 'image' }),
      label([image[0], image[1] + 0.16], 'u′', 'warm-name'),
    );
  return parts;
}

const DRAW = { 1: drawCircle, 2: drawSphere, 3: drawSpace } as const;

/** The warm-up as a figure of its own (a view: the embed can show it alone). */
export function warmupSection(kit: SlerpKit): void {
  const { t } = kit;
  kit.section(
    'figures',
    t('slerp.warm.section'),
    (root) => {
      kit.choice(
        root,
        'warm',
        t('slerp.warm.step'),
        WARM_STEPS.map((step) => ({ value: step, label: t(`slerp.warm.step.${step}`) })),
      );
      const figure = svg('svg', {
        class: 'slerp-warm-figure',
        viewBox: `${-HALF_W} ${-HALF_H} ${2 * HALF_W} ${2 * HALF_H}`,
        role: 'img',
        'aria-label': t('slerp.warm.label'),
      });
      const drawing = svg('g');
      figure.append(drawing);
      const text = el('p', { className: 'slerp-warm-text', 'data-readout': 'warm-text' });
      const formula = el('div', { className: 'formula', 'data-formula': 'warmup' });
      const where = el('p', { className: 'slerp-readout-line', 'data-readout': 'warm' });
      const next = el('button', { type: 'button', className: 'button', 'data-action': 'warm-next' });
      next.addEventListener('click', () => {
        const i = WARM_STEPS.indexOf(kit.state.warm);
        kit.input({ warm: WARM_STEPS[(i + 1) % WARM_STEPS.length]! });
      });
      // Step 3 ends where the S³ view begins: from the pole −1 the two pictures are the same.
      const usePole = el('button', {
        type: 'button',
        className: 'button',
        text: t('slerp.warm.usePole'),
        'data-action': 'warm-pole',
      });
      usePole.addEventListener('click', () => kit.input({ pole: '-1' }));
      const viewPole = el('p', { className: 'hint', 'data-readout': 'warm-pole' });
      const step3 = el('div', { className: 'slerp-warm-s3' }, viewPole, usePole);
      root.append(figure, text);
      kit.sliders(root, [{ key: 'warmangle', label: t('slerp.warm.angle'), step: 1, unit: '°' }]);
      root.append(formula, where, step3, el('div', { className: 'panel-row' }, next));

      // Dragging on the figure moves u: its angle from the top around the centre (along the x axis in step 3).
      const angleAt = (event: PointerEvent): number | null => {
        const matrix = figure.getScreenCTM();
        if (!matrix) return null;
        const pt = new DOMPoint(event.clientX, event.clientY).matrixTransform(matrix.inverse());
        if (kit.state.warm === '3') return radToDeg(2 * Math.atan(pt.x / Math.cos(AZIMUTH)));
        return radToDeg(Math.atan2(pt.x, -pt.y));
      };
      // The figure goes with the section, listeners included.
      scrubbable(figure, (event) => {
        const angleDeg = angleAt(event);
        if (angleDeg !== null) kit.input({ warmangle: roundShown(Math.max(-180, Math.min(180, angleDeg)), 2) });
      });

      let drawn: Warmup | null = null;
      return (model, state) => {
        const w = model.warmup;
        // The figure is redrawn only for a new step or angle (not on every frame of Play).
        if (w !== drawn) drawing.replaceChildren(...DRAW[w.dimension](w));
        drawn = w;
        figure.dataset.step = w.step;
        text.textContent = t(`slerp.warm.text.${w.step}`);
        renderTex(formula, warmupTex(w));
        const image = w.current.image;
        const r = image ? fmt(Math.abs(image[0]!)) : null;
        where.textContent =
          w.dimension === 3
            ? r === null
              ? t('slerp.warm.turnPole')
              : t('slerp.warm.turn', { theta: fmtDeg(2 * state.warmangle), r })
            : r === null
              ? t('slerp.warm.atPole')
              : t('slerp.warm.at', { r });
        step3.hidden = w.dimension !== 3;
        viewPole.textContent = model.centreText
          ? t('slerp.warm.viewPole', { pole: model.poleText, centre: model.centreText })
          : t('slerp.warm.viewPoleValue', { value: fmtQuat(model.pole, 1) });
        usePole.disabled = state.pole === '-1';
        next.textContent = t(w.step === '3' ? 'slerp.warm.again' : 'slerp.warm.next');
      };
    },
    // model.warmup from `warm` and `warmangle`; the pole's names and value (model.pole) from `pole`, and p and q
    // for `auto`.
    { view: 'warmup', className: 'slerp-warm', reads: ['warm', 'warmangle', 'pole', 'p', 'q'] },
  );
}
