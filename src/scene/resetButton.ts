/** A 3D view's camera reset button: a circular arrow, named by the text beside it for assistive technology. */
import { el } from '../ui/dom';
import { svg } from '../ui/svg';

/**
 * The reset button of the view `viewId` whose region is `region` (it describes the button); disabled until the
 * camera leaves its home. It belongs outside the region: the region's role img would make a button inside it
 * presentational.
 */
export function createResetButton(label: string, viewId: string, region: HTMLElement): HTMLButtonElement {
  return el(
    'button',
    {
      type: 'button',
      className: 'viewport-reset',
      title: label,
      'aria-describedby': region.id,
      'aria-disabled': 'true',
      'data-action': 'reset-camera',
      'data-for': viewId,
    },
    resetIcon(),
    el('span', { className: 'visually-hidden', text: label }),
  );
}

function resetIcon(): SVGSVGElement {
  const stroke = { fill: 'none', stroke: 'currentColor', 'stroke-width': 2.2, 'stroke-linecap': 'round' };
  return svg(
    'svg',
    { viewBox: '0 0 24 24', 'aria-hidden': 'true', focusable: 'false' },
    svg('path', { d: 'M4.6 13.5A7.6 7.6 0 1 0 6.9 6.2', ...stroke }),
    svg('path', { d: 'M6.4 2.6v4.1h4.1', ...stroke, 'stroke-linejoin': 'round' }),
  );
}
